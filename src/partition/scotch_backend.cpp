// SCOTCH_graphRepart, following the recipe measured in docs (partitioning.md §2): an explicit
// multilevel strategy with a final exactifying pass, and a deterministic one-thread context that
// is reseeded before every call (a bound context otherwise keeps its random stream between calls).
#include <algorithm>
#include <cstdint>
#include <cstdio>  // scotch.h needs FILE
#include <scotch.h>

#include <fmt/format.h>

#include "partition/backend.hpp"

namespace bdpgo::partition::detail {
namespace {

static_assert(sizeof(SCOTCH_Num) == sizeof(std::int32_t), "bdpgo links the int32 Scotch");

// Scotch's own QUALITY|BALANCE mapping template, coarsening to 20·k vertices, with the trailing
// x{}f{} pass that makes the balance exact. The band diffusion while uncoarsening runs 10 passes
// instead of the template's 40: on the six benchmark scenarios the cut and migrations were the
// same and a repartition 25–30 % faster.
std::string MultilevelStrategy(std::size_t num_parts, double balance) {
  const std::size_t vert = 20 * num_parts;
  const std::string b = fmt::format("{:g}", balance);
  const std::string band = fmt::format(
      "m{{vert=120,low=h{{pass=10}}f{{bal={0},move=120}},asc=b{{bnd=(d{{pass=40}}|)f{{bal={0},move="
      "120}},"
      "org=f{{bal={0},move=120}}}}}}",
      b);
  return fmt::format(
      "m{{vert={1},low=r{{job=t,map=t,poli=S,bal={0},sep={2}|{2}}},asc=b{{bnd=d{{pass=10}}f{{bal={"
      "0},move=200}},"
      "org=f{{bal={0},move=200}}}}}}x{{bal={0}}}f{{bal={0},move=200}}",
      b,
      vert,
      band);
}

// SCOTCH_graphRepart 7.0.3 crashes (in archCmpltDomIncl) when most vertices have no old part
// (−1). Vertices without one therefore get a provisional old part, that of the nearest labelled
// vertex (multi-source BFS), with a move cost of 0, so placing them stays free.
struct RepartInput {
  std::vector<SCOTCH_Num> old;
  std::vector<SCOTCH_Num> move_cost;
};

RepartInput ProvisionalOldParts(const Adjacency& graph, std::span<const PartId> old_labels) {
  const std::size_t n = old_labels.size();
  RepartInput input{std::vector<SCOTCH_Num>(n, -1), std::vector<SCOTCH_Num>(n, 1)};
  std::vector<VertexIndex> frontier;
  for (VertexIndex v = 0; v < n; ++v) {
    if (old_labels[v] == kNoPart) continue;
    input.old[v] = static_cast<SCOTCH_Num>(old_labels[v]);
    frontier.push_back(v);
  }
  for (std::size_t head = 0; head < frontier.size(); ++head) {
    const VertexIndex v = frontier[head];
    for (std::uint32_t k = graph.offsets[v]; k < graph.offsets[v + 1]; ++k) {
      const VertexIndex w = graph.targets[k];
      if (input.old[w] >= 0) continue;
      input.old[w] = input.old[v];
      input.move_cost[w] = 0;
      frontier.push_back(w);
    }
  }
  // Components without any labelled vertex: part 0, free to move.
  for (VertexIndex v = 0; v < n; ++v) {
    if (input.old[v] >= 0) continue;
    input.old[v] = 0;
    input.move_cost[v] = 0;
  }
  return input;
}

bool HasEmptyPart(const std::vector<SCOTCH_Num>& parts, std::size_t num_parts) {
  std::vector<bool> used(num_parts, false);
  for (SCOTCH_Num p : parts) {
    if (p >= 0 && static_cast<std::size_t>(p) < num_parts) used[static_cast<std::size_t>(p)] = true;
  }
  return std::find(used.begin(), used.end(), false) != used.end();
}

class ScotchBackend final : public Backend {
 public:
  explicit ScotchBackend(const RepartitionOptions& options) : options_(options) {
    SCOTCH_contextInit(&context_);
    SCOTCH_contextOptionSetNum(&context_, SCOTCH_OPTIONNUMDETERMINISTIC, 1);
    SCOTCH_contextOptionSetNum(&context_, SCOTCH_OPTIONNUMRANDOMFIXEDSEED, 1);
    SCOTCH_contextThreadSpawn(&context_, 1, nullptr);
  }
  ~ScotchBackend() override { SCOTCH_contextExit(&context_); }
  ScotchBackend(const ScotchBackend&) = delete;
  ScotchBackend& operator=(const ScotchBackend&) = delete;

