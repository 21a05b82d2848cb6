#include "solver/coarse_translation.hpp"

#include <cmath>

namespace bdpgo::solver::detail {

template <int D>
CoarseRow<D> CoarseTranslationTerms<D>::BeginStage(std::span<const Pose<D>> linearization) {
  edges_.clear();
  CoarseRow<D> row;
  for (const auto* list : {&context_.problem.internal, &context_.problem.separators}) {
    for (EdgeIndex e : *list) {
      const Edge<D>& edge = context_.graph.edge(e);
      const ChordalWeight weight = EdgeWeight(edge, context_.weighting);
      // The translation rows √τ·(t_j − t_i − R_i t̃) move by −√τ·s_bi + √τ·s_bj.
      const CoarseEntry<D> shift = std::sqrt(weight.tau) * CoarseEntry<D>::Identity();
      const CoarseEdge<D> placed = PlaceEdge<D>(context_, edge, -shift, shift, 1.0);
      if (placed.bi == placed.bj && placed.free_i && placed.free_j) continue;  // never moves
      ChordalJacobian<D> jacobian_i;
      ChordalJacobian<D> jacobian_j;
      const ChordalResidualVector<D> residual = ChordalResidual<D>(linearization[edge.from],
                                                                   linearization[edge.to],
                                                                   edge.measurement,
                                                                   weight,
                                                                   &jacobian_i,
                                                                   &jacobian_j);
      EdgeTerms terms{edge.from,
                      edge.to,
                      residual.template tail<D>(),
                      jacobian_i.template bottomRows<D>(),
                      jacobian_j.template bottomRows<D>(),
                      AddEdgeToRow<D>(context_.block, placed, &row)};
      edges_.push_back(terms);
    }
  }
  return row;
}

template <int D>
Vector<D> CoarseTranslationTerms<D>::RightHandSide(std::span<const Tangent<D>> shared) const {
  Vector<D> rhs = Vector<D>::Zero();
  for (const EdgeTerms& edge : edges_) {
    const Vector<D> residual =
        edge.residual + edge.jacobian_i * shared[edge.from] + edge.jacobian_j * shared[edge.to];
    rhs.noalias() += edge.to_rhs * residual;
  }
  return rhs;
}

template <int D>
void CoarseTranslationTerms<D>::Apply(const Vector<D>& shift, std::span<Tangent<D>> shared) const {
  for (VertexIndex v : context_.problem.own) {
    if (!context_.anchors[v]) shared[v].template head<D>() += shift;
  }
}

template class CoarseTranslationTerms<2>;
template class CoarseTranslationTerms<3>;

}  // namespace bdpgo::solver::detail
