#include "results_page.hpp"

#include <chrono>
#include <fstream>
#include <map>
#include <sstream>
#include <sys/utsname.h>
#include <unistd.h>

#include <fmt/chrono.h>
#include <fmt/format.h>

#include "benchmark_datasets.hpp"

namespace bdpgo::cli {
namespace {

namespace fs = std::filesystem;

struct Section {
  const char* heading;
  const char* protocol;  // no numbers: they are in the tables
};

// The benchmarks' sections, by stage name, in page order.
const std::vector<std::pair<std::string, Section>>& BenchSections() {
  static const std::vector<std::pair<std::string, Section>> sections = {
      {"central",
       {"Central reference solver",
        "Levenberg–Marquardt (Ceres, one thread) from the chordal initialization, stopping at a "
        "relative cost decrease below 1e-12, on the χ² and on the chordal cost; *LM time* is the "
        "iterations alone, *init* the chordal initialization, the median of the runs. Grid is "
        "generated (`bdpgo generate grid3d`, seed 1). The chordal optimum is a different point "
        "from the χ² optimum; each is lowest in its own cost."}},
      {"partition",
       {"Partitioning (Table I)",
        "Each dataset's scenario (10 robots; the means over the scenarios of the seeds) streamed "
        "keyframe by keyframe through each method: Baseline (the robots' own trajectories), "
        "NoFennel (repartitioning only) and Proposed (FENNEL for each keyframe plus periodic "
        "repartitioning). Imbalance, cut and volume are averaged over every step of the run; the "
        "overhead is the partitioning wall time per keyframe. bdpgo's repartitioning rule is the "
        "default (`partition.md` says how and why it differs from the paper's)."}},
      {"dgs",
       {"DGS (Table II)",
        "The paper's protocol: three scenarios of each dataset (10 robots, seeds 1 to 3), a DGS "
        "solve every 10 keyframes from the raw initial values on the partition the swarm has at "
        "that moment (its parts balanced by their predicted DGS work, DGS's default, "
        "`partition.md`), evenly "
        "spaced solves over each run, the means over the three runs' solves "
        "(*lowest seed* and *highest seed*: the lowest and highest of the runs' mean final "
        "costs, the scenarios' spread). DGS: thresholds 0.1 / 0.1, at most 100 sweeps per "
        "stage, unit weights, flagged initialization, Gauss–Seidel, each connected piece of a "
        "part its own block and no connectivity fix (`solvers.md`; *add. edges* is 0). *time* "
        "is the critical path (Σ over rounds of the slowest robot's CPU time, the robots' set-up "
        "included, on a heap warmed before the clocks start), *util.* Σ t_i / (n · max t_i), "
        "costs the ½·unit-weight chordal error of distributed-mapper (the paper's unit), *comm* "
        "32 bytes per pose read per sweep. The "
        "scenarios are ours, so costs compare only roughly with the paper's. The full graphs "
        "(seed 1's): DGS with 10 robots and with 1 (the centralized two-stage solution) and the "
        "central "
        "solver in the same run; the gap is (F − F*)/F* in the SE-Sync-weighted chordal cost."}},
      {"dgs_poses",
       {"DGS on pose-count-balanced partitions",
        "Table II's protocol and DGS, on partitions balanced by pose count as the paper's "
        "(`--balance poses`), beside Table II's factor-balanced parts."}},
      {"dgs_work",
       {"DGS on parts sized by their DGS work",
        "Table II's protocol and DGS, on partitions whose parts are sized by their DGS work (2 "
        "per edge end + 1 per pose; `--balance work`), which evens the edge ends but not the "
        "factors' fill (`partition.md`)."}},
      {"dgs_feedback",
       {"DGS on partitions that learn from the robots' times",
        "Table II's protocol and DGS, the factor balance of NoFENNEL and Proposed corrected by "
        "the robots' measured times (`--time-feedback`): each part's predicted work scaled by "
        "its measured share of the robots' time over its predicted share at the swarm's solve "
        "10 keyframes before (within [0.7, 1/0.7]), carried by its poses, and the balance "
        "tightened to its default with the feedback, 1.5 % of the mean (`partition.md`). "
        "Each sampled solve is preceded by that solve, which the means do not count. The "
        "partitions follow the machine's clock, so a run's sweeps, costs and traffic differ "
        "from the next run's, within the seeds' spread."}},
      {"dgs_coarse",
       {"DGS with the coarse correction",
        "Table II's protocol on the default partitions, DGS with `--coarse-correction`: before "
        "every sweep after a stage's first, each block moves by what lowers the stage's cost "
        "most, from a small system every robot solves: its relaxed rotations by a D×D right "
        "factor (stage 1), its translations by a shift (stage 2) (`solvers.md`). Not the "
        "paper's DGS; its row entries and right-hand sides are in *comm*, as doubles to every "
        "other robot."}},
      {"dgs_combined",
       {"DGS with all of bdpgo's additions",
        "Table II's protocol on the default partitions and DGS with both options beyond the "
        "paper: `--translation-stage --coarse-correction`. Between the two stages DGS solves for "
        "the translations at the "
        "projected rotations, so that stage 2 starts from them with every separator and every "
        "robot factors its matrix once; the coarse correction moves the blocks in all three "
        "stages (`solvers.md`). The same fixed point as the paper's DGS."}},
      {"asapp",
       {"ASAPP (Table III)",
        "The same protocol on one scenario (seed 1), fewer solves per run, each a budget of "
        "simulated seconds (the paper: "
        "5 s), initialized by DGS, automatic step size, 20 ms message latency, measured step "
        "times, the parts sized by their ASAPP work (ASAPP's default, `partition.md`). *iter. "
        "imbalance* is min/max of the robots' iterations; costs are the "
        "SE-Sync-weighted chordal F (the paper's unit is not stated; its numbers are not "
        "comparable)."}},
      {"asapp_poses",
       {"ASAPP on pose-count-balanced partitions",
        "Table III's protocol and ASAPP, on partitions balanced by pose count as the paper's "
        "(`--balance poses`), beside Table III's parts sized by their work."}},
      {"split",
       {"The network-split experiment",
        "Intel, 10 robots. *split*: an ad hoc network (10 m radio range) that splits the swarm "
        "into sub-swarms; *failure*: a router network where one robot fails halfway. Per "
        "sub-swarm at the end: the keyframes its graph holds out of those made, whether it is "
        "connected, and its cost against the central optimum on the same keyframes. The paper "
        "reports this experiment in words and pictures only (its Fig. 4): three sub-swarms at "
        "the end; with Baseline each optimizes only its own robots' poses, with BDPGO each "
        "sub-swarm's graph is far more complete; a failed robot's poses are kept by the "
        "others."}},
  };
  return sections;
}

// The plots, by stage name, with their captions.
const std::vector<std::pair<std::string, std::string>>& PlotCaptions() {
  static const std::vector<std::pair<std::string, std::string>> captions = {
      {"torus_partition", "Torus, 10 robots: the final partition, Baseline beside Proposed"},
      {"intel_partition", "Intel, 10 robots: the final partition, Baseline beside Proposed"},
      {"intel_metrics", "Intel, 10 robots: imbalance, cut and volume over the run"},
      {"intel_split", "Intel, ad hoc network (10 m), scenario seed 2: each sub-swarm's graph"},
      {"intel_convergence",
       "Intel, 10 robots, Proposed: the gap to F* against time, DGS and ASAPP"},
  };
  return captions;
}

std::string MachineDescription() {
  utsname system{};
  uname(&system);
  const double memory_gib = static_cast<double>(sysconf(_SC_PHYS_PAGES)) *
                            static_cast<double>(sysconf(_SC_PAGESIZE)) / (1024.0 * 1024.0 * 1024.0);
  return fmt::format("{}, {:.0f} GiB, {} {}; bdpgo built by g++ {} ({})",
                     DescribeMachine(),
                     memory_gib,
                     system.sysname,
                     system.release,
                     __VERSION__,
                     BDPGO_BUILD_TYPE);
}

Result<std::string> ReadText(const fs::path& path) {
  std::ifstream in(path);
  if (!in) return Status::IoError(fmt::format("{}: cannot read the stage's output", path.string()));
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

void WriteHeader(const ResultsPage& page, std::ostream& out) {
  double seconds = 0.0;
  for (const FinishedStage& done : page.stages) seconds += done.record.seconds;
  out << "# Results\n\n"
      << "Generated by `" << page.command << "` (do not edit; run it again). Every number below "
      << "was measured by that command on this machine:\n\n"
      << "- " << MachineDescription() << ";\n"
      << fmt::format("- written {:%Y-%m-%d %H:%M} UTC; the stages took {:.1f} minutes in all.\n\n",
                     std::chrono::floor<std::chrono::minutes>(std::chrono::system_clock::now()),
                     seconds / 60.0)
      << "| stage | command | minutes |\n|---|---|---|\n";
  for (const FinishedStage& done : page.stages) {
    out << fmt::format("| {} | `{}` | {:.1f} |\n",
                       done.stage.name,
                       done.record.command,
                       done.record.seconds / 60.0);
  }
  for (const std::string& name : page.skipped) {
    out << fmt::format("| {} | not run: its dataset is not in the data folder | |\n", name);
  }
  out << "\n";
}

}  // namespace

Status WriteResultsPage(const ResultsPage& page, const fs::path& out_dir) {
  std::map<std::string, const FinishedStage*> by_name;
  for (const FinishedStage& done : page.stages) by_name[done.stage.name] = &done;
  std::ostringstream out;
  WriteHeader(page, out);
  for (const auto& [name, section] : BenchSections()) {
    const auto it = by_name.find(name);
    if (it == by_name.end()) continue;
    Result<std::string> tables = ReadText(out_dir / it->second->stage.output);
    if (!tables.ok()) return tables.status();
    out << "## " << section.heading << "\n\n"
        << section.protocol << " CSV: `" << it->second->stage.artefact.string() << "`.\n\n"
        << *tables << "\n";
  }
  bool heading = false;
  for (const auto& [name, caption] : PlotCaptions()) {
    const auto it = by_name.find(name);
    if (it == by_name.end()) continue;
    if (!heading) out << "## Pictures\n\n";
    heading = true;
    out << fmt::format("![{}]({})\n\n*{}* (`{}`)\n\n",
                       caption,
                       it->second->stage.artefact.string(),
                       caption,
                       it->second->record.command);
  }
  const fs::path path = out_dir / "results.md";
  std::ofstream file(path);
  file << out.str();
  if (!file)
    return Status::IoError(fmt::format("{}: cannot write the results page", path.string()));
  return Status::Ok();
}

}  // namespace bdpgo::cli
