#include <cmath>
#include <numbers>

#include <bdpgo/io/generators.hpp>

#include "io/generators/synthesis.hpp"

namespace bdpgo::io {

Status TorusOptions::Validate() const {
  BDPGO_RETURN_IF_ERROR(detail::CheckRange("rings", rings, 2, 1e6));
  BDPGO_RETURN_IF_ERROR(detail::CheckRange("poses_per_ring", poses_per_ring, 3, 1e6));
  BDPGO_RETURN_IF_ERROR(detail::CheckRange("minor_radius", minor_radius, 1e-9, 1e9));
  BDPGO_RETURN_IF_ERROR(
      detail::CheckRange("major_radius", major_radius, minor_radius * (1 + 1e-9), 1e9));
  BDPGO_RETURN_IF_ERROR(detail::CheckRange("loop_closure_fraction", loop_closure_fraction, 0, 1));
  return noise.Validate();
}

Result<GeneratedDataset<3>> GenerateTorus(const TorusOptions& options) {
  BDPGO_RETURN_IF_ERROR(options.Validate());
  Rng rng(options.seed);
  const auto m = static_cast<VertexIndex>(options.poses_per_ring);
  const VertexIndex n = static_cast<VertexIndex>(options.rings) * m;
  const double big = options.major_radius;
  const double small = options.minor_radius;
  // Angle u around the torus' axis advances one turn over the whole run, angle v around the tube
  // one turn per ring.
  const auto tube_normal = [&](double k) {
    const double u = 2.0 * std::numbers::pi * k / n;
    const double v = 2.0 * std::numbers::pi * k / m;
    return Eigen::Vector3d(std::cos(v) * std::cos(u), std::cos(v) * std::sin(u), std::sin(v));
  };
  const auto position = [&](double k) -> Eigen::Vector3d {
    const double u = 2.0 * std::numbers::pi * k / n;
    return Eigen::Vector3d(big * std::cos(u), big * std::sin(u), 0.0) + small * tube_normal(k);
  };
  const std::vector<Pose<3>> truth = detail::PosesAlongCurve(n, position, tube_normal);
  std::vector<detail::MeasuredPair> pairs = detail::OdometryChain(n);
  std::vector<detail::MeasuredPair> candidates;
  for (VertexIndex k = m; k < n; ++k) candidates.push_back({k - m, k});
  for (VertexIndex j = 0; j < m; ++j) candidates.push_back({j, n - m + j});  // across the seam
  for (const auto& p : detail::SampleFraction(candidates, options.loop_closure_fraction, &rng)) {
    pairs.push_back(p);
  }
  return detail::Synthesize<3>(truth, std::move(pairs), options.noise, &rng);
}

}  // namespace bdpgo::io
