#include "io/generators/synthesis.hpp"

#include <algorithm>
#include <cmath>

#include <Eigen/Geometry>
#include <fmt/format.h>

namespace bdpgo::io::detail {
namespace {

template <int D>
Pose<D> Perturb(const Pose<D>& measurement, const MeasurementNoise& noise, Rng* rng);

template <>
Pose<2> Perturb<2>(const Pose<2>& measurement, const MeasurementNoise& noise, Rng* rng) {
  Eigen::Vector2d dt;
  for (int k = 0; k < 2; ++k) dt(k) = rng->Normal(0.0, noise.translation_stddev);
  const double dtheta = rng->Normal(0.0, noise.rotation_stddev);
  return Pose<2>(measurement.rotation() * Rotation2(dtheta), measurement.translation() + dt);
}

template <>
Pose<3> Perturb<3>(const Pose<3>& measurement, const MeasurementNoise& noise, Rng* rng) {
  Eigen::Vector3d dt;
  Eigen::Vector3d dw;
  for (int k = 0; k < 3; ++k) dt(k) = rng->Normal(0.0, noise.translation_stddev);
  for (int k = 0; k < 3; ++k) dw(k) = rng->Normal(0.0, noise.rotation_stddev);
  return Pose<3>(measurement.rotation() * So3Exp(dw), measurement.translation() + dt);
}

template <int D>
Information<D> NoiseInformation(const MeasurementNoise& noise) {
  Information<D> info = Information<D>::Zero();
  info.template topLeftCorner<D, D>().diagonal().setConstant(
      1.0 / (noise.translation_stddev * noise.translation_stddev));
  constexpr int kRot = kRotationDim<D>;
  info.template bottomRightCorner<kRot, kRot>().diagonal().setConstant(
      1.0 / (noise.rotation_stddev * noise.rotation_stddev));
  return info;
}

}  // namespace

template <int D>
GeneratedDataset<D> Synthesize(const std::vector<Pose<D>>& truth,
                               std::vector<MeasuredPair> pairs,
                               const MeasurementNoise& noise,
                               Rng* rng) {
  std::stable_sort(pairs.begin(), pairs.end(), [](const MeasuredPair& a, const MeasuredPair& b) {
    return std::max(a.from, a.to) < std::max(b.from, b.to);
  });
  GeneratedDataset<D> data;
  for (std::size_t k = 0; k < truth.size(); ++k) {
    const KeyframeId id(0, k);
    [[maybe_unused]] const bool added =
        data.ground_truth.AddVertex(id, truth[k]).ok() && data.noisy.AddVertex(id, truth[k]).ok();
    BDPGO_ASSERT(added, "generated ids are unique");
  }
  const Information<D> information = NoiseInformation<D>(noise);
  std::vector<Pose<D>> odometry(truth.size());
  for (const MeasuredPair& pair : pairs) {
    Edge<D> edge;
    edge.from = pair.from;
    edge.to = pair.to;
    edge.kind = ClassifyEdge(KeyframeId(0, pair.from), KeyframeId(0, pair.to));
    edge.information = information;
    edge.measurement = truth[pair.from].Between(truth[pair.to]);
    [[maybe_unused]] const bool exact_added = data.ground_truth.AddEdge(edge).ok();
    edge.measurement = Perturb<D>(edge.measurement, noise, rng);
    [[maybe_unused]] const bool noisy_added = data.noisy.AddEdge(edge).ok();
    BDPGO_ASSERT(exact_added && noisy_added, "generated edges are valid");
    if (pair.to == pair.from + 1) odometry[pair.to] = edge.measurement;
  }
  // Dead reckoning from the first true pose.
  for (VertexIndex k = 1; k < truth.size(); ++k) {
    data.noisy.SetPose(k, data.noisy.vertex(k - 1).pose * odometry[k]);
  }
  return data;
}

std::vector<MeasuredPair> SampleFraction(std::vector<MeasuredPair> candidates,
                                         double fraction,
                                         Rng* rng) {
  const auto keep =
      static_cast<std::size_t>(std::llround(fraction * static_cast<double>(candidates.size())));
  // Partial Fisher–Yates: the first `keep` entries become a uniform sample.
  for (std::size_t i = 0; i < keep; ++i) {
    const std::size_t j = i + rng->UniformIndex(candidates.size() - i);
    std::swap(candidates[i], candidates[j]);
  }
  candidates.resize(keep);
  return candidates;
}

std::vector<MeasuredPair> OdometryChain(VertexIndex n) {
  std::vector<MeasuredPair> pairs;
  for (VertexIndex k = 0; k + 1 < n; ++k) pairs.push_back({k, k + 1});
  return pairs;
}

std::vector<Pose<3>> PosesAlongCurve(VertexIndex n,
                                     const std::function<Eigen::Vector3d(double)>& position,
                                     const std::function<Eigen::Vector3d(double)>& up) {
  std::vector<Pose<3>> poses;
  poses.reserve(n);
  for (VertexIndex k = 0; k < n; ++k) {
    const Eigen::Vector3d forward = position(k + 0.5) - position(k - 0.5);
    poses.emplace_back(FrameFromForwardUp(forward, up(k)), position(k));
  }
  return poses;
}

Eigen::Matrix3d RandomRotation(Rng* rng) {
  Eigen::Quaterniond q;
  do {
    q.coeffs() << rng->Normal(), rng->Normal(), rng->Normal(), rng->Normal();
  } while (q.norm() < 1e-6);
  return q.normalized().toRotationMatrix();
}

Eigen::Matrix3d FrameFromForwardUp(const Eigen::Vector3d& forward, const Eigen::Vector3d& up) {
  const Eigen::Vector3d z = up.normalized();
  const Eigen::Vector3d y = z.cross(forward).normalized();
  const Eigen::Vector3d x = y.cross(z);
  Eigen::Matrix3d frame;
  frame << x, y, z;
  return frame;
}

Status CheckRange(std::string_view name, double value, double low, double high) {
  if (std::isfinite(value) && value >= low && value <= high) return Status::Ok();
  return Status::InvalidArgument(
      fmt::format("{} = {:g} is out of range [{:g}, {:g}]", name, value, low, high));
}

template GeneratedDataset<2> Synthesize<2>(const std::vector<Pose<2>>&,
                                           std::vector<MeasuredPair>,
                                           const MeasurementNoise&,
                                           Rng*);
template GeneratedDataset<3> Synthesize<3>(const std::vector<Pose<3>>&,
                                           std::vector<MeasuredPair>,
                                           const MeasurementNoise&,
                                           Rng*);

}  // namespace bdpgo::io::detail
