// Shared test helpers: fixture paths, graph builders and pose matchers.
#pragma once

#include <filesystem>
#include <optional>
#include <span>
#include <string>
#include <utility>
#include <vector>

#include <gtest/gtest.h>

#include <bdpgo/core/pose_graph.hpp>
#include <bdpgo/core/rng.hpp>

namespace bdpgo::testing {

// A file under tests/data.
std::filesystem::path TestDataPath(const std::string& name);

// ../shared/datasets beside the checkout, if it exists. Tests that need it skip without it.
std::optional<std::filesystem::path> SharedDatasetsDir();

#define BDPGO_SKIP_WITHOUT_SHARED_DATASETS(dir_variable)                             \
  const auto dir_variable##_optional = ::bdpgo::testing::SharedDatasetsDir();        \
  if (!dir_variable##_optional) GTEST_SKIP() << "../shared/datasets is not present"; \
  const std::filesystem::path dir_variable = *dir_variable##_optional

// A pose with every coordinate drawn at random (rotation uniform, translation in [−5, 5]).
template <int D>
Pose<D> RandomPose(Rng* rng);

// Unwraps a Result in a test, failing the test with the Status message otherwise.
template <typename T>
T ValueOrDie(Result<T> result) {
  if (!result.ok()) {
    ADD_FAILURE() << result.status().ToString();
    std::abort();
  }
  return std::move(result).value();
}

template <int D>
::testing::AssertionResult PosesNear(std::span<const Pose<D>> actual,
                                     std::span<const Pose<D>> expected,
                                     double tolerance);

}  // namespace bdpgo::testing
