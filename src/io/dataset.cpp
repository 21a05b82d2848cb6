#include <fmt/format.h>

#include <bdpgo/io/dataset.hpp>
#include <bdpgo/io/multi_robot.hpp>

namespace bdpgo::io {

Result<AnyPoseGraph> LoadDataset(const std::filesystem::path& path,
                                 const ReadOptions& options,
                                 ReadReport* report) {
  std::error_code ec;
  if (!std::filesystem::exists(path, ec)) {
    return Status::NotFound(fmt::format("{}: no such file or folder", path.string()));
  }
  if (std::filesystem::is_directory(path, ec)) return ReadMultiRobotFolder(path, options, report);
  return ReadG2oFile(path, options, report);
}

std::filesystem::path DefaultDataDir() {
  const std::filesystem::path shared = "../shared/datasets";
  std::error_code ec;
  return std::filesystem::is_directory(shared, ec) ? shared : std::filesystem::path();
}

}  // namespace bdpgo::io
