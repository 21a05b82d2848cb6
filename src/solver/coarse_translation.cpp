#include "solver/coarse_translation.hpp"

#include <cmath>

namespace bdpgo::solver::detail {

template <int D, int Unknowns>
auto CoarseTranslationTerms<D, Unknowns>::TranslationRows(const Edge<D>& edge,
                                                          const ChordalWeight& weight,
                                                          std::span<const Pose<D>> poses) const
    -> EdgeTerms {
  EdgeTerms terms{edge.from, edge.to, {}, {}, {}, {}};
  if constexpr (Unknowns == D) {
    // Linear in the translations themselves.
    const double root_tau = std::sqrt(weight.tau);
    terms.residual = -root_tau * (poses[edge.from].rotation() * edge.measurement.translation());
    terms.jacobian_i = -root_tau * CoarseEntry<D>::Identity();
    terms.jacobian_j = root_tau * CoarseEntry<D>::Identity();
  } else {
    // The Gauss–Newton model's rows at the linearization point, in the increments.
    ChordalJacobian<D> jacobian_i;
    ChordalJacobian<D> jacobian_j;
    const ChordalResidualVector<D> residual = ChordalResidual<D>(
        poses[edge.from], poses[edge.to], edge.measurement, weight, &jacobian_i, &jacobian_j);
    terms.residual = residual.template tail<D>();
    terms.jacobian_i = jacobian_i.template bottomRows<D>();
    terms.jacobian_j = jacobian_j.template bottomRows<D>();
  }
  return terms;
}

template <int D, int Unknowns>
CoarseRow<D> CoarseTranslationTerms<D, Unknowns>::BeginStage(std::span<const Pose<D>> poses) {
  edges_.clear();
  // Mostly separators: an internal edge between free poses never moves.
  edges_.reserve(context_.problem.separators.size());
  CoarseRow<D> row;
  for (const auto* list : {&context_.problem.internal, &context_.problem.separators}) {
    for (EdgeIndex e : *list) {
      const Edge<D>& edge = context_.graph.edge(e);
      const ChordalWeight weight = EdgeWeight(edge, context_.weighting);
      // The translation rows √τ·(t_j − t_i − R_i t̃) move by −√τ·s_bi + √τ·s_bj.
      const CoarseEntry<D> shift = std::sqrt(weight.tau) * CoarseEntry<D>::Identity();
      const CoarseEdge<D> placed = PlaceEdge<D>(context_, edge, -shift, shift, 1.0);
      if (placed.bi == placed.bj && placed.free_i && placed.free_j) continue;  // never moves
      EdgeTerms terms = TranslationRows(edge, weight, poses);
      terms.to_rhs = AddEdgeToRow<D>(context_.block, placed, &row);
      edges_.push_back(terms);
    }
  }
  return row;
}

template <int D, int Unknowns>
Vector<D> CoarseTranslationTerms<D, Unknowns>::RightHandSide(std::span<const Value> shared) const {
  Vector<D> rhs = Vector<D>::Zero();
  for (const EdgeTerms& edge : edges_) {
    const Vector<D> residual =
        edge.residual + edge.jacobian_i * shared[edge.from] + edge.jacobian_j * shared[edge.to];
    rhs.noalias() += edge.to_rhs * residual;
  }
  return rhs;
}

template <int D, int Unknowns>
void CoarseTranslationTerms<D, Unknowns>::Apply(const Vector<D>& shift,
                                                std::span<Value> shared) const {
  for (VertexIndex v : context_.problem.own) {
    if (!context_.anchors[v]) shared[v].template head<D>() += shift;
  }
}

template class CoarseTranslationTerms<2>;
template class CoarseTranslationTerms<3>;
template class CoarseTranslationTerms<2, 2>;
template class CoarseTranslationTerms<3, 3>;

}  // namespace bdpgo::solver::detail
