#include "partitioner_options.hpp"

namespace bdpgo::cli {

void AddPartitionerOptions(CLI::App* command, PartitionerOptions* options) {
  command->add_option("--robots", options->scenario.robots, "Robots of the swarm")
      ->capture_default_str();
  command->add_option("--seed", options->scenario.seed, "Seed of the scenario and the partitioners")
      ->capture_default_str();
  command->add_option("--backend", options->backend, "Repartitioning backend")
      ->check(CLI::IsMember(partition::RepartitionBackendNames()))
      ->capture_default_str();
  command
      ->add_option("--interval",
                   options->incremental.repartition_interval,
                   "Keyframes between repartitions (dn)")
      ->capture_default_str();
  command
      ->add_option("--growth-trigger",
                   options->incremental.growth_trigger,
                   "Also repartition when the graph grew by this fraction (0: off)")
      ->capture_default_str();
  command
      ->add_option("--fennel-nu",
                   options->incremental.fennel.nu,
                   "FENNEL load limit: parts fill up at nu*n/k")
      ->capture_default_str();
  command->add_flag("--current-capacity",
                    options->incremental.fennel.capacity_from_current_size,
                    "FENNEL load limit from the vertices placed so far, not the expected count");
  command
      ->add_option("--migration-cost",
                   options->incremental.repartition.migration_cost,
                   "em, in cut edges per move")
      ->capture_default_str();
  command
      ->add_option("--tolerance",
                   options->incremental.repartition.imbalance_tolerance,
                   "Repartition imbalance tolerance")
      ->capture_default_str();
}

Status FinishPartitionerOptions(PartitionerOptions* options) {
  const bool known =
      partition::FromString(options->backend, &options->incremental.repartition.backend);
  BDPGO_ASSERT(known, "the parser checks the choices");
  options->incremental.num_parts = static_cast<std::size_t>(std::max(options->scenario.robots, 0));
  options->incremental.repartition.seed = options->scenario.seed;
  BDPGO_RETURN_IF_ERROR(options->scenario.Validate());
  return options->incremental.Validate();
}

}  // namespace bdpgo::cli
