// distributed-mapper multi-robot folders: one file per robot, named 0.g2o, 1.g2o, …, whose vertex
// keys are GTSAM symbols (robot letter 'a' + robot in the top byte, index in the low 56 bits).
// Each file holds its robot's vertices, its inner edges and every separator (inter-robot edge)
// it touches, so a separator appears in both robots' files; the reader keeps one copy.
#pragma once

#include <filesystem>

#include <bdpgo/io/g2o.hpp>

namespace bdpgo::io {

// True when `dir` holds at least 0.g2o.
bool IsMultiRobotFolder(const std::filesystem::path& dir);

// Reads the whole folder into one graph with KeyframeId(robot, index) vertex ids. Errors: a
// missing file in the 0..N−1 sequence, a key without a robot letter, a vertex in another robot's
// file, a vertex defined twice, and everything ReadG2oFile rejects.
Result<AnyPoseGraph> ReadMultiRobotFolder(const std::filesystem::path& dir,
                                          const ReadOptions& options = {},
                                          ReadReport* report = nullptr);

// GTSAM symbol key of a keyframe: ('a' + robot) << 56 | sequence.
std::uint64_t GtsamSymbolKey(KeyframeId id);
// The keyframe of a GTSAM symbol key; an error if the top byte is not a robot letter.
Result<KeyframeId> KeyframeFromGtsamSymbol(std::uint64_t key);

}  // namespace bdpgo::io
