#include <algorithm>
#include <cmath>
#include <iterator>
#include <limits>
#include <numeric>

#include <fmt/format.h>

#include <bdpgo/core/assert.hpp>
#include <bdpgo/core/elimination.hpp>
#include <bdpgo/core/turn_order.hpp>
#include <bdpgo/partition/factor_work.hpp>

namespace bdpgo::partition {
namespace {

constexpr std::uint32_t kOutside = std::numeric_limits<std::uint32_t>::max();

// What a part's work is made of: the AMD flops of each piece of its internal graph (a DGS block
// each, in the order of their first vertices) and its poses' DgsVertexWork.
struct PartShape {
  std::vector<double> piece_flops;
  double vertex_work = 0.0;
  [[nodiscard]] std::uint32_t components() const {
    return static_cast<std::uint32_t>(piece_flops.size());
  }
};

// Builds the graphs that sets of vertices induce, with one scratch index over the whole graph.
class InducedGraphs {
 public:
  explicit InducedGraphs(const Adjacency& graph)
      : graph_(graph), local_(graph.num_vertices(), kOutside) {}

  PartShape Shape(std::span<const VertexIndex> members) {
    PartShape shape;
    const Adjacency induced = Induce(members, &shape.vertex_work);
    // AMD orders the pieces independently, so their flops are the sums over their columns.
    const std::vector<double> columns =
        FactorColumnCounts(induced, ApproximateMinimumDegreeOrder(induced));
    const bdpgo::Components pieces = ConnectedComponents(induced);
    shape.piece_flops.assign(pieces.count, 0.0);
    for (std::size_t k = 0; k < columns.size(); ++k)
      shape.piece_flops[pieces.label[k]] += columns[k] * columns[k];
    return shape;
  }

  // The components of the members' induced graph, each ascending.
  std::vector<std::vector<VertexIndex>> Pieces(std::span<const VertexIndex> members) {
    double vertex_work = 0.0;
    const bdpgo::Components components = ConnectedComponents(Induce(members, &vertex_work));
    std::vector<std::vector<VertexIndex>> pieces(components.count);
    for (std::size_t k = 0; k < members.size(); ++k)
      pieces[components.label[k]].push_back(members[k]);
    return pieces;
  }

  // The members in the components of their induced graph beyond its `kept` largest (the first
  // in vertex order among equals), ascending; none when it has at most `kept`.
  std::vector<VertexIndex> BeyondLargestComponents(std::span<const VertexIndex> members,
                                                   std::uint32_t kept) {
    std::vector<std::vector<VertexIndex>> pieces = Pieces(members);
    if (pieces.size() <= kept) return {};
    // Pieces(...) numbers the components by their first member, so among equals the first stays.
    std::stable_sort(pieces.begin(), pieces.end(), [](const auto& a, const auto& b) {
      return a.size() > b.size();
    });
    std::vector<VertexIndex> beyond;
    for (std::size_t k = kept; k < pieces.size(); ++k)
      beyond.insert(beyond.end(), pieces[k].begin(), pieces[k].end());
    std::sort(beyond.begin(), beyond.end());
    return beyond;
  }

 private:
  // The graph `members` induce, numbered in their order; adds their DgsVertexWork to
  // *vertex_work.
  Adjacency Induce(std::span<const VertexIndex> members, double* vertex_work) {
    for (std::size_t k = 0; k < members.size(); ++k)
      local_[members[k]] = static_cast<std::uint32_t>(k);
    Adjacency induced;
    induced.offsets.reserve(members.size() + 1);
    induced.offsets.push_back(0);
    for (VertexIndex v : members) {
      const std::uint32_t first = graph_.offsets[v];
      const std::uint32_t last = graph_.offsets[v + 1];
      *vertex_work += DgsVertexWork(last - first);
      for (std::uint32_t e = first; e < last; ++e) {
        const std::uint32_t w = local_[graph_.targets[e]];
        if (w != kOutside) induced.targets.push_back(w);
      }
      induced.offsets.push_back(static_cast<std::uint32_t>(induced.targets.size()));
    }
    for (VertexIndex v : members) local_[v] = kOutside;
    return induced;
  }

