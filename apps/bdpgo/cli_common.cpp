#include "cli_common.hpp"

#include <cmath>
#include <cstdio>
#include <iostream>
#include <utility>

#include <fmt/format.h>

#include <bdpgo/io/dataset.hpp>

namespace bdpgo::cli {

void AddCommonOptions(CLI::App* command, CommonOptions* options) {
  command->add_flag("--json", options->json, "Print one JSON object instead of the summary");
}

int ReportError(const Status& status) {
  fmt::print(stderr, "bdpgo: error: {}\n", status.message());
  switch (status.code()) {
    case StatusCode::kParseError:
    case StatusCode::kInvalidArgument:
    case StatusCode::kNotFound:
    case StatusCode::kIoError:
      return kExitBadInput;
    default:
      return kExitFailure;
  }
}

Result<AnyPoseGraph> LoadGraph(const std::filesystem::path& path, const io::ReadOptions& options) {
  io::ReadReport report;
  Result<AnyPoseGraph> graph = io::LoadDataset(path, options, &report);
  if (graph.ok()) {
    for (const std::string& warning : report.warnings) {
      fmt::print(stderr, "bdpgo: warning: {}: {}\n", path.string(), warning);
    }
  }
  return graph;
}

namespace {

// A check of a numeric option that says what it must be: "must be <requirement>, not <text>".
template <typename Holds>
CLI::Validator NumberCheck(Holds holds, std::string requirement, std::string shown) {
  return CLI::Validator(
      [holds, requirement](const std::string& text) -> std::string {
        double value = 0.0;
        if (!CLI::detail::lexical_cast(text, value)) return fmt::format("{} is not a number", text);
        if (!std::isfinite(value) || !holds(value))
          return fmt::format("must be {}, not {}", requirement, text);
        return std::string();
      },
      std::move(shown));
}

}  // namespace

CLI::Validator AtLeast(double minimum) {
  return NumberCheck([minimum](double value) { return value >= minimum; },
                     fmt::format("at least {:g}", minimum),
                     fmt::format(">= {:g}", minimum));
}

CLI::Validator Above(double bound) {
  return NumberCheck([bound](double value) { return value > bound; },
                     fmt::format("above {:g}", bound),
                     fmt::format("> {:g}", bound));
}

CLI::Validator InRange(double low, double high) {
  return NumberCheck([low, high](double value) { return value >= low && value <= high; },
                     fmt::format("in [{:g}, {:g}]", low, high),
                     fmt::format("in [{:g}, {:g}]", low, high));
}

CLI::Validator OffOrAtLeast(double minimum) {
  return NumberCheck([minimum](double value) { return value == 0.0 || value >= minimum; },
                     fmt::format("0 (off) or at least {:g}", minimum),
                     fmt::format("0 or >= {:g}", minimum));
}

CLI::Option* AddSeedOption(CLI::App* command, std::uint64_t* seed, const std::string& description) {
  return command->add_option("--seed", *seed, description)
      ->check(AtLeast(0))
      ->capture_default_str();
}

void PrintJson(const nlohmann::json& document) { std::cout << document.dump(2) << std::endl; }

std::filesystem::path GroundTruthPathFor(const std::filesystem::path& output) {
  std::filesystem::path truth = output;
  truth.replace_filename(output.stem().string() + "_gt" + output.extension().string());
  return truth;
}

}  // namespace bdpgo::cli
