#include "plot_layout.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <limits>

#include <fmt/format.h>

#include <bdpgo/solver/chordal_initialization.hpp>

namespace bdpgo::cli {
namespace {

// Top-down for 2D; for 3D, turned 30° about z and tilted 30° towards the viewer.
template <int D>
Point Project(const Pose<D>& pose) {
  const auto& t = pose.translation();
  if constexpr (D == 2) {
    return {t.x(), t.y()};
  } else {
    const double a = M_PI / 6.0;
    const double e = M_PI / 6.0;
    const double u = t.x() * std::cos(a) - t.y() * std::sin(a);
    const double depth = t.x() * std::sin(a) + t.y() * std::cos(a);
    return {u, depth * std::sin(e) + t.z() * std::cos(e)};
  }
}

}  // namespace

template <int D>
Layout LayOut(const sim::Scenario<D>& scenario) {
  Result<std::vector<Pose<D>>> chordal = solver::ChordalInitialization(scenario.graph);
  const std::vector<Pose<D>> poses = chordal.ok() ? *chordal : scenario.graph.Poses();
  Layout layout;
  layout.lo = {std::numeric_limits<double>::max(), std::numeric_limits<double>::max()};
  layout.hi = {-layout.lo.x, -layout.lo.y};
  for (const Pose<D>& pose : poses) {
    const Point p = Project(pose);
    layout.points.push_back(p);
    layout.lo = {std::min(layout.lo.x, p.x), std::min(layout.lo.y, p.y)};
    layout.hi = {std::max(layout.hi.x, p.x), std::max(layout.hi.y, p.y)};
  }
  return layout;
}

void DrawTitle(Svg* svg, double centre_x, const std::string& path, const std::string& what) {
  svg->Text(centre_x,
            24,
            fmt::format("{}: {}", std::filesystem::path(path).filename().string(), what),
            15,
            "middle",
            true);
}

void DrawRobotLegend(Svg* svg, double left, double top, std::size_t robots, const char* note) {
  for (std::size_t r = 0; r < robots; ++r) {
    const double x = left + static_cast<double>(r % 10) * 70.0;
    const double y = top + 18.0 * static_cast<double>(r / 10);
    svg->Rect(x, y - 9, 10, 10, PartColour(r));
    svg->Text(x + 14, y, fmt::format("robot {}", r), 11);
  }
  svg->Text(left + 10 * 70.0, top, note, 11);
}

template Layout LayOut<2>(const sim::Scenario<2>&);
template Layout LayOut<3>(const sim::Scenario<3>&);

}  // namespace bdpgo::cli