  [[nodiscard]] const char* name() const override { return "scotch"; }

  std::optional<std::vector<PartId>> Compute(const Adjacency& graph,
                                             std::span<const PartId> old_labels,
                                             std::size_t num_parts,
                                             const BalanceTarget& target) override {
    const std::span<const std::uint32_t> work = target.work;
    const auto n = static_cast<SCOTCH_Num>(graph.num_vertices());
    std::vector<SCOTCH_Num> xadj(graph.offsets.begin(), graph.offsets.end());
    std::vector<SCOTCH_Num> adjacency(graph.targets.begin(), graph.targets.end());
    const bool has_old_parts =
        std::any_of(old_labels.begin(), old_labels.end(), [](PartId p) { return p != kNoPart; });
    RepartInput input = ProvisionalOldParts(graph, old_labels);
    // graphRepart also crashes (13 of 40 random inputs) when a part has no old vertex, as when
    // a robot joins the swarm; decline, and the Repartitioner falls back to METIS + relabel.
    if (has_old_parts && HasEmptyPart(input.old, num_parts)) return std::nullopt;
    std::vector<SCOTCH_Num> parts(static_cast<std::size_t>(n), 0);
    // Scotch balances one weight: the work when asked to (the count is checked afterwards).
    std::vector<SCOTCH_Num> vertex_work(work.begin(), work.end());
    const double balance = work.empty() ? target.count_tolerance
                                        : std::min(target.count_tolerance, target.work_tolerance);
    SCOTCH_Graph plain;
    SCOTCH_Graph bound;
    SCOTCH_Strat strategy;
    SCOTCH_graphInit(&plain);
    SCOTCH_graphInit(&bound);
    SCOTCH_stratInit(&strategy);
    bool ok = SCOTCH_graphBuild(&plain,
                                0,
                                n,
                                xadj.data(),
                                nullptr,
                                work.empty() ? nullptr : vertex_work.data(),
                                nullptr,
                                xadj.back(),
                                adjacency.data(),
                                nullptr) == 0 &&
              SCOTCH_graphCheck(&plain) == 0 &&
              SCOTCH_contextBindGraph(&context_, &plain, &bound) == 0 &&
              SCOTCH_stratGraphMap(&strategy, MultilevelStrategy(num_parts, balance).c_str()) == 0;
    if (ok) {
      SCOTCH_contextRandomSeed(&context_, static_cast<SCOTCH_Num>(options_.seed));
      const auto k = static_cast<SCOTCH_Num>(num_parts);
      ok = has_old_parts ? SCOTCH_graphRepart(&bound,
                                              k,
                                              input.old.data(),
                                              options_.migration_cost,
                                              input.move_cost.data(),
                                              &strategy,
                                              parts.data()) == 0
                         : SCOTCH_graphPart(&bound, k, &strategy, parts.data()) == 0;
    }
    SCOTCH_stratExit(&strategy);
    SCOTCH_graphExit(&bound);
    SCOTCH_graphExit(&plain);
    if (!ok) return std::nullopt;
    std::vector<PartId> labels(parts.size());
    for (std::size_t v = 0; v < parts.size(); ++v) {
      labels[v] = parts[v] < 0 ? kNoPart : static_cast<PartId>(parts[v]);
    }
    return labels;
  }

 private:
  RepartitionOptions options_;
  SCOTCH_Context context_;
};

}  // namespace

std::unique_ptr<Backend> CreateScotchBackend(const RepartitionOptions& options) {
  return std::make_unique<ScotchBackend>(options);
}

}  // namespace bdpgo::partition::detail
