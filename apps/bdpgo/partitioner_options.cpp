#include "partitioner_options.hpp"

#include <initializer_list>
#include <map>

#include <fmt/format.h>

#include <bdpgo/partition/factor_work.hpp>
#include <bdpgo/sim/scenario_io.hpp>

#include "cli_common.hpp"

namespace bdpgo::cli {
namespace {

// Whose work the partitioner balances for `solver`: DGS's, or else ASAPP's.
partition::WorkModel WorkModelFor(const std::string& solver) {
  return solver == "dgs" ? partition::WorkModel::kDgs : partition::WorkModel::kAsapp;
}

// `flag` choosing among `values` of a scenario enum by the names sim gives them (ToString), its
// default the name of the value `target` holds.
template <typename Enum>
void AddScenarioEnumOption(CLI::App* command,
                           const std::string& flag,
                           Enum* target,
                           std::initializer_list<Enum> values,
                           const std::string& help) {
  std::map<std::string, Enum> names;
  for (Enum value : values) names.emplace(ToString(value), value);
  command->add_option(flag, *target, help)
      ->transform(CLI::CheckedTransformer(names))
      ->default_str(ToString(*target));
}

}  // namespace

void AddPathOptions(CLI::App* command, sim::ScenarioOptions* options) {
  AddScenarioEnumOption(command,
                        "--paths",
                        &options->paths,
                        {sim::PathCover::kDepthFirst, sim::PathCover::kWalk},
                        "How the robots' paths cover the dataset: depth-first (to a random "
                        "neighbour) or walk (to the neighbour with the fewest unvisited ones: few "
                        "steps without an edge, like the paper's)");
  command->add_option("--length-ratio", options->length_ratio, "Longest over shortest robot path")
      ->capture_default_str();
}

void AddOdometryOption(CLI::App* command, sim::ScenarioOptions* options) {
  AddScenarioEnumOption(command,
                        "--odometry",
                        &options->odometry_source,
                        {sim::OdometrySource::kChordal, sim::OdometrySource::kInitial},
                        "Poses the added odometry edges are measured from, without ground truth: "
                        "chordal or initial");
}

PartBalance DefaultBalance(const std::string& solver) {
  if (solver == "asapp") return {.part_size = partition::PartSize::kWork};
  if (solver == "dgs") return {.factor_tolerance = kDgsFactorTolerance};
  return {};
}

void UseSolverDefaults(const std::string& solver, PartitionerOptions* options) {
  options->default_balance = DefaultBalance(solver);
  options->work_model = WorkModelFor(solver);
}

void MatchDgsFactorizations(const solver::DgsOptions& dgs, PartitionerOptions* options) {
  options->incremental.factor_balance.flagged_pose_stage =
      dgs.flagged_initialization && !dgs.translation_stage;
}

std::string DescribePaths(const sim::ScenarioOptions& options) {
  return fmt::format(
      "{} paths up to {}x apart", sim::ToString(options.paths), options.length_ratio);
}

std::string DescribeBalance(const partition::IncrementalOptions& options) {
  if (options.factor_balance.tolerance > 0.0) {
    return fmt::format(
        ", parts balanced by their predicted DGS work (--factor-tolerance {:g}, "
        "--factor-refine-every {}{}{})",
        options.factor_balance.tolerance,
        options.factor_refine_interval,
        options.factor_balance.flagged_pose_stage ? ""
                                                  : "; every block factoring its pose stage once",
        options.time_feedback ? "; corrected by the robots' measured times at the solve before, "
                                "--time-feedback"
                              : "");
  }
  if (options.repartition.part_size != partition::PartSize::kWork) return "";
  return options.repartition.work_model == partition::WorkModel::kDgs
             ? ", parts sized by their DGS work"
             : ", parts sized by their ASAPP work";
}

nlohmann::json BalanceJson(const partition::IncrementalOptions& options) {
  return {{"part_size", partition::ToString(options.repartition.part_size)},
          {"work_model", partition::ToString(options.repartition.work_model)},
          {"factor_tolerance", options.factor_balance.tolerance},
          {"factor_refine_interval", options.factor_refine_interval},
          {"time_feedback", options.time_feedback}};
}

void AddPartitionerOptions(CLI::App* command, PartitionerOptions* options) {
  partition::IncrementalOptions& o = options->incremental;
  command->add_option("--robots", options->scenario.robots, "Robots of the swarm")
      ->check(InRange(1, 256))
      ->capture_default_str();
  AddSeedOption(command, &options->scenario.seed, "Seed of the scenario and the partitioners");
  AddOdometryOption(command, &options->scenario);
  AddPathOptions(command, &options->scenario);
  CLI::Option* paper = command->add_flag(
      "--paper-rule",
      options->paper_rule,
      "The paper's rule: repartition every 100 keyframes only, FENNEL nu 1.1 on the expected "
      "count, Scotch");
  command
      ->add_option(
          "--backend", options->backend, "Repartitioning backend [ura-pick; paper: scotch]")
      ->check(CLI::IsMember(partition::RepartitionBackendNames()));
  const std::vector<CLI::Option*> tuning = {
      command
          ->add_option("--interval", o.repartition_interval, "Keyframes between repartitions (dn)")
          ->check(AtLeast(1))
          ->capture_default_str(),
      command
          ->add_option("--growth-trigger",
                       o.growth_trigger,
                       "Also repartition when the graph grew by this fraction (0: off)")
          ->check(InRange(0, 10))
          ->capture_default_str(),
      command->add_option("--fennel-nu", o.fennel.nu, "FENNEL load limit: parts fill up at nu*n/k")
          ->check(AtLeast(1))
          ->capture_default_str(),
      command
          ->add_option("--fennel-max-imbalance",
                       o.fennel.max_imbalance,
                       "FENNEL also fills a part up at this multiple of the smallest (0: off)")
          ->check(OffOrAtLeast(1))
          ->capture_default_str(),
      command
          ->add_option("--fennel-capacity",
                       options->fennel_capacity,
                       "Count FENNEL's load limit from the vertices placed so far or the expected "
                       "count [current]")
          ->check(CLI::IsMember({"current", "expected"})),
      command
          ->add_option("--balance",
                       options->balance,
                       "What a part's size is: its poses (the paper's), or the work its poses "
                       "bring to the solver's robots (2 per edge end + per pose 1 when DGS "
                       "solves, else ASAPP's 7 in 3D or 13 in 2D), which evens the robots' times. "
                       "Given, it turns DGS's default factor balance off [poses; work when ASAPP "
                       "solves, unless --work-tolerance or --factor-tolerance balances otherwise]")
          ->check(CLI::IsMember(partition::PartSizeNames())),
      command
          ->add_option("--work-tolerance",
                       o.repartition.work_tolerance,
                       "Repartitions also balance the solver's work (as --balance work weighs "
                       "it) to this fraction of the mean besides the pose count (0: off)")
          ->check(InRange(0, 1))
          ->capture_default_str(),
      command
          ->add_option("--fennel-max-work",
                       o.fennel.max_work_imbalance,
                       "FENNEL also fills a part up when its work would pass this multiple of the "
                       "mean (0: off)")
          ->check(OffOrAtLeast(1))
          ->capture_default_str(),
      command
          ->add_option(
              "--factor-tolerance",
              o.factor_balance.tolerance,
              fmt::format("After each repartition, move poses until every part's "
                          "predicted DGS work (its AMD factor's flops, plus {:g} per "
                          "work unit in 3D or {:g} in 2D and {:g} per block) is "
                          "within this fraction of the mean (0: off) [0; {:g} when "
                          "DGS solves ({:g} with bench dgs --time-feedback), unless "
                          "--balance, --work-tolerance or --paper-rule balances otherwise]",
                          partition::DgsWorkWeightsAt(3).per_vertex_work,
                          partition::DgsWorkWeightsAt(2).per_vertex_work,
                          partition::DgsWorkWeightsAt(3).per_block,
                          kDgsFactorTolerance,
                          kDgsFeedbackFactorTolerance))
          ->check(InRange(0, 1)),
      command
          ->add_option("--factor-refine-every",
                       o.factor_refine_interval,
                       "With --factor-tolerance: also even the predicted DGS work between "
                       "repartitions, at every multiple of this many keyframes (0: only after "
                       "them)")
          ->check(AtLeast(0))
          ->capture_default_str(),
  };
  for (CLI::Option* option : tuning) option->excludes(paper);
  command->add_option("--migration-cost", o.repartition.migration_cost, "em, in cut edges per move")
      ->check(AtLeast(0.01))
      ->capture_default_str();
  command
      ->add_option(
          "--tolerance",
          o.repartition.imbalance_tolerance,
          "Repartitions leave every part within this fraction of the mean size (see --balance)")
      ->check(InRange(0, 1))
      ->capture_default_str();
}

Status FinishPartitionerOptions(PartitionerOptions* options) {
  partition::IncrementalOptions& o = options->incremental;
  if (options->paper_rule) {
    // Keep what the paper rule leaves open: the method and the repartition costs.
    partition::IncrementalOptions rule = partition::IncrementalOptions::PaperRule(o.method);
    rule.repartition.migration_cost = o.repartition.migration_cost;
    rule.repartition.imbalance_tolerance = o.repartition.imbalance_tolerance;
    o = rule;
  }
  if (!options->backend.empty()) {
    const bool known = partition::FromString(options->backend, &o.repartition.backend);
    BDPGO_ASSERT(known, "the parser checks the choices");
  }
  if (!options->fennel_capacity.empty())
    o.fennel.capacity_from_current_size = options->fennel_capacity == "current";
  if (!options->balance.empty()) {
    const bool known = partition::FromString(options->balance, &o.repartition.part_size);
    BDPGO_ASSERT(known, "the parser checks the choices");
  } else if (!options->paper_rule && o.repartition.work_tolerance == 0.0 &&
             o.factor_balance.tolerance == 0.0) {
    o.repartition.part_size = options->default_balance.part_size;
    o.factor_balance.tolerance = options->default_balance.factor_tolerance;
  }
  o.repartition.work_model = options->work_model;
  o.num_parts = static_cast<std::size_t>(std::max(options->scenario.robots, 0));
  o.repartition.seed = options->scenario.seed;
  BDPGO_RETURN_IF_ERROR(options->scenario.Validate());
  return o.Validate();
}

PartitionerOptions WithSeedOffset(const PartitionerOptions& options, int offset) {
  BDPGO_ASSERT(offset >= 0, "seeds count up from --seed");
  PartitionerOptions shifted = options;
  shifted.scenario.seed += static_cast<std::uint64_t>(offset);
  shifted.incremental.repartition.seed = shifted.scenario.seed;
  return shifted;
}

Result<sim::AnyScenario> LoadScenario(const std::string& path,
                                      const io::ReadOptions& read,
                                      PartitionerOptions* options) {
  if (!sim::IsScenarioFile(path)) {
    Result<AnyPoseGraph> graph = LoadGraph(path, read);
    if (!graph.ok()) return graph.status();
    return sim::MakeAnyScenario(*graph, options->scenario);
  }
  Result<sim::AnyScenario> scenario = sim::ReadScenarioFile(path);
  if (!scenario.ok()) return scenario.status();
  const sim::ScenarioOptions& recorded = std::visit(
      [](const auto& sc) -> const sim::ScenarioOptions& { return sc.options; }, *scenario);
  if (static_cast<std::size_t>(recorded.robots) != options->incremental.num_parts) {
    return Status::InvalidArgument(fmt::format("{}: the scenario has {} robots, not --robots {}",
                                               path,
                                               recorded.robots,
                                               options->incremental.num_parts));
  }
  options->incremental.repartition.seed = recorded.seed;
  options->scenario = recorded;
  return scenario;
}

std::string BackendName(const partition::IncrementalOptions& options) {
  return options.method == partition::PartitionMethod::kMetis
             ? "metis"
             : partition::ToString(options.repartition.backend);
}

}  // namespace bdpgo::cli