  const Adjacency& graph_;
  std::vector<std::uint32_t> local_;
};

// Each part's predicted work under DGS's turn order (core/turn_order.hpp): a piece of a part is
// a DGS block, and a block whose neighbouring blocks all take their turns before it factors once
// per stage, at half the flops of the two factorizations the others make. Which blocks those are
// changes with any move that changes the order, so the work of every part is evaluated anew.
class TurnAwareWork {
 public:
  // `part_scale`: each part's work is multiplied by its entry (none: by 1).
  TurnAwareWork(const Adjacency& graph,
                bool flagged_pose_stage,
                int dimension,
                std::span<const double> part_scale = {})
      : graph_(graph),
        flagged_pose_stage_(flagged_pose_stage),
        weights_(DgsWorkWeightsAt(dimension)),
        part_scale_(part_scale.begin(), part_scale.end()),
        block_of_(graph.num_vertices(), kOutside),
        stamp_(graph.num_vertices(), kOutside),
        is_anchor_(graph.num_vertices(), false) {
    // DGS's gauge anchors: the first vertex of each connected component (GaugeAnchors; the
    // partitioner does not see FIX-ed vertices).
    const bdpgo::Components components = ConnectedComponents(graph);
    std::vector<bool> anchored(components.count, false);
    for (VertexIndex v = 0; v < graph.num_vertices(); ++v) {
      if (anchored[components.label[v]]) continue;
      anchored[components.label[v]] = true;
      is_anchor_[v] = true;
    }
  }

  // `members` by part (ascending) and `shapes` as InducedGraphs::Shape gives them.
  std::vector<double> Work(std::span<const PartId> labels,
                           const std::vector<std::vector<VertexIndex>>& members,
                           const std::vector<PartShape>& shapes) {
    std::vector<double> work = StructuralWork(labels, members, shapes);
    BDPGO_ASSERT(part_scale_.empty() || part_scale_.size() == work.size(), "a scale per part");
    for (std::size_t p = 0; p < part_scale_.size(); ++p) work[p] *= part_scale_[p];
    return work;
  }

 private:
  // The prediction from the parts' structure alone.
  std::vector<double> StructuralWork(std::span<const PartId> labels,
                                     const std::vector<std::vector<VertexIndex>>& members,
                                     const std::vector<PartShape>& shapes) {
    std::vector<double> work(members.size());
    for (std::size_t p = 0; p < members.size(); ++p) {
      work[p] = weights_.per_vertex_work * shapes[p].vertex_work +
                weights_.per_block * shapes[p].components();
    }
    if (!flagged_pose_stage_) {
      // Every piece factors once: no turn order to find.
      for (std::size_t p = 0; p < members.size(); ++p) {
        for (double flops : shapes[p].piece_flops) work[p] += 0.5 * flops;
      }
      return work;
    }
    LabelBlocks(labels, members);
    const std::vector<std::vector<VertexIndex>> borrowed = Borrowed();
    const BlockBorders borders{
        .block_of = block_of_, .borrowed = borrowed, .has_anchor = has_anchor_};
    const std::vector<bool> once = FactorsOncePerStage(borders, BlockTurnOrder(borders));
    for (std::uint32_t b = 0; b < once.size(); ++b) {
      const std::vector<double>& pieces = shapes[block_part_[b]].piece_flops;
      BDPGO_ASSERT(block_piece_[b] < pieces.size(), "the shapes are of the same labels");
      const double flops = pieces[block_piece_[b]];
      work[block_part_[b]] += once[b] ? 0.5 * flops : flops;
    }
    for (VertexIndex v : block_vertices_) block_of_[v] = kOutside;
    return work;
  }

