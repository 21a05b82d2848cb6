// The stages of `bdpgo bench paper`: each is one bdpgo command (a benchmark or a plot) run as a
// child process, whose standard output is kept as a file. A stage is done when its output and
// its stamp (the command it ran, and how long it took) are there and the command is the one the
// current options give; so an interrupted or failed run resumes where it stopped.
#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include <bdpgo/core/status.hpp>

namespace bdpgo::cli {

struct PaperOptions {
  std::string data_dir;
  std::filesystem::path out_dir = "docs";  // results.md, results/, images/
  int grid_side = 20;
  bool quick = false;  // few solves and seeds: a check that everything runs, not a result
  bool fresh = false;  // run every stage again
};

struct PaperStage {
  std::string name;                // also the stem of its files in results/
  std::string title;               // what the progress line says
  std::vector<std::string> args;   // of bdpgo
  std::filesystem::path output;    // its standard output, under out_dir
  std::filesystem::path artefact;  // the file it makes (CSV or image), under out_dir
};

// What the stamp of a finished stage says.
struct StageRecord {
  std::string command;
  double seconds = 0.0;
};

// The stages for `options`, in the order they run. Stages whose dataset file is not in the data
// folder are left out (their names are in *skipped).
std::vector<PaperStage> PaperStages(const PaperOptions& options, std::vector<std::string>* skipped);

// The command line of a stage, as its stamp records it.
std::string CommandLine(const PaperStage& stage);

// The record of a stage finished earlier with the same command, if any.
std::optional<StageRecord> FinishedEarlier(const PaperStage& stage,
                                           const std::filesystem::path& out_dir);

// Runs the stage with `program` (this bdpgo), its progress on our stderr; on success moves its
// output into place and writes its stamp.
Result<StageRecord> RunStage(const PaperStage& stage,
                             const std::filesystem::path& program,
                             const std::filesystem::path& out_dir);

}  // namespace bdpgo::cli
