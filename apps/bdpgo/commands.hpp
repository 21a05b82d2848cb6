// The subcommands of `bdpgo`. Each Add…Command registers its subcommand on `app`; when the
// subcommand runs, its callback stores the process exit code in *exit_code.
#pragma once

#include <CLI/CLI.hpp>

namespace bdpgo::cli {

void AddInfoCommand(CLI::App* app, int* exit_code);
void AddGenerateCommand(CLI::App* app, int* exit_code);
void AddSolveCommand(CLI::App* app, int* exit_code);
void AddDemoCommand(CLI::App* app, int* exit_code);
void AddBenchCommand(CLI::App* app, int* exit_code);
void AddPartitionCommand(CLI::App* app, int* exit_code);
void AddScenarioCommand(CLI::App* app, int* exit_code);
void AddSimulateCommand(CLI::App* app, int* exit_code);
void AddAgentCommand(CLI::App* app, int* exit_code);
void AddPlotCommand(CLI::App* app, int* exit_code);
void AddReplayCommand(CLI::App* app, int* exit_code);
// Registers `partition` under the `bench` command.
void AddBenchPartitionCommand(CLI::App* bench, int* exit_code);
// Registers `dgs` and `asapp` under the `bench` command.
void AddBenchSolverCommands(CLI::App* bench, int* exit_code);
// Registers `split` (the network-split experiment) under the `bench` command.
void AddBenchSplitCommand(CLI::App* bench, int* exit_code);
// Registers `paper` (the whole evaluation into docs/results.md) under the `bench` command.
void AddBenchPaperCommand(CLI::App* bench, int* exit_code);
// Registers `lcm` (transfer times over LCM) under the `bench` command.
void AddBenchLcmCommand(CLI::App* bench, int* exit_code);

}  // namespace bdpgo::cli
