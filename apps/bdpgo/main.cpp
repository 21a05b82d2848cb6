// bdpgo: the command-line program. This is the only place that parses argv.
#include <CLI/CLI.hpp>

#include <bdpgo/core/warm_heap.hpp>

#include "cli_common.hpp"
#include "commands.hpp"

int main(int argc, char** argv) {
  bdpgo::KeepFreedMemory();  // for every command's timings, not only the distributed runs'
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
