// Reading and writing pose graphs in the g2o text format.
//
// Records: VERTEX_SE2 id x y θ · EDGE_SE2 i j x y θ Ω(upper triangle, 6) ·
// VERTEX_SE3:QUAT id x y z qx qy qz qw · EDGE_SE3:QUAT i j x y z qx qy qz qw Ω(upper triangle, 21)
// · FIX id… . Information matrices are in g2o order, translation first; a full matrix (9 or 36
// values, row-major) is accepted too and must then be symmetric.
//
// What the reader does with imperfect input:
//  - blank lines and '#' comments are skipped;
//  - a record with an unknown tag is skipped, and one warning gives the count (SCENARIO_* records
//    of scenario files are skipped silently);
//  - a quaternion within 1e-3 of unit norm is renormalized; further off, it is an error;
//  - a symmetric information matrix that is not positive definite but whose translation and
//    rotation blocks are is repaired by dropping the cross blocks (one warning with the count),
//    unless ReadOptions::strict is set, which makes it an error;
//  - a file without vertex records gets initial values composed from its edges along a BFS
//    spanning tree (see initial_values.hpp).
// Everything else that is wrong (missing or non-numeric fields, NaN/Inf, duplicate ids, edges to
// undefined vertices, self-loops, mixed 2D/3D records, an empty file) is an error naming
// file:line, and no graph is returned.
#pragma once

#include <filesystem>
#include <iosfwd>
#include <string>
#include <string_view>
#include <vector>

#include <bdpgo/core/pose_graph.hpp>
#include <bdpgo/core/status.hpp>

namespace bdpgo::io {

// Records whose tag starts with this carry a swarm scenario's stream (sim/scenario_io.hpp); the
// g2o reader skips them without a warning.
inline constexpr std::string_view kScenarioTagPrefix = "SCENARIO_";

struct ReadOptions {
  // Reject, rather than repair, information matrices that are not positive definite.
  bool strict = false;
};

// What the reader noticed and accepted. `warnings` holds one human-readable line per kind.
struct ReadReport {
  std::size_t unknown_tag_lines = 0;
  std::vector<std::string> unknown_tags;  // distinct, in order of appearance
  std::size_t repaired_information = 0;
  std::size_t renormalized_quaternions = 0;
  std::size_t duplicate_separators = 0;  // multi-robot folders: separators listed by both robots
  bool composed_initial_values = false;  // the file had edges only
  std::vector<std::string> warnings;
};

// Reads a g2o file. `report` may be null.
Result<AnyPoseGraph> ReadG2oFile(const std::filesystem::path& path,
                                 const ReadOptions& options = {},
                                 ReadReport* report = nullptr);
// Parses g2o text; `source_name` is used in error messages in place of a file name.
Result<AnyPoseGraph> ParseG2o(std::string_view text,
                              std::string_view source_name,
                              const ReadOptions& options = {},
                              ReadReport* report = nullptr);

// Writes every vertex (with its current pose), edge and FIX record, with enough digits that
// reading the file back gives the same graph to rounding (≤ 1e-15 relative).
template <int D>
void WriteG2o(const PoseGraph<D>& graph, std::ostream& out);
template <int D>
Status WriteG2oFile(const PoseGraph<D>& graph, const std::filesystem::path& path);
Status WriteG2oFile(const AnyPoseGraph& graph, const std::filesystem::path& path);

}  // namespace bdpgo::io
