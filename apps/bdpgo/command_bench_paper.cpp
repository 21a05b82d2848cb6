// `bdpgo bench paper`: the paper's whole evaluation (Tables I–III, the network-split experiment
// and the plots) into docs/results.md, stage by stage, resuming where a previous run stopped.
#include <fmt/format.h>

#include <bdpgo/io/dataset.hpp>

#include "cli_common.hpp"
#include "commands.hpp"
#include "paper_stages.hpp"
#include "results_page.hpp"

namespace bdpgo::cli {
namespace {

namespace fs = std::filesystem;

std::string PaperCommandLine(const PaperOptions& options) {
  std::string line = fmt::format("bdpgo bench paper --data-dir {}", options.data_dir);
  if (options.out_dir != "docs") line += " --out " + options.out_dir.string();
  if (options.grid_side != 20) line += fmt::format(" --grid-side {}", options.grid_side);
  if (options.quick) line += " --quick";
  return line;
}

Status MakeFolders(const fs::path& out_dir) {
  std::error_code error;
  for (const char* folder : {"results", "images"}) {
    fs::create_directories(out_dir / folder, error);
    if (error) {
      return Status::IoError(fmt::format(
          "{}: cannot create the folder: {}", (out_dir / folder).string(), error.message()));
    }
  }
  return Status::Ok();
}

int RunBenchPaper(const PaperOptions& options) {
  if (options.grid_side < 2) {
    return ReportError(Status::InvalidArgument(
        fmt::format("--grid-side {} must be at least 2", options.grid_side)));
  }
  if (!fs::is_directory(options.data_dir)) {
    return ReportError(Status::NotFound(
        fmt::format("--data-dir {}: no such folder (it holds the paper's g2o datasets; see "
                    "../shared/datasets/README.md)",
                    options.data_dir)));
  }
  if (const Status made = MakeFolders(options.out_dir); !made.ok()) return ReportError(made);
  ResultsPage page;
  page.command = PaperCommandLine(options);
  const std::vector<PaperStage> stages = PaperStages(options, &page.skipped);
  const fs::path program = fs::read_symlink("/proc/self/exe");
  for (std::size_t k = 0; k < stages.size(); ++k) {
    const PaperStage& stage = stages[k];
    const std::string counter =
        fmt::format("bench paper, stage {} of {} ({})", k + 1, stages.size(), stage.title);
    std::optional<StageRecord> record;
    if (!options.fresh) record = FinishedEarlier(stage, options.out_dir);
    if (record) {
      fmt::print(stderr, "{}: done earlier ({:.1f} min), kept\n", counter, record->seconds / 60.0);
    } else {
      fmt::print(stderr, "{}: {}\n", counter, CommandLine(stage));
      Result<StageRecord> ran = RunStage(stage, program, options.out_dir);
      if (!ran.ok()) return ReportError(ran.status());
      record = *ran;
    }
    page.stages.push_back({stage, *record});
  }
  for (const std::string& name : page.skipped)
    fmt::print(stderr,
               "bdpgo: note: stage {} skipped: its dataset is not in {}\n",
               name,
               options.data_dir);
  if (const Status written = WriteResultsPage(page, options.out_dir); !written.ok())
    return ReportError(written);
  fmt::print("wrote {}\n", (options.out_dir / "results.md").string());
  return kExitOk;
}

}  // namespace

void AddBenchPaperCommand(CLI::App* bench, int* exit_code) {
  auto options = std::make_shared<PaperOptions>();
  options->data_dir = io::DefaultDataDir().string();
  CLI::App* command = bench->add_subcommand(
      "paper",
      "The paper's whole evaluation into docs/results.md: Tables I-III, the network split, plots\n"
      "  e.g. bdpgo bench paper --data-dir ../shared/datasets   (about 70 minutes; resumable)\n"
      "       bdpgo bench paper --quick --out /tmp/check          (a few minutes: does it all "
      "run?)");
  command->add_option("--data-dir", options->data_dir, "Folder with the g2o datasets")
      ->capture_default_str();
  command->add_option("--out", options->out_dir, "Folder for results.md, results/ and images/")
      ->capture_default_str();
  command->add_option("--grid-side", options->grid_side, "Lattice side of the generated Grid")
      ->capture_default_str();
  command->add_flag("--quick",
                    options->quick,
                    "Few solves and seeds: checks that every stage runs; not a result");
  command->add_flag("--fresh", options->fresh, "Run every stage again, even those done earlier");
  command->callback([options, exit_code] { *exit_code = RunBenchPaper(*options); });
}

}  // namespace bdpgo::cli
