// The centralized reference solver: Ceres Levenberg–Marquardt with sparse normal Cholesky
// (SuiteSparse), on the whole graph. The distributed solvers are measured against it.
#pragma once

#include <string>
#include <string_view>

#include <bdpgo/core/pose_graph.hpp>
#include <bdpgo/solver/summary.hpp>

namespace bdpgo::solver {

enum class CostType {
  kChi2,     // g2o χ² on the geodesic error (the default)
  kChordal,  // the chordal cost F with SE-Sync weights
};
const char* ToString(CostType type);
bool FromString(std::string_view name, CostType* type);

enum class InitializationType {
  kChordal,  // the chordal relaxation (the default: LM from the file's values can end in worse
             // minima)
  kFile,     // the values the graph holds
};
const char* ToString(InitializationType type);
bool FromString(std::string_view name, InitializationType* type);

struct CentralOptions {
  CostType cost = CostType::kChi2;
  InitializationType initialization = InitializationType::kChordal;
  // LM iterations, ≥ 1.
  int max_iterations = 200;
  // Relative cost decrease below which LM stops, in (0, 1).
  double function_tolerance = 1e-12;
  // Max-norm of the gradient below which LM stops, ≥ 0.
  double gradient_tolerance = 1e-12;
  // Relative step size below which LM stops, ≥ 0.
  double parameter_tolerance = 1e-10;
  // Threads for Jacobian evaluation and the linear solver, ≥ 1.
  int num_threads = 1;
  // Ceres' per-iteration log on stdout.
  bool verbose = false;

  // OK, or the first field out of range, named.
  [[nodiscard]] Status Validate() const;
};

// Optimizes the poses of `graph` in place. The gauge is fixed by GaugeAnchors (FIX-ed vertices,
// or the first vertex of each connected component). Costs in the summary are evaluated with
// core/costs.hpp, in the units of the file comment there (no ½).
template <int D>
Result<Summary> SolveCentral(PoseGraph<D>* graph, const CentralOptions& options = {});

}  // namespace bdpgo::solver
