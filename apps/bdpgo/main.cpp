// bdpgo: the command-line program. This is the only place that parses argv.
#include <malloc.h>

#include <CLI/CLI.hpp>

#include "cli_common.hpp"
#include "commands.hpp"

namespace {

// Freed memory stays in the process for reuse, as in a robot's long-running process. glibc's
// defaults give the top of the heap back to the kernel, so each solve paid page faults again for
// its factors, counted in the robot's CPU time: a robot whose turn came last in a round, when the
// heap had to grow, took up to 40 % longer to factor the same matrix (Cubicle, 10 robots).
void KeepFreedMemory() {
  constexpr int kMaxMmapThreshold = 32 << 20;  // glibc's largest on 64-bit systems
  constexpr int kTrimThreshold = 1 << 30;
  mallopt(M_MMAP_THRESHOLD, kMaxMmapThreshold);
  mallopt(M_TRIM_THRESHOLD, kTrimThreshold);
}

}  // namespace

int main(int argc, char** argv) {
  KeepFreedMemory();
  CLI::App app{
      "bdpgo: balanced distributed pose graph optimization for robot swarms.\n"
      "Run 'bdpgo COMMAND --help' for the options of a command."};
  app.require_subcommand(1);
  int exit_code = bdpgo::cli::kExitOk;
  bdpgo::cli::AddInfoCommand(&app, &exit_code);
  bdpgo::cli::AddGenerateCommand(&app, &exit_code);
  bdpgo::cli::AddSolveCommand(&app, &exit_code);
  bdpgo::cli::AddScenarioCommand(&app, &exit_code);
  bdpgo::cli::AddSimulateCommand(&app, &exit_code);
  bdpgo::cli::AddAgentCommand(&app, &exit_code);
  bdpgo::cli::AddPlotCommand(&app, &exit_code);
  bdpgo::cli::AddReplayCommand(&app, &exit_code);
  bdpgo::cli::AddPartitionCommand(&app, &exit_code);
  bdpgo::cli::AddDemoCommand(&app, &exit_code);
  bdpgo::cli::AddBenchCommand(&app, &exit_code);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int code = app.exit(e);
    return code == 0 ? bdpgo::cli::kExitOk : bdpgo::cli::kExitBadInput;
  }
  return exit_code;
}
