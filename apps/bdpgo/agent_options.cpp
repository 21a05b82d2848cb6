#include "agent_options.hpp"

namespace bdpgo::cli {

void AddAgentOptions(CLI::App* command, AgentCliOptions* options) {
  swarm::AgentOptions& a = options->agent;
  command->add_option("--method", options->method, "baseline or proposed")
      ->check(CLI::IsMember({"baseline", "proposed"}))
      ->capture_default_str();
  command->add_option("--solver", options->solver, "dgs or asapp (initialized by DGS)")
      ->check(CLI::IsMember({"dgs", "asapp"}))
      ->capture_default_str();
  command->add_option("--weights", options->weights, "DGS edge weights: information or unit")
      ->check(CLI::IsMember({"information", "unit"}))
      ->capture_default_str();
  command->add_option("--solve-period", a.solve_period_s, "Seconds between DPGO sessions")
      ->capture_default_str();
  command->add_option("--interval", a.repartition_interval, "Keyframes between repartitions (dn)")
      ->capture_default_str();
  command
      ->add_option("--factor-tolerance",
                   a.factor_balance.tolerance,
                   "The main moves poses until every part's predicted DGS work is within this "
                   "fraction of the mean, after each repartition and before each session (0: off; "
                   "on Cubicle it left the sessions further from the optimum)")
      ->check(CLI::Range(0.0, 1.0))
      ->capture_default_str();
  command
      ->add_option("--round-timeout",
                   a.session.round_timeout_s,
                   "Seconds a DGS round waits for a peer's values")
      ->capture_default_str();
  command
      ->add_option("--dgs-threshold",
                   options->dgs_threshold,
                   "DGS change threshold of both stages (the paper's protocol: 0.1)")
      ->capture_default_str();
  command
      ->add_option("--relaxation",
                   a.session.relaxation,
                   "DGS relaxation γ in (0, 2): SOR above 1 (1.3 diverged on Intel)")
      ->capture_default_str();
  command
      ->add_option("--asapp-duration",
                   a.session.asapp_duration_s,
                   "Seconds of ASAPP steps after DGS in each session (solver asapp)")
      ->capture_default_str();
}

void FinishAgentOptions(AgentCliOptions* options) {
  swarm::AgentOptions& a = options->agent;
  const bool known = swarm::FromString(options->method, &a.method) &&
                     swarm::FromString(options->solver, &a.solver);
  BDPGO_ASSERT(known, "the parser checks the choices");
  a.session.weighting =
      options->weights == "unit" ? ChordalWeighting::kUnit : ChordalWeighting::kSeSync;
  a.session.rotation_threshold = options->dgs_threshold;
  a.session.pose_threshold = options->dgs_threshold;
}

}  // namespace bdpgo::cli
