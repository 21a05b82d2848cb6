// What every bdpgo command shares: exit codes, dataset loading with warnings on stderr, and
// --json output.
#pragma once

#include <cstdint>
#include <filesystem>
#include <string>

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include <bdpgo/core/pose_graph.hpp>
#include <bdpgo/io/g2o.hpp>

namespace bdpgo::cli {

// Process exit codes.
inline constexpr int kExitOk = 0;
inline constexpr int kExitFailure = 1;   // the work ran but did not succeed (e.g. a solver failed)
inline constexpr int kExitBadInput = 2;  // a file, folder or option is invalid

// Options every command has.
struct CommonOptions {
  bool json = false;  // print one JSON object on stdout instead of the human summary
};

void AddCommonOptions(CLI::App* command, CommonOptions* options);

// Prints "bdpgo: error: …" on stderr and returns the exit code for `status`.
int ReportError(const Status& status);

// Loads a dataset (g2o file or multi-robot folder), printing the reader's warnings on stderr.
Result<AnyPoseGraph> LoadGraph(const std::filesystem::path& path, const io::ReadOptions& options);

// Checks that a numeric option is a finite number at least `minimum` ("must be at least 1, not
// 0"), above `bound` ("must be above 0, not 0"), in [low, high] ("must be in [0, 1], not 2") or
// 0 or at least `minimum` ("must be 0 (off) or at least 1, not 0.5"), where CLI11's own
// PositiveNumber names a range up to the largest double and the library's checks name its
// fields rather than the flags.
CLI::Validator AtLeast(double minimum);
CLI::Validator Above(double bound);
CLI::Validator InRange(double low, double high);
CLI::Validator OffOrAtLeast(double minimum);

// --seed: a seed of the command's random choices, refused when negative (CLI11 alone would take
// −1 for 2^64 − 1).
CLI::Option* AddSeedOption(CLI::App* command, std::uint64_t* seed, const std::string& description);

// Prints a JSON document on stdout.
void PrintJson(const nlohmann::json& document);

// The ground-truth file written beside a generated graph: out.g2o → out_gt.g2o.
std::filesystem::path GroundTruthPathFor(const std::filesystem::path& output);

}  // namespace bdpgo::cli
