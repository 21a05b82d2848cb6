// Every sampled solve of `bench dgs` and `bench asapp`, one JSON object per line (JSON Lines): the
// tables print means over hundreds of solves, and what a mean hides (utilization along the
// stream, which robot was slow, where a solve failed) is what a study of the partitions needs.
#pragma once

#include <cstdint>
#include <fstream>
#include <memory>
#include <string>

#include <nlohmann/json.hpp>

#include <bdpgo/core/status.hpp>

namespace bdpgo::cli {

// Which solve a line is: the dataset, the scenario's seed, the partition method and the keyframes
// the swarm held.
struct SolvePoint {
  std::string dataset;
  std::uint64_t seed = 0;
  std::string method;
  std::size_t keyframes = 0;
};

class SolveLog {
 public:
  // Creates (or truncates) `path`. An error names the file, before any solve has run.
  static Result<SolveLog> Open(const std::string& path);

  // A solve's summary (DistributedJson), after the point's fields.
  void Write(const SolvePoint& point, const nlohmann::json& summary);
  // A solve that failed, with its error.
  void WriteFailure(const SolvePoint& point, const std::string& error);

  // Flushes; an error names the file when a write failed.
  Status Close();

 private:
  SolveLog(std::string path, std::unique_ptr<std::ofstream> out)
      : path_(std::move(path)), out_(std::move(out)) {}

  std::string path_;
  std::unique_ptr<std::ofstream> out_;
};

}  // namespace bdpgo::cli
