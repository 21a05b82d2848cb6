#include <memory>

#include <fmt/format.h>

#include "cli_common.hpp"
#include "commands.hpp"
#include "graph_statistics.hpp"

namespace bdpgo::cli {
namespace {

struct InfoOptions {
  std::string path;
  io::ReadOptions read;
  CommonOptions common;
};

int RunInfo(const InfoOptions& options) {
  Result<AnyPoseGraph> graph = LoadGraph(options.path, options.read);
  if (!graph.ok()) return ReportError(graph.status());
  const GraphStatistics statistics = ComputeStatistics(*graph);
  if (options.common.json) {
    nlohmann::json document = ToJson(statistics);
    document["path"] = options.path;
    PrintJson(document);
  } else {
    fmt::print("{}\n", options.path);
    PrintStatistics(statistics);
  }
  return kExitOk;
}

}  // namespace

void AddInfoCommand(CLI::App* app, int* exit_code) {
  auto options = std::make_shared<InfoOptions>();
  CLI::App* command =
      app->add_subcommand("info",
                          "Describe a g2o file or a multi-robot folder\n"
                          "  e.g. bdpgo info ../shared/datasets/torus3D.g2o --json");
  command->add_option("path", options->path, "g2o file, or folder with 0.g2o, 1.g2o, ...")
      ->required();
  command->add_flag("--strict",
                    options->read.strict,
                    "Reject information matrices that are not positive definite instead of "
                    "repairing them");
  AddCommonOptions(command, &options->common);
  command->callback([options, exit_code] { *exit_code = RunInfo(*options); });
}

}  // namespace bdpgo::cli
