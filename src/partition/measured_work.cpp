#include <algorithm>
#include <cmath>

#include <fmt/format.h>

#include <bdpgo/core/assert.hpp>
#include <bdpgo/partition/factor_work.hpp>
#include <bdpgo/partition/measured_work.hpp>

namespace bdpgo::partition {
namespace {

// Each part's poses, for the parts up to the highest label.
std::vector<std::size_t> PosesByPart(std::span<const PartId> labels) {
  std::vector<std::size_t> poses;
  for (PartId p : labels) {
    if (p == kNoPart) continue;
    if (p >= poses.size()) poses.resize(p + 1, 0);
    ++poses[p];
  }
  return poses;
}

Status CheckTimes(std::span<const double> seconds_by_part, std::span<const std::size_t> poses) {
  if (seconds_by_part.size() < poses.size()) {
    return Status::InvalidArgument(fmt::format(
        "{} robot times for a partition of {} parts", seconds_by_part.size(), poses.size()));
  }
  for (std::size_t p = 0; p < seconds_by_part.size(); ++p) {
    const std::size_t part_poses = p < poses.size() ? poses[p] : 0;
    const double t = seconds_by_part[p];
    if (!(t >= 0.0) || !std::isfinite(t)) {
      return Status::InvalidArgument(
          fmt::format("robot {}: its time {:g} s is not a finite non-negative number", p, t));
    }
    if (t == 0.0 && part_poses > 0) {
      return Status::InvalidArgument(
          fmt::format("robot {}: its part has {} poses but its time is 0", p, part_poses));
    }
  }
  return Status::Ok();
}

}  // namespace

Status MeasuredWorkScales::Observe(const Adjacency& graph,
                                   std::span<const PartId> labels,
                                   std::span<const double> seconds_by_part,
                                   bool flagged_pose_stage,
                                   int dimension) {
  BDPGO_ASSERT(labels.size() == graph.num_vertices(), "one label per vertex");
  const std::size_t num_parts = seconds_by_part.size();
  std::vector<std::size_t> poses = PosesByPart(labels);
  BDPGO_RETURN_IF_ERROR(CheckTimes(seconds_by_part, poses));
  poses.resize(num_parts, 0);
  const std::vector<double> predicted =
      PartFactorWork(graph, labels, num_parts, flagged_pose_stage, dimension);
  double total_time = 0.0;
  double total_work = 0.0;
  for (std::size_t p = 0; p < num_parts; ++p) {
    if (poses[p] == 0) continue;
    total_time += seconds_by_part[p];
    total_work += predicted[p];
  }
  std::vector<double> part_factor(num_parts, 1.0);
  for (std::size_t p = 0; p < num_parts; ++p) {
    if (poses[p] == 0 || !(predicted[p] > 0.0)) continue;
    const double measured_over_predicted =
        (seconds_by_part[p] / total_time) / (predicted[p] / total_work);
    part_factor[p] =
        std::clamp(measured_over_predicted, kMeasuredScaleBound, 1.0 / kMeasuredScaleBound);
  }
  pose_factor_.assign(labels.size(), 1.0);
  for (VertexIndex v = 0; v < labels.size(); ++v) {
    if (labels[v] < num_parts) pose_factor_[v] = part_factor[labels[v]];
  }
  return Status::Ok();
}

std::vector<double> MeasuredWorkScales::PartScales(std::span<const PartId> labels,
                                                   std::size_t num_parts) const {
  std::vector<double> sum(num_parts, 0.0);
  std::vector<std::size_t> poses(num_parts, 0);
  for (VertexIndex v = 0; v < labels.size(); ++v) {
    if (labels[v] >= num_parts) continue;
    sum[labels[v]] += v < pose_factor_.size() ? pose_factor_[v] : 1.0;
    ++poses[labels[v]];
  }
  std::vector<double> scale(num_parts, 1.0);
  for (std::size_t p = 0; p < num_parts; ++p) {
    if (poses[p] > 0) scale[p] = sum[p] / static_cast<double>(poses[p]);
  }
  return scale;
}

}  // namespace bdpgo::partition
