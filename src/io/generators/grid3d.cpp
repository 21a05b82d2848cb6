#include <array>

#include <bdpgo/io/generators.hpp>

#include "io/generators/synthesis.hpp"

namespace bdpgo::io {
namespace {

using Cell = std::array<int, 3>;

// Boustrophedon order: rows along x alternate direction, layers alternate the row order, so
// consecutive cells are always lattice neighbours.
std::vector<Cell> SnakeWalk(int side) {
  std::vector<Cell> cells;
  cells.reserve(static_cast<std::size_t>(side) * side * side);
  int row = 0;
  for (int z = 0; z < side; ++z) {
    for (int yi = 0; yi < side; ++yi, ++row) {
      const int y = z % 2 == 0 ? yi : side - 1 - yi;
      for (int xi = 0; xi < side; ++xi) cells.push_back({row % 2 == 0 ? xi : side - 1 - xi, y, z});
    }
  }
  return cells;
}

}  // namespace

Status Grid3dOptions::Validate() const {
  BDPGO_RETURN_IF_ERROR(detail::CheckRange("side", side, 2, 200));
  BDPGO_RETURN_IF_ERROR(detail::CheckRange("spacing", spacing, 1e-9, 1e9));
  BDPGO_RETURN_IF_ERROR(detail::CheckRange("loop_closure_fraction", loop_closure_fraction, 0, 1));
  return noise.Validate();
}

Result<GeneratedDataset<3>> GenerateGrid3d(const Grid3dOptions& options) {
  BDPGO_RETURN_IF_ERROR(options.Validate());
  Rng rng(options.seed);
  const std::vector<Cell> cells = SnakeWalk(options.side);
  const int s = options.side;
  std::vector<VertexIndex> walk_index(cells.size());
  const auto lattice_index = [s](const Cell& c) { return (c[2] * s + c[1]) * s + c[0]; };
  for (VertexIndex k = 0; k < cells.size(); ++k) walk_index[lattice_index(cells[k])] = k;

  std::vector<Pose<3>> truth;
  truth.reserve(cells.size());
  for (const Cell& c : cells) {
    const Eigen::Vector3d position(c[0], c[1], c[2]);
    truth.emplace_back(detail::RandomRotation(&rng), options.spacing * position);
  }
  std::vector<detail::MeasuredPair> candidates;
  for (const Cell& c : cells) {
    for (int axis = 0; axis < 3; ++axis) {
      Cell n = c;
      if (++n[axis] >= s) continue;
      const VertexIndex a = walk_index[lattice_index(c)];
      const VertexIndex b = walk_index[lattice_index(n)];
      if (a + 1 == b || b + 1 == a) continue;  // already odometry
      candidates.push_back({std::min(a, b), std::max(a, b)});
    }
  }
  std::vector<detail::MeasuredPair> pairs =
      detail::OdometryChain(static_cast<VertexIndex>(cells.size()));
  for (const auto& p : detail::SampleFraction(candidates, options.loop_closure_fraction, &rng)) {
    pairs.push_back(p);
  }
  return detail::Synthesize<3>(truth, std::move(pairs), options.noise, &rng);
}

}  // namespace bdpgo::io
