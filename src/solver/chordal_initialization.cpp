#include <algorithm>

#include <Eigen/SparseCholesky>
#include <Eigen/SparseCore>

#include <bdpgo/solver/chordal_initialization.hpp>

#include "solver/sparse_blocks.hpp"

namespace bdpgo::solver {
namespace {

using detail::AddBlock;
using detail::SparseMatrix;
using detail::Triplets;

// Dense positions of the free (non-anchor) vertices in the linear systems.
struct Unknowns {
  std::vector<int> slot;  // −1 for anchors
  int count = 0;
};

Unknowns NumberUnknowns(const std::vector<bool>& anchors) {
  Unknowns u;
  u.slot.assign(anchors.size(), -1);
  for (std::size_t v = 0; v < anchors.size(); ++v) {
    if (!anchors[v]) u.slot[v] = u.count++;
  }
  return u;
}

Result<Eigen::MatrixXd> SolveNormalEquations(int size,
                                             const Triplets& triplets,
                                             const Eigen::MatrixXd& rhs) {
  SparseMatrix h(size, size);
  h.setFromTriplets(triplets.begin(), triplets.end());
  Eigen::SimplicialLDLT<SparseMatrix> ldlt(h);
  if (ldlt.info() != Eigen::Success) {
    return Status::FailedPrecondition("chordal initialization: singular linear system");
  }
  Eigen::MatrixXd x = ldlt.solve(rhs);
  if (ldlt.info() != Eigen::Success || !x.allFinite()) {
    return Status::FailedPrecondition("chordal initialization: the linear solve failed");
  }
  return x;
}

// Stage 1: relaxed rotations, then projected. Row a of R_v is the unknown column x_v of RHS a.
template <int D>
Result<std::vector<RotationMatrix<D>>> EstimateRotations(const PoseGraph<D>& graph,
                                                         const Unknowns& unknowns,
                                                         ChordalWeighting weighting) {
  const Eigen::Matrix<double, D, D> identity = Eigen::Matrix<double, D, D>::Identity();
  Triplets triplets;
  Eigen::MatrixXd rhs = Eigen::MatrixXd::Zero(D * unknowns.count, D);
  for (const Edge<D>& e : graph.edges()) {
    const double kappa = EdgeWeight(e, weighting).kappa;
    const RotationMatrix<D>& rm = e.measurement.rotation();
    const int si = unknowns.slot[e.from];
    const int sj = unknowns.slot[e.to];
    // Residual x_j − R̃ᵀ x_i.
    if (si >= 0) AddBlock(&triplets, D * si, D * si, (kappa * identity).eval());
    if (sj >= 0) AddBlock(&triplets, D * sj, D * sj, (kappa * identity).eval());
    if (si >= 0 && sj >= 0) {
      AddBlock(&triplets, D * si, D * sj, (-kappa * rm).eval());
      AddBlock(&triplets, D * sj, D * si, (-kappa * rm.transpose()).eval());
    } else if (si >= 0) {
      rhs.middleRows<D>(D * si) += kappa * rm * graph.vertex(e.to).pose.rotation().transpose();
    } else if (sj >= 0) {
      rhs.middleRows<D>(D * sj) +=
          kappa * rm.transpose() * graph.vertex(e.from).pose.rotation().transpose();
    }
  }
  std::vector<RotationMatrix<D>> rotations(graph.num_vertices());
  for (VertexIndex v = 0; v < graph.num_vertices(); ++v)
    rotations[v] = graph.vertex(v).pose.rotation();
  if (unknowns.count == 0) return rotations;
  Result<Eigen::MatrixXd> x = SolveNormalEquations(D * unknowns.count, triplets, rhs);
  if (!x.ok()) return x.status();
  for (VertexIndex v = 0; v < graph.num_vertices(); ++v) {
    const int s = unknowns.slot[v];
    if (s < 0) continue;
    const RotationMatrix<D> relaxed = x->template middleRows<D>(D * s).transpose();
    rotations[v] = ProjectToRotation<D>(relaxed);
  }
  return rotations;
}

// Stage 2: translations for fixed rotations; residual t_j − t_i − R_i t̃.
template <int D>
Result<std::vector<Vector<D>>> EstimateTranslations(const PoseGraph<D>& graph,
                                                    const Unknowns& unknowns,
                                                    const std::vector<RotationMatrix<D>>& rotations,
                                                    ChordalWeighting weighting) {
  Triplets triplets;
  Eigen::MatrixXd rhs = Eigen::MatrixXd::Zero(unknowns.count, D);
  for (const Edge<D>& e : graph.edges()) {
    const double tau = EdgeWeight(e, weighting).tau;
    const Vector<D> c = rotations[e.from] * e.measurement.translation();
    const int si = unknowns.slot[e.from];
    const int sj = unknowns.slot[e.to];
    if (si >= 0) triplets.emplace_back(si, si, tau);
    if (sj >= 0) triplets.emplace_back(sj, sj, tau);
    if (si >= 0 && sj >= 0) {
      triplets.emplace_back(si, sj, -tau);
      triplets.emplace_back(sj, si, -tau);
      rhs.row(sj) += tau * c.transpose();
      rhs.row(si) -= tau * c.transpose();
    } else if (sj >= 0) {
      rhs.row(sj) += tau * (graph.vertex(e.from).pose.translation() + c).transpose();
    } else if (si >= 0) {
      rhs.row(si) += tau * (graph.vertex(e.to).pose.translation() - c).transpose();
    }
  }
  std::vector<Vector<D>> translations(graph.num_vertices());
  for (VertexIndex v = 0; v < graph.num_vertices(); ++v) {
    translations[v] = graph.vertex(v).pose.translation();
  }
  if (unknowns.count == 0) return translations;
  Result<Eigen::MatrixXd> x = SolveNormalEquations(unknowns.count, triplets, rhs);
  if (!x.ok()) return x.status();
  for (VertexIndex v = 0; v < graph.num_vertices(); ++v) {
    if (unknowns.slot[v] >= 0) translations[v] = x->row(unknowns.slot[v]).transpose();
  }
  return translations;
}

}  // namespace

template <int D>
std::vector<bool> GaugeAnchors(const PoseGraph<D>& graph) {
  const Components components = ConnectedComponents(BuildAdjacency(graph));
  std::vector<bool> anchored_component(components.count, false);
  std::vector<bool> anchors(graph.num_vertices(), false);
  for (VertexIndex v = 0; v < graph.num_vertices(); ++v) {
    if (graph.vertex(v).fixed) {
      anchors[v] = true;
      anchored_component[components.label[v]] = true;
    }
  }
  for (VertexIndex v = 0; v < graph.num_vertices(); ++v) {
    if (!anchored_component[components.label[v]]) {
      anchors[v] = true;
      anchored_component[components.label[v]] = true;
    }
  }
  return anchors;
}

template <int D>
VertexIndex FirstGaugeAnchor(const PoseGraph<D>& graph) {
  const std::vector<bool> anchors = GaugeAnchors(graph);
  const auto first = std::find(anchors.begin(), anchors.end(), true);
  return first == anchors.end() ? kInvalidVertex
                                : static_cast<VertexIndex>(first - anchors.begin());
}

template <int D>
Result<std::vector<Pose<D>>> ChordalInitialization(const PoseGraph<D>& graph,
                                                   ChordalWeighting weighting) {
  const Unknowns unknowns = NumberUnknowns(GaugeAnchors(graph));
  Result<std::vector<RotationMatrix<D>>> rotations = EstimateRotations(graph, unknowns, weighting);
  if (!rotations.ok()) return rotations.status();
  Result<std::vector<Vector<D>>> translations =
      EstimateTranslations(graph, unknowns, *rotations, weighting);
  if (!translations.ok()) return translations.status();
  std::vector<Pose<D>> poses;
  poses.reserve(graph.num_vertices());
  for (VertexIndex v = 0; v < graph.num_vertices(); ++v) {
    poses.emplace_back((*rotations)[v], (*translations)[v]);
  }
  return poses;
}

template std::vector<bool> GaugeAnchors<2>(const PoseGraph<2>&);
template std::vector<bool> GaugeAnchors<3>(const PoseGraph<3>&);
template VertexIndex FirstGaugeAnchor<2>(const PoseGraph<2>&);
template VertexIndex FirstGaugeAnchor<3>(const PoseGraph<3>&);
template Result<std::vector<Pose<2>>> ChordalInitialization<2>(const PoseGraph<2>&,
                                                               ChordalWeighting);
template Result<std::vector<Pose<3>>> ChordalInitialization<3>(const PoseGraph<3>&,
                                                               ChordalWeighting);

}  // namespace bdpgo::solver