  // The blocks, numbered part by part and, within a part, by their first vertex: the order of
  // DGS's blocks and of the shapes' pieces.
  void LabelBlocks(std::span<const PartId> labels,
                   const std::vector<std::vector<VertexIndex>>& members) {
    block_vertices_.clear();
    block_start_.clear();
    block_part_.clear();
    block_piece_.clear();
    has_anchor_.clear();
    for (PartId p = 0; p < members.size(); ++p) {
      std::uint32_t piece = 0;
      for (VertexIndex start : members[p]) {
        if (block_of_[start] != kOutside) continue;
        const auto b = static_cast<std::uint32_t>(block_part_.size());
        block_start_.push_back(block_vertices_.size());
        block_part_.push_back(p);
        block_piece_.push_back(piece++);
        has_anchor_.push_back(false);
        block_of_[start] = b;
        block_vertices_.push_back(start);
        for (std::size_t k = block_start_.back(); k < block_vertices_.size(); ++k) {
          const VertexIndex v = block_vertices_[k];
          if (is_anchor_[v]) has_anchor_[b] = true;
          for (std::uint32_t e = graph_.offsets[v]; e < graph_.offsets[v + 1]; ++e) {
            const VertexIndex w = graph_.targets[e];
            if (labels[w] == p && block_of_[w] == kOutside) {
              block_of_[w] = b;
              block_vertices_.push_back(w);
            }
          }
        }
      }
    }
    block_start_.push_back(block_vertices_.size());
  }

  // Per block, the vertices of other blocks its vertices share an edge with, each once.
  std::vector<std::vector<VertexIndex>> Borrowed() {
    std::vector<std::vector<VertexIndex>> borrowed(block_part_.size());
    for (std::uint32_t b = 0; b < block_part_.size(); ++b) {
      for (std::size_t k = block_start_[b]; k < block_start_[b + 1]; ++k) {
        const VertexIndex v = block_vertices_[k];
        for (std::uint32_t e = graph_.offsets[v]; e < graph_.offsets[v + 1]; ++e) {
          const VertexIndex w = graph_.targets[e];
          if (block_of_[w] == kOutside || block_of_[w] == b || stamp_[w] == b) continue;
          stamp_[w] = b;
          borrowed[b].push_back(w);
        }
      }
    }
    for (const std::vector<VertexIndex>& vertices : borrowed) {
      for (VertexIndex w : vertices) stamp_[w] = kOutside;
    }
    return borrowed;
  }

  const Adjacency& graph_;
  bool flagged_pose_stage_;
  DgsWorkWeights weights_;
  std::vector<double> part_scale_;
  std::vector<std::uint32_t> block_of_;  // kOutside between calls
  std::vector<std::uint32_t> stamp_;     // kOutside between calls
  std::vector<bool> is_anchor_;
  std::vector<VertexIndex> block_vertices_;  // block by block
  std::vector<std::size_t> block_start_;     // where each block's vertices begin, and the end
  std::vector<PartId> block_part_;
  std::vector<std::uint32_t> block_piece_;  // the block's index among its part's pieces
  std::vector<bool> has_anchor_;
};

std::vector<std::vector<VertexIndex>> MembersOf(std::span<const PartId> labels,
                                                std::size_t num_parts) {
  std::vector<std::vector<VertexIndex>> members(num_parts);
  for (VertexIndex v = 0; v < labels.size(); ++v) {
    if (labels[v] < num_parts) members[labels[v]].push_back(v);
  }
  return members;
}

double MeanOf(const std::vector<double>& work) {
  return std::accumulate(work.begin(), work.end(), 0.0) / static_cast<double>(work.size());
}

// Σ over the parts above the mean of (work / mean − 1)²: how far the heavy parts stand out,
// each part counted, not only the heaviest.
double ExcessOverMean(const std::vector<double>& work) {
  const double mean = MeanOf(work);
  if (mean <= 0.0) return 0.0;
  double excess = 0.0;
  for (double w : work) {
    if (w > mean) excess += (w / mean - 1.0) * (w / mean - 1.0);
  }
  return excess;
}

// The greedy refinement of BalanceFactorWork over one labelling.
class FactorBalancer {
  // What Run() keeps of the best labelling it passed through.
  struct Labelling {
    std::vector<PartId> labels;
    std::vector<double> work;
  };

