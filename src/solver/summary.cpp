#include <fmt/format.h>

#include <bdpgo/solver/summary.hpp>

namespace bdpgo::solver {

const char* ToString(TerminationType type) {
  switch (type) {
    case TerminationType::kConverged:
      return "converged";
    case TerminationType::kNoConvergence:
      return "no_convergence";
    case TerminationType::kFailure:
      return "failure";
  }
  return "unknown";
}

std::string Summary::BriefReport() const {
  return fmt::format(
      "{} ({} cost, {} init): {} after {} iterations in {:.3f} s; chi2 {:.6g} -> {:.6g}, "
      "chordal {:.6g} -> {:.6g}",
      solver,
      cost,
      initialization,
      ToString(termination),
      iterations,
      time_s,
      initial.chi2,
      final.chi2,
      initial.chordal,
      final.chordal);
}

}  // namespace bdpgo::solver
