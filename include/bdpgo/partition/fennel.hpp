// FENNEL streaming partitioning (Tsourakakis et al.), the first stage of BDPGO: each new keyframe
// goes to the part that maximizes
//   δg(v, P_i) = |P_i ∩ N(v)| − α·γ·|P_i|^(γ−1),   α = n_e · k^(γ−1) / n_v^γ,
// where N(v) are the neighbours already in the graph and n_v, n_e the expected vertex and edge
// counts. Parts holding ⌈ν·n_v/k⌉ vertices or more are full and skipped (the hard cap of the
// paper's scripts, ν = 1.1). Optionally a part is also full when the solvers' work it holds
// (work.hpp) would pass a multiple of the mean. Ties go to the smaller part, then to the lower
// label.
#pragma once

#include <cstddef>
#include <span>
#include <vector>

#include <bdpgo/core/status.hpp>
#include <bdpgo/partition/partition.hpp>

namespace bdpgo::partition {

struct FennelOptions {
  double gamma = 1.5;  // size penalty exponent, > 1
  double nu = 1.1;     // load limit: a part is full at ⌈ν·n_v/k⌉ vertices, ≥ 1
  // Count the load limit from the vertices placed so far (plus the new one) instead of the
  // expected n_v. The paper uses the expected count, which lets parts drift up to ν·(|V| + dn)/k
  // between repartitions; the current count keeps them within ν of the mean at every step.
  bool capacity_from_current_size = false;
  // Also treat a part as full when one more vertex would take it beyond this multiple of the
  // smallest part, which bounds λ_imb between repartitions; 0 turns it off, else ≥ 1.
  double max_imbalance = 0.0;
  // Also treat a part as full when its work plus the new vertex's would pass this multiple of the
  // mean work (the new vertex counted); 0 turns it off, else ≥ 1.
  double max_work_imbalance = 0.0;
  [[nodiscard]] Status Validate() const;
};

// The work of the parts and of the vertex being placed, for FennelOptions::max_work_imbalance.
struct PlacementWork {
  std::span<const double> parts;  // empty: no work cap
  double vertex = 0.0;
};

class Fennel {
 public:
  Fennel(std::size_t num_parts, const FennelOptions& options);

  // The expected totals n_v (≥ 1) and n_e (≥ 0) that α and the cap use.
  void SetExpectedSize(double vertices, double edges);
  // UpdateFENNELParam after a repartition of a graph with |V| vertices and |E| edges, expecting dn
  // more keyframes before the next: n_v ← |V| + dn, n_e ← (|V| + dn)/|V| · |E|.
  void UpdateParameters(std::size_t vertices, std::size_t edges, std::size_t dn);

  [[nodiscard]] double alpha() const;
  // The load limit for the expected size; see capacity_from_current_size for the other rule.
  [[nodiscard]] std::size_t capacity() const;
  [[nodiscard]] double expected_vertices() const { return expected_vertices_; }
  [[nodiscard]] double expected_edges() const { return expected_edges_; }

  // The part for a new vertex. `neighbour_parts` holds the part of each distinct neighbour
  // (kNoPart entries are ignored), `sizes` the current part sizes, and `eligible` (empty: all)
  // which parts may receive it, e.g. those of the robots in reach. When every eligible part is
  // full, the smallest one is chosen. Returns kNoPart only if no part is eligible.
  [[nodiscard]] PartId Choose(std::span<const PartId> neighbour_parts,
                              std::span<const std::size_t> sizes,
                              const std::vector<bool>& eligible = {},
                              const PlacementWork& work = {}) const;

 private:
  // Per part, whether it may take no more vertices: at the load limit, past the work cap, or
  // one vertex past max_imbalance × the smallest eligible part.
  [[nodiscard]] std::vector<bool> FullParts(std::span<const std::size_t> sizes,
                                            const std::vector<bool>& eligible,
                                            const PlacementWork& work) const;

  std::size_t num_parts_;
  FennelOptions options_;
  double expected_vertices_ = 1.0;
  double expected_edges_ = 0.0;
};

}  // namespace bdpgo::partition