 public:
  FactorBalancer(const Adjacency& graph,
                 std::vector<PartId>* labels,
                 std::size_t num_parts,
                 const FactorBalanceOptions& options,
                 int dimension,
                 std::span<const double> part_scale)
      : graph_(graph),
        labels_(*labels),
        options_(options),
        induced_(graph),
        turns_(graph, options.flagged_pose_stage, dimension, part_scale),
        members_(MembersOf(*labels, num_parts)) {
    for (const std::vector<VertexIndex>& members : members_)
      shapes_.push_back(induced_.Shape(members));
    work_ = turns_.Work(labels_, members_, shapes_);
    // One pose above the even share at least: below a few poses per part the multiple leaves no
    // part room to take one, and a part holding two one-pose blocks could not give either away.
    const double per_part = static_cast<double>(graph.num_vertices()) / num_parts;
    size_cap_ = std::max(static_cast<std::size_t>(std::ceil(per_part)) + 1,
                         static_cast<std::size_t>(options.max_size_imbalance * per_part));
  }

  // Ends at the labelling with the lowest heaviest-to-mean ratio it passed through: a move is
  // accepted when it lowers the parts' excess over the mean, which can raise the ratio (a move
  // out of a dense part lowers the total, and so the mean).
  FactorBalanceResult Run() {
    const std::vector<PartId> original = labels_;
    FactorBalanceResult result;
    result.before = HeaviestOverMean(work_);
    Labelling best{labels_, work_};
    while (rounds_ < options_.max_rounds && !Balanced() && MoveFromHeaviest()) {
      if (HeaviestOverMean(work_) < HeaviestOverMean(best.work)) best = {labels_, work_};
    }
    // The members and work of the balancer no longer follow labels_ from here on.
    labels_ = std::move(best.labels);
    result.rounds = rounds_;
    result.after = HeaviestOverMean(best.work);
    result.part_work = std::move(best.work);
    for (VertexIndex v = 0; v < labels_.size(); ++v) result.moved += labels_[v] != original[v];
    return result;
  }

 private:
  [[nodiscard]] double Mean() const { return MeanOf(work_); }
  [[nodiscard]] PartId Heaviest() const {
    return static_cast<PartId>(std::max_element(work_.begin(), work_.end()) - work_.begin());
  }
  [[nodiscard]] bool Balanced() const {
    return work_[Heaviest()] <= (1.0 + options_.tolerance) * Mean();
  }

  // The lighter parts bordering `heavy`, lightest first.
  [[nodiscard]] std::vector<PartId> LighterNeighbours(PartId heavy) const {
    std::vector<bool> borders(work_.size(), false);
    for (VertexIndex v : members_[heavy]) {
      for (std::uint32_t e = graph_.offsets[v]; e < graph_.offsets[v + 1]; ++e) {
        const PartId p = labels_[graph_.targets[e]];
        if (p < work_.size() && p != heavy) borders[p] = true;
      }
    }
    return LighterAmong(heavy, borders);
  }

  // The parts `eligible` marks that are lighter than `heavy`, lightest first.
  [[nodiscard]] std::vector<PartId> LighterAmong(PartId heavy,
                                                 const std::vector<bool>& eligible) const {
    std::vector<PartId> lighter;
    for (PartId p = 0; p < work_.size(); ++p) {
      if (eligible[p] && work_[p] < work_[heavy]) lighter.push_back(p);
    }
    std::stable_sort(
        lighter.begin(), lighter.end(), [&](PartId a, PartId b) { return work_[a] < work_[b]; });
    return lighter;
  }

