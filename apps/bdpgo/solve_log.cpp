#include "solve_log.hpp"

#include <fmt/format.h>

namespace bdpgo::cli {

Result<SolveLog> SolveLog::Open(const std::string& path) {
  auto out = std::make_unique<std::ofstream>(path);
  if (!*out) return Status::IoError(fmt::format("{}: cannot open for writing", path));
  return SolveLog(path, std::move(out));
}

void SolveLog::Write(const SolvePoint& point, const nlohmann::json& summary) {
  nlohmann::json line = {{"dataset", point.dataset},
                         {"seed", point.seed},
                         {"method", point.method},
                         {"keyframes", point.keyframes}};
  line.update(summary);
  *out_ << line.dump() << '\n';
}

void SolveLog::WriteFailure(const SolvePoint& point, const std::string& error) {
  Write(point, {{"error", error}});
}

Status SolveLog::Close() {
  out_->flush();
  if (!*out_) return Status::IoError(fmt::format("{}: write failed", path_));
  return Status::Ok();
}

}  // namespace bdpgo::cli
