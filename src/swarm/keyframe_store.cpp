#include <algorithm>

#include <bdpgo/swarm/keyframe_store.hpp>

namespace bdpgo::swarm {
namespace {

bool Within(KeyframeId id, std::span<const std::uint64_t> snapshot) {
  return id.robot() < snapshot.size() && id.sequence() < snapshot[id.robot()];
}

// Gives each keyframe of a part that is not a member (kBroadcast in *owner: its robot is out of
// reach) to the part of its first neighbour that has one, or to the first member.
template <int D>
void GiveOutOfReachToNeighbours(const PoseGraph<D>& graph,
                                const std::vector<RobotId>& members,
                                std::vector<RobotId>* owner) {
  const Adjacency adjacency = BuildAdjacency(graph);
  for (VertexIndex v = 0; v < owner->size(); ++v) {
    if ((*owner)[v] != kBroadcast) continue;
    RobotId chosen = members.front();
    for (std::uint32_t k = adjacency.offsets[v]; k < adjacency.offsets[v + 1]; ++k) {
      const RobotId part = (*owner)[adjacency.targets[k]];
      if (part != kBroadcast) {
        chosen = part;
        break;
      }
    }
    (*owner)[v] = chosen;
  }
}

// The digest of every keyframe's id and owner, in the session graph's order.
template <int D>
std::uint64_t OwnershipDigest(const SessionGraph<D>& session) {
  std::vector<std::uint64_t> words;
  words.reserve(2 * session.owner.size());
  for (VertexIndex v = 0; v < session.owner.size(); ++v) {
    words.push_back(session.graph.vertex(v).id.raw());
    words.push_back(session.owner[v]);
  }
  return Digest(words);
}

}  // namespace

std::uint64_t Digest(std::span<const std::uint64_t> words) {
  std::uint64_t value = 0xcbf29ce484222325ULL;
  for (std::uint64_t word : words) {
    for (int byte = 0; byte < 8; ++byte) {
      value ^= (word >> (8 * byte)) & 0xffU;
      value *= 0x100000001b3ULL;
    }
  }
  return value;
}

bool MissingKeyframes::empty() const {
  for (std::size_t r = 0; r < from.size(); ++r) {
    if (from[r] < to[r]) return false;
  }
  return true;
}

MissingKeyframes Diff(std::span<const std::uint64_t> mine, std::span<const std::uint64_t> theirs) {
  BDPGO_ASSERT(mine.size() == theirs.size(), "version vectors of one swarm");
  MissingKeyframes missing;
  missing.from.assign(mine.begin(), mine.end());
  missing.to.resize(mine.size());
  for (std::size_t r = 0; r < mine.size(); ++r) missing.to[r] = std::max(mine[r], theirs[r]);
  return missing;
}

template <int D>
KeyframeStore<D>::KeyframeStore(std::size_t swarm_size)
    : swarm_size_(swarm_size), known_(swarm_size, 0), part_sizes_(swarm_size, 0) {}

template <int D>
void KeyframeStore<D>::SetPart(Entry* entry, RobotId part, const PartitionStamp& stamp) {
  BDPGO_ASSERT(part < swarm_size_, "parts are robots of the swarm");
  --part_sizes_[entry->part];
  entry->part = part;
  entry->stamp = stamp;
  ++part_sizes_[part];
}

template <int D>
void KeyframeStore<D>::AdvanceKnown(RobotId robot) {
  while (entries_.contains(KeyframeId(robot, known_[robot]))) ++known_[robot];
}

template <int D>
bool KeyframeStore<D>::Add(const KeyframeRecord<D>& record) {
  if (entries_.contains(record.id)) return false;
  Entry entry{record.pose, record.edges, record.part, record.stamp};
  ++part_sizes_[record.part];
  auto [it, inserted] = entries_.emplace(record.id, std::move(entry));
  num_edges_ += record.edges.size();
  if (auto pending = pending_parts_.find(record.id); pending != pending_parts_.end()) {
    const auto& [part, stamp] = pending->second;
    if (IsNewer(stamp, it->second.stamp)) SetPart(&it->second, part, stamp);
    pending_parts_.erase(pending);
  }
  AdvanceKnown(record.id.robot());
  return true;
}

template <int D>
void KeyframeStore<D>::ApplyPartition(const PartitionUpdate& update) {
  for (std::size_t k = 0; k < update.keyframes.size(); ++k) {
    const KeyframeId id = update.keyframes[k];
    auto it = entries_.find(id);
    if (it == entries_.end()) {
      auto& pending = pending_parts_[id];
      if (pending.second == PartitionStamp{} || IsNewer(update.stamp, pending.second))
        pending = {update.parts[k], update.stamp};
    } else if (IsNewer(update.stamp, it->second.stamp) || update.stamp == it->second.stamp) {
      SetPart(&it->second, update.parts[k], update.stamp);
    }
  }
}

template <int D>
void KeyframeStore<D>::SetEstimate(KeyframeId id, const Pose<D>& pose) {
  if (auto it = entries_.find(id); it != entries_.end()) it->second.estimate = pose;
}

template <int D>
std::optional<RobotId> KeyframeStore<D>::PartOf(KeyframeId id) const {
  auto it = entries_.find(id);
  if (it == entries_.end()) return std::nullopt;
  return it->second.part;
}

template <int D>
std::optional<Pose<D>> KeyframeStore<D>::Estimate(KeyframeId id) const {
  auto it = entries_.find(id);
  if (it == entries_.end()) return std::nullopt;
  return it->second.estimate;
}

template <int D>
std::vector<KeyframeId> KeyframeStore<D>::Keyframes() const {
  std::vector<KeyframeId> ids;
  ids.reserve(entries_.size());
  for (const auto& [id, entry] : entries_) ids.push_back(id);
  return ids;
}

template <int D>
KeyframeRecord<D> KeyframeStore<D>::Record(KeyframeId id) const {
  const Entry& entry = entries_.at(id);
  return {id, entry.estimate, entry.edges, entry.part, entry.stamp};
}

template <int D>
std::vector<KeyframeId> KeyframeStore<D>::Select(const MissingKeyframes& missing,
                                                 std::size_t limit) const {
  std::vector<KeyframeId> ids;
  for (RobotId r = 0; r < missing.from.size() && ids.size() < limit; ++r) {
    if (missing.from[r] >= missing.to[r]) continue;
    auto it = entries_.lower_bound(KeyframeId(r, missing.from[r]));
    for (; it != entries_.end() && it->first.robot() == r && it->first.sequence() < missing.to[r] &&
           ids.size() < limit;
         ++it) {
      ids.push_back(it->first);
    }
  }
  return ids;
}

template <int D>
typename KeyframeStore<D>::Structure KeyframeStore<D>::BuildStructure() const {
  Structure s;
  s.keyframes = Keyframes();
  std::unordered_map<KeyframeId, VertexIndex> index;
  index.reserve(s.keyframes.size());
  for (VertexIndex v = 0; v < s.keyframes.size(); ++v) index.emplace(s.keyframes[v], v);
  std::vector<std::vector<VertexIndex>> neighbours(s.keyframes.size());
  for (const auto& [id, entry] : entries_) {
    s.parts.push_back(entry.part);
    for (const EdgeRecord<D>& e : entry.edges) {
      auto a = index.find(e.from);
      auto b = index.find(e.to);
      if (a == index.end() || b == index.end()) continue;
      neighbours[a->second].push_back(b->second);
      neighbours[b->second].push_back(a->second);
    }
  }
  s.adjacency.offsets.push_back(0);
  for (auto& list : neighbours) {
    std::sort(list.begin(), list.end());
    list.erase(std::unique(list.begin(), list.end()), list.end());
    s.adjacency.targets.insert(s.adjacency.targets.end(), list.begin(), list.end());
    s.adjacency.offsets.push_back(static_cast<std::uint32_t>(s.adjacency.targets.size()));
  }
  return s;
}

template <int D>
PoseGraph<D> KeyframeStore<D>::GraphOf(const std::function<bool(KeyframeId)>& include) const {
  PoseGraph<D> graph;
  for (const auto& [id, entry] : entries_) {
    if (!include(id)) continue;
    const Result<VertexIndex> added = graph.AddVertex(id, entry.estimate);
    BDPGO_ASSERT(added.ok(), "held keyframes are distinct");
  }
  for (const auto& [id, entry] : entries_) {
    if (!include(id)) continue;
    for (const EdgeRecord<D>& e : entry.edges) {
      const std::optional<VertexIndex> from = graph.FindVertex(e.from);
      const std::optional<VertexIndex> to = graph.FindVertex(e.to);
      if (!from || !to) continue;
      const Result<EdgeIndex> added =
          graph.AddEdge({*from, *to, e.measurement, e.information, ClassifyEdge(e.from, e.to)});
      BDPGO_ASSERT(added.ok(), "validated edges join distinct held keyframes");
    }
  }
  return graph;
}

template <int D>
std::optional<SessionGraph<D>> KeyframeStore<D>::BuildSession(
    std::span<const std::uint64_t> snapshot, const std::vector<RobotId>& members) const {
  BDPGO_ASSERT(!members.empty(), "a session has members");
  for (RobotId r = 0; r < snapshot.size(); ++r) {
    if (r >= known_.size() || known_[r] < snapshot[r]) return std::nullopt;
  }
  SessionGraph<D> session;
  session.graph = GraphOf([&](KeyframeId id) { return Within(id, snapshot); });
  for (const Vertex<D>& vertex : session.graph.vertices()) {
    const RobotId part = entries_.at(vertex.id).part;
    session.owner.push_back(std::binary_search(members.begin(), members.end(), part) ? part
                                                                                     : kBroadcast);
  }
  GiveOutOfReachToNeighbours(session.graph, members, &session.owner);
  session.ownership_digest = OwnershipDigest(session);
  return session;
}

template class KeyframeStore<2>;
template class KeyframeStore<3>;

}  // namespace bdpgo::swarm
