// How `solve` and `demo` show a solver Summary.
#pragma once

#include <optional>

#include <nlohmann/json.hpp>

#include <bdpgo/solver/summary.hpp>
#include <bdpgo/solver/trajectory_error.hpp>

namespace bdpgo::cli {

// Trajectory errors against ground truth, when one was given.
struct GroundTruthErrors {
  solver::TrajectoryError input;
  solver::TrajectoryError final;
};

nlohmann::json ToJson(const solver::Summary& summary,
                      const std::optional<GroundTruthErrors>& errors);
void PrintSummary(const solver::Summary& summary, const std::optional<GroundTruthErrors>& errors);

}  // namespace bdpgo::cli
