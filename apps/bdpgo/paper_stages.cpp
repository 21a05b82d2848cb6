#include "paper_stages.hpp"

#include <cerrno>
#include <chrono>
#include <cstring>
#include <fcntl.h>
#include <fstream>
#include <spawn.h>
#include <sys/wait.h>

#include <fmt/format.h>

extern char** environ;

namespace bdpgo::cli {
namespace {

namespace fs = std::filesystem;

std::filesystem::path StampPath(const PaperStage& stage, const fs::path& out_dir) {
  return out_dir / "results" / (stage.name + ".stamp");
}

// The options each benchmark gets in a quick run: enough to exercise every path, minutes less.
std::vector<std::string> QuickArgs(const std::string& bench) {
  if (bench == "central") return {"--repeat", "1"};
  if (bench == "partition") return {"--seeds", "1"};
  if (bench == "dgs") return {"--max-solves", "2", "--seeds", "1", "--no-full-graph"};
  if (bench == "asapp") return {"--max-solves", "1", "--time-budget", "0.02"};
  if (bench == "split") return {"--seeds", "1"};
  return {};
}

// `bdpgo bench <bench>`, its files named after the stage (by default the benchmark).
PaperStage BenchStage(const std::string& bench,
                      const std::string& title,
                      const PaperOptions& options,
                      bool has_grid,
                      const std::string& name = {}) {
  PaperStage stage;
  stage.name = name.empty() ? bench : name;
  stage.title = title;
  stage.output = fs::path("results") / (stage.name + ".md");
  stage.artefact = fs::path("results") / (stage.name + ".csv");
  stage.args = {"bench", bench, "--data-dir", options.data_dir};
  if (has_grid) {
    stage.args.push_back("--grid-side");
    stage.args.push_back(std::to_string(options.grid_side));
  }
  stage.args.push_back("--csv");
  stage.args.push_back((options.out_dir / stage.artefact).string());
  if (options.quick) {
    for (std::string& arg : QuickArgs(bench)) stage.args.push_back(std::move(arg));
  }
  return stage;
}

// The benchmark again, on partitions balanced by more than the pose count (partition.md): the
// stage `bench`_`suffix`, with the partitioner options `balance`.
PaperStage BalancedStage(const std::string& bench,
                         const std::string& suffix,
                         const std::string& title,
                         const std::vector<std::string>& balance,
                         const PaperOptions& options) {
  PaperStage stage = BenchStage(bench, title, options, true, bench + "_" + suffix);
  stage.args.insert(stage.args.end(), balance.begin(), balance.end());
  return stage;
}

PaperStage PlotStage(const std::string& image,
                     const std::string& title,
                     const fs::path& dataset,
                     const PaperOptions& options,
                     std::vector<std::string> extra) {
  PaperStage stage;
  stage.name = image;
  stage.title = title;
  stage.output = fs::path("results") / (image + ".log");
  stage.artefact = fs::path("images") / (image + ".png");
  stage.args = {"plot",
                dataset.string(),
                "--robots",
                "10",
                "-o",
                (options.out_dir / stage.artefact).string()};
  for (std::string& arg : extra) stage.args.push_back(std::move(arg));
  return stage;
}

Status WriteStamp(const fs::path& path, const StageRecord& record) {
  std::ofstream out(path);
  out << record.command << '\n' << fmt::format("{:.1f}", record.seconds) << '\n';
  if (!out)
    return Status::IoError(fmt::format("{}: cannot write the stage's stamp", path.string()));
  return Status::Ok();
}

// Runs `program args` with its standard output into `output`; the exit status.
Result<int> Spawn(const fs::path& program,
                  const std::vector<std::string>& args,
                  const fs::path& output) {
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(
      &actions, STDOUT_FILENO, output.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  std::vector<std::string> argv_strings = {program.string()};
  argv_strings.insert(argv_strings.end(), args.begin(), args.end());
  std::vector<char*> argv;
  for (std::string& s : argv_strings) argv.push_back(s.data());
  argv.push_back(nullptr);
  pid_t pid = 0;
  const int spawned = posix_spawn(&pid, program.c_str(), &actions, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  if (spawned != 0) {
    return Status::IoError(
        fmt::format("cannot run {}: {}", program.string(), std::strerror(spawned)));
  }
  int wait_status = 0;
  while (waitpid(pid, &wait_status, 0) < 0) {
    if (errno != EINTR) return Status::IoError("lost the stage's process");
  }
  if (WIFSIGNALED(wait_status)) return 128 + WTERMSIG(wait_status);
  return WEXITSTATUS(wait_status);
}

}  // namespace

std::vector<PaperStage> PaperStages(const PaperOptions& options,
                                    std::vector<std::string>* skipped) {
  const fs::path data(options.data_dir);
  const fs::path intel = data / "input_INTEL_g2o.g2o";
  const fs::path torus = data / "torus3D.g2o";
  const std::vector<std::string> kPoseCounts = {"--balance", "poses"};
  const std::vector<std::string> kDgsWork = {"--balance", "work"};
  std::vector<PaperStage> stages = {
      BenchStage("central", "the central reference solver", options, true),
      BenchStage("partition", "Table I, partitioning", options, true),
      BenchStage("dgs", "Table II, DGS", options, true),
      BenchStage("asapp", "Table III, ASAPP", options, true),
      BalancedStage(
          "dgs", "poses", "Table II on pose-count-balanced partitions", kPoseCounts, options),
      BalancedStage("dgs", "work", "Table II on parts sized by their DGS work", kDgsWork, options),
      BalancedStage("dgs",
                    "feedback",
                    "Table II with the partitioner's time feedback",
                    {"--time-feedback"},
                    options),
      BalancedStage("dgs",
                    "coarse",
                    "Table II with DGS's coarse correction",
                    {"--coarse-correction"},
                    options),
      BalancedStage("dgs",
                    "combined",
                    "Table II with all of bdpgo's additions to DGS",
                    {"--translation-stage", "--coarse-correction"},
                    options),
      BalancedStage(
          "asapp", "poses", "Table III on pose-count-balanced partitions", kPoseCounts, options),
  };
  const bool has_intel = fs::exists(intel);
  if (has_intel) {
    stages.push_back(BenchStage("split", "the network-split experiment", options, false));
    stages.push_back(PlotStage("intel_partition", "Intel's final partition", intel, options, {}));
    stages.push_back(PlotStage(
        "intel_metrics", "Intel's partition metrics", intel, options, {"--kind", "metrics"}));
    stages.push_back(PlotStage("intel_split",
                               "Intel's sub-swarms",
                               intel,
                               options,
                               {"--kind", "subswarms", "--seed", "2"}));
    std::vector<std::string> convergence = {"--kind", "convergence"};
    if (options.quick) convergence.insert(convergence.end(), {"--time-budget", "0.1"});
    stages.push_back(PlotStage(
        "intel_convergence", "Intel's convergence", intel, options, std::move(convergence)));
  } else {
    for (const char* name :
         {"split", "intel_partition", "intel_metrics", "intel_split", "intel_convergence"})
      skipped->push_back(name);
  }
  if (fs::exists(torus)) {
    stages.push_back(PlotStage("torus_partition", "Torus's final partition", torus, options, {}));
  } else {
    skipped->push_back("torus_partition");
  }
  return stages;
}

std::string CommandLine(const PaperStage& stage) {
  std::string line = "bdpgo";
  for (const std::string& arg : stage.args) line += " " + arg;
  return line;
}

std::optional<StageRecord> FinishedEarlier(const PaperStage& stage, const fs::path& out_dir) {
  std::ifstream in(StampPath(stage, out_dir));
  StageRecord record;
  if (!std::getline(in, record.command) || !(in >> record.seconds)) return std::nullopt;
  if (record.command != CommandLine(stage)) return std::nullopt;
  if (!fs::exists(out_dir / stage.output) || !fs::exists(out_dir / stage.artefact))
    return std::nullopt;
  return record;
}

Result<StageRecord> RunStage(const PaperStage& stage,
                             const fs::path& program,
                             const fs::path& out_dir) {
  std::error_code error;
  fs::remove(StampPath(stage, out_dir), error);
  const fs::path partial = out_dir / (stage.output.string() + ".partial");
  const auto start = std::chrono::steady_clock::now();
  Result<int> exit_status = Spawn(program, stage.args, partial);
  if (!exit_status.ok()) return exit_status.status();
  if (*exit_status != 0) {
    return Status::FailedPrecondition(
        fmt::format("stage {} failed with exit status {} (its output so far: {}); "
                    "run `bdpgo bench paper` again to resume from it",
                    stage.name,
                    *exit_status,
                    partial.string()));
  }
  fs::rename(partial, out_dir / stage.output, error);
  if (error) {
    return Status::IoError(
        fmt::format("{}: cannot move into place: {}", partial.string(), error.message()));
  }
  StageRecord record;
  record.command = CommandLine(stage);
  record.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  BDPGO_RETURN_IF_ERROR(WriteStamp(StampPath(stage, out_dir), record));
  return record;
}

}  // namespace bdpgo::cli
