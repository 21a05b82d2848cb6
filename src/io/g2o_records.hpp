// Private to io: g2o records as parsed, before they become a PoseGraph. Multi-robot folders merge
// the records of several files before assembling one graph.
#pragma once

#include <cstdint>
#include <istream>
#include <optional>
#include <string>
#include <vector>

#include <bdpgo/core/pose_graph.hpp>
#include <bdpgo/io/g2o.hpp>

namespace bdpgo::io::detail {

// Where a record came from, for error messages: "file:line".
struct SourceLine {
  const std::string* file = nullptr;
  std::size_t line = 0;
  [[nodiscard]] std::string ToString() const;
};

template <int D>
struct RawVertex {
  SourceLine where;
  std::uint64_t id = 0;
  Pose<D> pose;
};

template <int D>
struct RawEdge {
  SourceLine where;
  std::uint64_t from = 0;
  std::uint64_t to = 0;
  Pose<D> measurement;
  Information<D> information;
};

struct RawFix {
  SourceLine where;
  std::uint64_t id = 0;
};

template <int D>
struct RawRecords {
  std::vector<RawVertex<D>> vertices;
  std::vector<RawEdge<D>> edges;
};

struct G2oRecords {
  std::optional<int> dimension;  // unset while no pose record has been seen
  SourceLine first_pose_record;  // where the dimension was decided
  RawRecords<2> planar;
  RawRecords<3> spatial;
  std::vector<RawFix> fixes;
};

template <int D>
RawRecords<D>& RecordsOf(G2oRecords& records) {
  if constexpr (D == 2) {
    return records.planar;
  } else {
    return records.spatial;
  }
}

// Parses every line of `in` into `records`, which may already hold records of other files.
// `file` must outlive `records`.
Status ParseRecords(std::istream& in,
                    const std::string& file,
                    const ReadOptions& options,
                    ReadReport* report,
                    G2oRecords* records);

// Builds the graph. `key_to_id` maps a file's raw key to the keyframe id (identity for plain g2o).
template <int D>
Result<PoseGraph<D>> AssembleGraph(const RawRecords<D>& raw,
                                   const std::vector<RawFix>& fixes,
                                   Result<KeyframeId> (*key_to_id)(std::uint64_t),
                                   ReadReport* report);

// Finishes the report (warnings for what was repaired or skipped).
void AddWarnings(ReadReport* report);

}  // namespace bdpgo::io::detail
