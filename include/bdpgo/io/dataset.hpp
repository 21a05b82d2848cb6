// One entry point for every kind of dataset a command accepts.
#pragma once

#include <filesystem>

#include <bdpgo/io/g2o.hpp>

namespace bdpgo::io {

// A g2o file, or a distributed-mapper multi-robot folder.
Result<AnyPoseGraph> LoadDataset(const std::filesystem::path& path,
                                 const ReadOptions& options = {},
                                 ReadReport* report = nullptr);

// The folder benchmarks read datasets from when --data-dir is not given: ../shared/datasets
// (relative to the working directory) when it exists, otherwise empty.
std::filesystem::path DefaultDataDir();

}  // namespace bdpgo::io