  // The vertices of `from` in the order a region grown from `to` into `from` reaches them: those
  // bordering `to` first (the most neighbours in `to` and the fewest in `from` first, so the
  // first moves cut the fewest edges), then breadth-first, so that every prefix of the order is
  // a batch that stays attached to `to`.
  [[nodiscard]] std::vector<VertexIndex> Candidates(PartId from, PartId to) const {
    std::vector<std::pair<int, VertexIndex>> border;
    for (VertexIndex v : members_[from]) {
      int in_to = 0;
      int in_from = 0;
      for (std::uint32_t e = graph_.offsets[v]; e < graph_.offsets[v + 1]; ++e) {
        const PartId p = labels_[graph_.targets[e]];
        in_to += p == to;
        in_from += p == from;
      }
      if (in_to > 0) border.emplace_back(in_from - in_to, v);
    }
    std::sort(border.begin(), border.end());
    std::vector<VertexIndex> order;
    std::vector<bool> reached(labels_.size(), false);
    for (const auto& [score, v] : border) {
      order.push_back(v);
      reached[v] = true;
    }
    for (std::size_t next = 0; next < order.size(); ++next) {
      const VertexIndex v = order[next];
      for (std::uint32_t e = graph_.offsets[v]; e < graph_.offsets[v + 1]; ++e) {
        const VertexIndex w = graph_.targets[e];
        if (labels_[w] == from && !reached[w]) {
          reached[w] = true;
          order.push_back(w);
        }
      }
    }
    return order;
  }

  // One accepted batch move towards balance, or false if there is none. First out of the
  // heaviest part; when none of those is accepted (mostly because its lighter neighbours are at
  // the size cap), one of those neighbours passes work on to its own lighter neighbours, which
  // makes room for the heaviest part's next try. Without the passes, on Cubicle's protocol the
  // refinement stopped above its tolerance in 2 of 3 repartitions (docs/partition.md).
  bool MoveFromHeaviest() {
    const PartId heavy = Heaviest();
    if (MoveOut(heavy, heavy) || MoveFreePiece(heavy)) return true;
    for (PartId middle : LighterNeighbours(heavy)) {
      if (MoveOut(middle, heavy)) return true;
    }
    return false;
  }

  // One accepted batch move out of `from` into a lighter neighbour other than `heaviest` (when
  // `from` is not the heaviest part itself).
  bool MoveOut(PartId from, PartId heaviest) {
    const bool out_of_heaviest = from == heaviest;
    const std::uint32_t components = shapes_[from].components();
    const double per_vertex = work_[from] / static_cast<double>(members_[from].size());
    for (PartId to : LighterNeighbours(from)) {
      if (to == heaviest) continue;
      const Pair pair{from, to, components, shapes_[to].components(), out_of_heaviest};
      const std::vector<VertexIndex> candidates = Candidates(from, to);
      // Aim at evening the pair, but not at taking the heaviest part below the mean.
      double wanted = 0.5 * (work_[from] - work_[to]);
      if (out_of_heaviest) wanted = std::min(wanted, work_[from] - Mean());
      std::size_t batch = static_cast<std::size_t>(std::ceil(wanted / per_vertex));
      batch = std::min({batch,
                        candidates.size(),
                        members_[from].size() - 1,
                        size_cap_ - std::min(size_cap_, members_[to].size())});
      for (; batch >= 1 && rounds_ < options_.max_rounds; batch /= 2) {
        ++rounds_;
        if (TryMove(pair, {candidates.data(), batch})) return true;
      }
    }
    return false;
  }

  // A piece of `heavy` with no edge to another part is a component of the whole graph (early in
  // a stream, a robot's first keyframes before its path meets another's). It is a block of its
  // own wherever it goes, so it may go to any lighter part, bordering or not, and add its block
  // there; a part holding several such pieces borders no part to give them to. Smallest pieces
  // first, to the lightest parts first.
  bool MoveFreePiece(PartId heavy) {
    std::vector<std::vector<VertexIndex>> pieces = induced_.Pieces(members_[heavy]);
    if (pieces.size() < 2) return false;
    std::erase_if(pieces, [&](const std::vector<VertexIndex>& piece) { return Borders(piece); });
    std::stable_sort(pieces.begin(), pieces.end(), [](const auto& a, const auto& b) {
      return a.size() < b.size();
    });
    const std::vector<PartId> receivers =
        LighterAmong(heavy, std::vector<bool>(work_.size(), true));
    for (const std::vector<VertexIndex>& piece : pieces) {
      for (PartId to : receivers) {
        if (members_[to].size() + piece.size() > size_cap_) continue;
        if (rounds_ >= options_.max_rounds) return false;
        ++rounds_;
        const Pair pair{
            heavy, to, shapes_[heavy].components(), shapes_[to].components(), true, true};
        if (TryMove(pair, piece)) return true;
      }
    }
    return false;
  }

