#include "solver/coarse_rotation.hpp"

namespace bdpgo::solver::detail {

template <int D>
CoarseRow<D> CoarseRotationTerms<D>::BeginStage(std::span<const CoarseEntry<D>> shared) {
  const auto basis = [&](VertexIndex v) {
    return context_.anchors[v] ? CoarseEntry<D>::Zero().eval() : shared[v];
  };
  own_basis_.clear();
  own_basis_.reserve(context_.problem.own.size());
  for (VertexIndex v : context_.problem.own) own_basis_.push_back(basis(v));
  // Residual X_j − R̃ᵀX_i: its Jacobians in the factors are −R̃ᵀP_i (E_b(i)) and P_j (E_b(j)).
  edges_.clear();
  edges_.reserve(context_.problem.internal.size() + context_.problem.separators.size());
  CoarseRow<D> row;
  for (const auto* list : {&context_.problem.internal, &context_.problem.separators}) {
    for (EdgeIndex e : *list) {
      const Edge<D>& edge = context_.graph.edge(e);
      const double kappa = EdgeWeight(edge, context_.weighting).kappa;
      EdgeTerms terms{edge.from, edge.to, edge.measurement.rotation().transpose(), {}};
      const CoarseEntry<D> jacobian_i = -terms.rotation_t * basis(edge.from);
      const CoarseEntry<D> jacobian_j = basis(edge.to);
      terms.to_rhs = AddEdgeToRow<D>(
          context_.block, PlaceEdge<D>(context_, edge, jacobian_i, jacobian_j, kappa), &row);
      edges_.push_back(terms);
    }
  }
  return row;
}

template <int D>
CoarseEntry<D> CoarseRotationTerms<D>::RightHandSide(std::span<const CoarseEntry<D>> shared) const {
  CoarseEntry<D> rhs = CoarseEntry<D>::Zero();
  for (const EdgeTerms& edge : edges_) {
    const CoarseEntry<D> residual = shared[edge.to] - edge.rotation_t * shared[edge.from];
    rhs.noalias() += edge.to_rhs * residual;
  }
  return rhs;
}

template <int D>
void CoarseRotationTerms<D>::Apply(const CoarseEntry<D>& factor,
                                   std::span<CoarseEntry<D>> shared) const {
  for (std::size_t k = 0; k < context_.problem.own.size(); ++k) {
    const VertexIndex v = context_.problem.own[k];
    if (!context_.anchors[v]) shared[v] += own_basis_[k] * factor;
  }
}

template class CoarseRotationTerms<2>;
template class CoarseRotationTerms<3>;

}  // namespace bdpgo::solver::detail
