// An agent's copy of the swarm's pose graph: every keyframe it holds, with the edges that came
// with it, the part each keyframe is in (and the partition stamp that put it there), and the
// current pose estimates. Keyframes may arrive in any order and more than once; an edge is used
// once both its ends are held. The version vector counts, per robot, the keyframes held without a
// gap, which is what the anti-entropy pull asks about.
#pragma once

#include <cstdint>
#include <functional>
#include <map>
#include <optional>
#include <span>
#include <unordered_map>
#include <vector>

#include <bdpgo/core/pose_graph.hpp>
#include <bdpgo/swarm/messages.hpp>

namespace bdpgo::swarm {

// The graph of a DPGO session: keyframes in ascending id order (the same dense order on every
// robot that builds it), with the owner of each.
template <int D>
struct SessionGraph {
  PoseGraph<D> graph;
  std::vector<RobotId> owner;          // by dense index
  std::uint64_t ownership_digest = 0;  // of (keyframe, owner)
};

// Keyframe ranges one robot lacks and another holds: for robot r, sequences in [from[r], to[r]).
struct MissingKeyframes {
  std::vector<std::uint64_t> from;
  std::vector<std::uint64_t> to;
  [[nodiscard]] bool empty() const;
};
// A 64-bit FNV-1a digest of a list of words: equal lists give equal digests on every robot.
std::uint64_t Digest(std::span<const std::uint64_t> words);

// What `mine` lacks of `theirs` (two version vectors of the same swarm).
MissingKeyframes Diff(std::span<const std::uint64_t> mine, std::span<const std::uint64_t> theirs);

template <int D>
class KeyframeStore {
 public:
  explicit KeyframeStore(std::size_t swarm_size);

  // Adds a keyframe; returns false (and changes nothing) if it is held already. A part with a
  // newer stamp than the one held replaces it.
  bool Add(const KeyframeRecord<D>& record);
  // Puts held keyframes into the parts of a partition, where its stamp is newer than theirs.
  // Keyframes not held yet take the part when they arrive.
  void ApplyPartition(const PartitionUpdate& update);
  void SetEstimate(KeyframeId id, const Pose<D>& pose);

  [[nodiscard]] bool Contains(KeyframeId id) const { return entries_.contains(id); }
  [[nodiscard]] std::size_t size() const { return entries_.size(); }
  [[nodiscard]] std::size_t num_edges() const { return num_edges_; }
  [[nodiscard]] const std::vector<std::uint64_t>& known() const { return known_; }
  [[nodiscard]] std::optional<RobotId> PartOf(KeyframeId id) const;
  // Keyframes per part, by robot id.
  [[nodiscard]] const std::vector<std::size_t>& part_sizes() const { return part_sizes_; }
  [[nodiscard]] std::optional<Pose<D>> Estimate(KeyframeId id) const;
  // Every held keyframe, ascending.
  [[nodiscard]] std::vector<KeyframeId> Keyframes() const;
  // The record to send of a held keyframe (its current part and estimate).
  [[nodiscard]] KeyframeRecord<D> Record(KeyframeId id) const;
  // Held keyframes that `missing` asks for, ascending, at most `limit`.
  [[nodiscard]] std::vector<KeyframeId> Select(const MissingKeyframes& missing,
                                               std::size_t limit) const;

  // The held graph (ascending ids) as an adjacency, with each vertex's part: for repartitioning.
  struct Structure {
    std::vector<KeyframeId> keyframes;
    Adjacency adjacency;
    std::vector<RobotId> parts;
  };
  [[nodiscard]] Structure BuildStructure() const;

  // The graph of the held keyframes that `include` accepts (ascending ids, so the same dense
  // order on every robot), with the edges among them, at the current estimates.
  [[nodiscard]] PoseGraph<D> GraphOf(const std::function<bool(KeyframeId)>& include) const;

  // The graph of the keyframes within `snapshot` (a version vector; robots whose entry is 0
  // contribute nothing), starting from the current estimates. A keyframe whose part is not in
  // `members` goes to the part of its first neighbour that is, or else to members.front(). A part
  // may be in pieces: DGS gives each connected piece its own turn. Returns nothing if a keyframe
  // of the snapshot is not held.
  [[nodiscard]] std::optional<SessionGraph<D>> BuildSession(
      std::span<const std::uint64_t> snapshot, const std::vector<RobotId>& members) const;

 private:
  struct Entry {
    Pose<D> estimate;
    std::vector<EdgeRecord<D>> edges;
    RobotId part = 0;
    PartitionStamp stamp;
  };
  void SetPart(Entry* entry, RobotId part, const PartitionStamp& stamp);
  void AdvanceKnown(RobotId robot);

  std::size_t swarm_size_;
  std::map<KeyframeId, Entry> entries_;  // ordered: ascending ids for every view
  std::size_t num_edges_ = 0;
  std::vector<std::uint64_t> known_;
  std::vector<std::size_t> part_sizes_;
  // Parts of partitions for keyframes not held yet.
  std::unordered_map<KeyframeId, std::pair<RobotId, PartitionStamp>> pending_parts_;
};

}  // namespace bdpgo::swarm
