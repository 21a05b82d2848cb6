#include "solve_report.hpp"

#include <fmt/format.h>

namespace bdpgo::cli {

nlohmann::json ToJson(const solver::Summary& s, const std::optional<GroundTruthErrors>& errors) {
  nlohmann::json document = {
      {"solver", s.solver},
      {"cost", s.cost},
      {"initialization", s.initialization},
      {"termination", solver::ToString(s.termination)},
      {"message", s.message},
      {"iterations", s.iterations},
      {"time_s", s.time_s},
      {"initialization_time_s", s.initialization_time_s},
      {"input_cost_chi2", s.input.chi2},
      {"input_cost_chordal", s.input.chordal},
      {"initial_cost_chi2", s.initial.chi2},
      {"initial_cost_chordal", s.initial.chordal},
      {"final_cost_chi2", s.final.chi2},
      {"final_cost_chordal", s.final.chordal},
  };
  if (errors) {
    const auto add = [&](const char* stage, const solver::TrajectoryError& e) {
      document[fmt::format("{}_ate_translation_m", stage)] = e.translation_rmse;
      document[fmt::format("{}_ate_rotation_deg", stage)] = e.rotation_rmse_deg;
    };
    add("input", errors->input);
    add("final", errors->final);
  }
  return document;
}

void PrintSummary(const solver::Summary& s, const std::optional<GroundTruthErrors>& errors) {
  fmt::print("  {} solver, {} cost, initialized from {} ({:.3f} s)\n",
             s.solver,
             s.cost,
             s.initialization,
             s.initialization_time_s);
  fmt::print("  {}: {} after {} iterations in {:.3f} s\n",
             solver::ToString(s.termination),
             s.message,
             s.iterations,
             s.time_s);
  fmt::print("  {:<10} {:>16} {:>16}", "", "chi2", "chordal");
  if (errors) fmt::print(" {:>12} {:>12}", "ATE [m]", "ATE [deg]");
  fmt::print("\n");
  const auto row =
      [&](const char* stage, const solver::Costs& c, const solver::TrajectoryError* e) {
        fmt::print("  {:<10} {:>16.6f} {:>16.6f}", stage, c.chi2, c.chordal);
        if (e != nullptr)
          fmt::print(" {:>12.4f} {:>12.4f}", e->translation_rmse, e->rotation_rmse_deg);
        fmt::print("\n");
      };
  row("input", s.input, errors ? &errors->input : nullptr);
  row("initial", s.initial, nullptr);
  row("final", s.final, errors ? &errors->final : nullptr);
}

}  // namespace bdpgo::cli