  // Whether a vertex of `piece` has a neighbour in another part.
  [[nodiscard]] bool Borders(std::span<const VertexIndex> piece) const {
    const PartId part = labels_[piece.front()];
    return std::ranges::any_of(piece, [&](VertexIndex v) {
      for (std::uint32_t e = graph_.offsets[v]; e < graph_.offsets[v + 1]; ++e) {
        if (labels_[graph_.targets[e]] != part) return true;
      }
      return false;
    });
  }

  // A giving part, a receiving one, and their components before the move.
  struct Pair {
    PartId from;
    PartId to;
    std::uint32_t from_components;
    std::uint32_t to_components;
    bool out_of_heaviest;
    bool free_piece = false;  // MoveFreePiece's: it may add a block to `to`
  };

  // Moves the batch `moved` from `pair.from` to `pair.to` if that improves the balance. Where
  // taking the batch out would split the giver into more components than it had, the pieces
  // beyond its largest go with the batch, which they hang on: refusing such a batch was the most
  // frequent refusal on Cubicle's protocol (docs/partition.md).
  bool TryMove(const Pair& pair, std::span<const VertexIndex> moved) {
    const auto [from, to, components, to_components, out_of_heaviest, free_piece] = pair;
    std::vector<VertexIndex> sorted_moved(moved.begin(), moved.end());
    std::sort(sorted_moved.begin(), sorted_moved.end());
    std::vector<VertexIndex> kept;
    std::ranges::set_difference(members_[from], sorted_moved, std::back_inserter(kept));
    const std::vector<VertexIndex> detached = induced_.BeyondLargestComponents(kept, components);
    if (!detached.empty()) {
      if (members_[to].size() + sorted_moved.size() + detached.size() > size_cap_) return false;
      std::vector<VertexIndex> batch;
      std::ranges::merge(sorted_moved, detached, std::back_inserter(batch));
      sorted_moved = std::move(batch);
      kept.clear();
      std::ranges::set_difference(members_[from], sorted_moved, std::back_inserter(kept));
    }
    PartShape from_after = induced_.Shape(kept);
    std::vector<VertexIndex> grown;
    std::ranges::merge(members_[to], sorted_moved, std::back_inserter(grown));
    PartShape to_after = induced_.Shape(grown);
    // A detached piece that is a component of its own need not border `to`; a free piece
    // (MoveFreePiece) adds its own block.
    if (to_after.components() > to_components + (free_piece ? 1U : 0U)) return false;
    // Tried in place, since a move can change every part's work; undone unless it improves.
    for (VertexIndex v : sorted_moved) labels_[v] = to;
    std::swap(members_[from], kept);
    std::swap(members_[to], grown);
    std::swap(shapes_[from], from_after);
    std::swap(shapes_[to], to_after);
    std::vector<double> work_after = turns_.Work(labels_, members_, shapes_);
    if (Improves(from, to, work_after, out_of_heaviest)) {
      work_ = std::move(work_after);
      return true;
    }
    for (VertexIndex v : sorted_moved) labels_[v] = from;
    std::swap(members_[from], kept);
    std::swap(members_[to], grown);
    std::swap(shapes_[from], from_after);
    std::swap(shapes_[to], to_after);
    return false;
  }

