// Where `bdpgo plot` draws a scenario's vertices: 2D graphs top-down, 3D ones in an axonometric
// projection, at the graph's chordal initialization (close to its optimum), so the shape is
// readable even when the dataset's initial values drift; and the legend of the robots' colours.
#pragma once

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

// A colour swatch per robot, ten to a row, and a note after the first row.
void DrawRobotLegend(Svg* svg, double left, double top, std::size_t robots, const char* note);

}  // namespace bdpgo::cli
