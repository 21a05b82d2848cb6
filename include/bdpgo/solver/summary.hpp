// What every solve reports. The CLI and the benchmarks print or serialize this and nothing else.
#pragma once

#include <string>
#include <string_view>

namespace bdpgo::solver {

enum class TerminationType {
  kConverged,      // a convergence tolerance was met
  kNoConvergence,  // the iteration or time limit was reached first
  kFailure,        // the solver could not proceed (e.g. a singular system)
};
const char* ToString(TerminationType type);

// Both cost units of a set of poses (see core/costs.hpp).
struct Costs {
  double chi2 = 0.0;     // g2o χ², Σ eᵀΩe
  double chordal = 0.0;  // chordal F with SE-Sync weights
};

struct Summary {
  std::string solver;          // "central", …
  std::string cost;            // the cost minimized: "chi2" or "chordal"
  std::string initialization;  // where the iterations started: "chordal" or "file"
  TerminationType termination = TerminationType::kFailure;
  std::string message;  // the solver's own words on why it stopped
  int iterations = 0;
  double initialization_time_s = 0.0;
  double time_s = 0.0;  // the iterations alone, without the initialization
  Costs input;          // at the values the caller passed in
  Costs initial;        // where the iterations started (after the initialization)
  Costs final;

  [[nodiscard]] bool IsSolutionUsable() const { return termination != TerminationType::kFailure; }
  // One line for logs.
  [[nodiscard]] std::string BriefReport() const;
};

}  // namespace bdpgo::solver
