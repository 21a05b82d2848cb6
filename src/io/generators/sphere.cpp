#include <cmath>
#include <numbers>

#include <bdpgo/io/generators.hpp>

#include "io/generators/synthesis.hpp"

namespace bdpgo::io {

Status SphereOptions::Validate() const {
  BDPGO_RETURN_IF_ERROR(detail::CheckRange("rings", rings, 2, 1e6));
  BDPGO_RETURN_IF_ERROR(detail::CheckRange("poses_per_ring", poses_per_ring, 3, 1e6));
  BDPGO_RETURN_IF_ERROR(detail::CheckRange("radius", radius, 1e-9, 1e9));
  if (loop_closures_per_pose != 1 && loop_closures_per_pose != 3) {
    return Status::InvalidArgument("loop_closures_per_pose must be 1 or 3");
  }
  return noise.Validate();
}

Result<GeneratedDataset<3>> GenerateSphere(const SphereOptions& options) {
  BDPGO_RETURN_IF_ERROR(options.Validate());
  Rng rng(options.seed);
  const auto m = static_cast<VertexIndex>(options.poses_per_ring);
  const VertexIndex n = static_cast<VertexIndex>(options.rings) * m;
  // Longitude advances one turn per ring; the polar angle climbs from near the south pole to near
  // the north pole, half a ring clear of each so no pose sits on a pole.
  const auto unit = [&](double k) {
    const double longitude = 2.0 * std::numbers::pi * k / m;
    const double polar = std::numbers::pi * (n - k + 0.5 * m) / (n + m);
    return Eigen::Vector3d(std::sin(polar) * std::cos(longitude),
                           std::sin(polar) * std::sin(longitude),
                           std::cos(polar));
  };
  const auto on_sphere = [&](double k) { return Eigen::Vector3d(options.radius * unit(k)); };
  const std::vector<Pose<3>> truth = detail::PosesAlongCurve(n, on_sphere, unit);
  std::vector<detail::MeasuredPair> pairs = detail::OdometryChain(n);
  const int reach = options.loop_closures_per_pose == 3 ? 1 : 0;
  for (VertexIndex k = m; k < n; ++k) {
    for (int offset = -reach; offset <= reach; ++offset) {
      const auto earlier = static_cast<std::int64_t>(k) - m + offset;
      if (earlier < 0 || earlier + 1 >= static_cast<std::int64_t>(k)) continue;
      pairs.push_back({static_cast<VertexIndex>(earlier), k});
    }
  }
  return detail::Synthesize<3>(truth, std::move(pairs), options.noise, &rng);
}

}  // namespace bdpgo::io