  // Both parts of the move end below what `from` had (so a pass between two lighter parts
  // leaves the heaviest where it was), no other part ends above the heaviest (a move that
  // changes the turn order can make a third part factor twice), and a move out of the heaviest
  // part also lowers the parts' excess over the mean (flops are not additive, so the total
  // changes). Not the heaviest part's ratio to the mean: where another part is nearly as heavy,
  // a move out of the heaviest leaves the maximum where it was, and a rule on the ratio refused
  // it.
  [[nodiscard]] bool Improves(PartId from,
                              PartId to,
                              const std::vector<double>& work_after,
                              bool out_of_heaviest) const {
    if (std::max(work_after[from], work_after[to]) >= work_[from]) return false;
    if (*std::max_element(work_after.begin(), work_after.end()) > work_[Heaviest()]) return false;
    return !out_of_heaviest || ExcessOverMean(work_after) < ExcessOverMean(work_);
  }

  const Adjacency& graph_;
  std::vector<PartId>& labels_;
  FactorBalanceOptions options_;
  InducedGraphs induced_;
  TurnAwareWork turns_;
  std::vector<std::vector<VertexIndex>> members_;  // ascending, by part
  std::vector<PartShape> shapes_;                  // by part
  std::vector<double> work_;                       // predicted, by part
  std::size_t size_cap_ = 0;
  std::size_t rounds_ = 0;
};

}  // namespace

double HeaviestOverMean(const std::vector<double>& work) {
  const double mean = MeanOf(work);
  return mean > 0.0 ? *std::max_element(work.begin(), work.end()) / mean : 1.0;
}

std::vector<double> PartFactorWork(const Adjacency& graph,
                                   std::span<const PartId> labels,
                                   std::size_t num_parts,
                                   bool flagged_pose_stage,
                                   int dimension,
                                   std::span<const double> part_scale) {
  BDPGO_ASSERT(labels.size() == graph.num_vertices(), "one label per vertex");
  BDPGO_ASSERT(part_scale.empty() || part_scale.size() == num_parts, "a scale per part");
  BDPGO_ASSERT(dimension == 2 || dimension == 3, "a pose graph is 2D or 3D");
  InducedGraphs induced(graph);
  const std::vector<std::vector<VertexIndex>> members = MembersOf(labels, num_parts);
  std::vector<PartShape> shapes;
  for (const std::vector<VertexIndex>& part : members) shapes.push_back(induced.Shape(part));
  return TurnAwareWork(graph, flagged_pose_stage, dimension, part_scale)
      .Work(labels, members, shapes);
}

Status FactorBalanceOptions::Validate() const {
  if (!(tolerance >= 0.0 && tolerance <= 1.0)) {
    return Status::InvalidArgument(
        fmt::format("factor balance tolerance = {:g} must be in [0, 1]", tolerance));
  }
  if (!(max_size_imbalance >= 1.0 && max_size_imbalance <= 2.0)) {
    return Status::InvalidArgument(fmt::format(
        "factor balance max_size_imbalance = {:g} must be in [1, 2]", max_size_imbalance));
  }
  if (max_rounds < 1) return Status::InvalidArgument("factor balance max_rounds must be >= 1");
  return Status::Ok();
}

FactorBalanceResult BalanceFactorWork(const Adjacency& graph,
                                      std::vector<PartId>* labels,
                                      std::size_t num_parts,
                                      const FactorBalanceOptions& options,
                                      int dimension,
                                      std::span<const double> part_scale) {
  BDPGO_ASSERT(options.Validate().ok(), "validate FactorBalanceOptions first");
  BDPGO_ASSERT(dimension == 2 || dimension == 3, "a pose graph is 2D or 3D");
  BDPGO_ASSERT(labels->size() == graph.num_vertices() && num_parts >= 1, "one label per vertex");
  BDPGO_ASSERT(part_scale.empty() || part_scale.size() == num_parts, "a scale per part");
  if (num_parts == 1 || labels->empty()) {
    return {.before = 1.0,
            .after = 1.0,
            .part_work = PartFactorWork(
                graph, *labels, num_parts, options.flagged_pose_stage, dimension, part_scale)};
  }
  return FactorBalancer(graph, labels, num_parts, options, dimension, part_scale).Run();
}

}  // namespace bdpgo::partition
