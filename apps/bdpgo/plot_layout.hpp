// Where `bdpgo plot` draws a scenario's vertices: 2D graphs top-down, 3D ones in an axonometric
// projection, at the graph's chordal initialization (close to its optimum), so the shape is
// readable even when the dataset's initial values drift; and what every picture draws around them
// (its title, the legend of the robots' colours).
#pragma once

#include <string>
#include <vector>

#include <bdpgo/sim/scenario.hpp>

#include "svg.hpp"

namespace bdpgo::cli {

struct Point {
  double x = 0.0;
  double y = 0.0;
};

// Positions of the scenario's vertices in the plot's plane, and their bounding box.
struct Layout {
  std::vector<Point> points;
  Point lo, hi;
};

template <int D>
Layout LayOut(const sim::Scenario<D>& scenario);

// The picture's title, centred at `centre_x` on its top line: the plotted file's name, then
// `what`.
void DrawTitle(Svg* svg, double centre_x, const std::string& path, const std::string& what);

// A colour swatch per robot, ten to a row, and a note after the first row.
void DrawRobotLegend(Svg* svg, double left, double top, std::size_t robots, const char* note);

}  // namespace bdpgo::cli
