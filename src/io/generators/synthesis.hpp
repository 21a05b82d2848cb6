// Private to the generators: turning a true trajectory and a list of measured pairs into the
// noisy and ground-truth graphs.
#pragma once

#include <functional>
#include <utility>
#include <vector>

#include <bdpgo/core/rng.hpp>
#include <bdpgo/io/generators.hpp>

namespace bdpgo::io::detail {

struct MeasuredPair {
  VertexIndex from;
  VertexIndex to;
};

// Builds both graphs. Pairs (i, i+1) are the odometry the initial values are composed from; the
// trajectory must contain all of them.
template <int D>
GeneratedDataset<D> Synthesize(const std::vector<Pose<D>>& truth,
                               std::vector<MeasuredPair> pairs,
                               const MeasurementNoise& noise,
                               Rng* rng);

// Keeps round(fraction · |candidates|) of the candidates, chosen uniformly without replacement.
std::vector<MeasuredPair> SampleFraction(std::vector<MeasuredPair> candidates,
                                         double fraction,
                                         Rng* rng);

// The pairs (k, k+1) for k < n − 1: the odometry of a trajectory of n poses.
std::vector<MeasuredPair> OdometryChain(VertexIndex n);

// n poses along a smooth curve: pose k sits at position(k), its x axis follows the curve and its
// z axis points along up(k).
std::vector<Pose<3>> PosesAlongCurve(VertexIndex n,
                                     const std::function<Eigen::Vector3d(double)>& position,
                                     const std::function<Eigen::Vector3d(double)>& up);

// A uniformly distributed random rotation.
Eigen::Matrix3d RandomRotation(Rng* rng);

// A rotation whose x axis is `forward` and whose z axis is `up` (both re-orthogonalized).
Eigen::Matrix3d FrameFromForwardUp(const Eigen::Vector3d& forward, const Eigen::Vector3d& up);

Status CheckRange(std::string_view name, double value, double low, double high);

}  // namespace bdpgo::io::detail
