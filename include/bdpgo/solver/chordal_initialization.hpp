// The chordal relaxation initialization (Carlone et al.; the first stage of DGS, solved
// centrally):
//  1. rotations: minimize Σ κ‖R_j − R_i R̃_ij‖²_F over unconstrained D×D matrices, which is linear
//     least squares; each row of R is independent, so one sparse matrix serves D right-hand sides.
//     Then project every result to the nearest rotation.
//  2. translations: with those rotations fixed, minimize Σ τ‖t_j − t_i − R_i t̃_ij‖², linear again,
//     with the weighted graph Laplacian for D right-hand sides.
// The gauge is fixed by anchors that keep their current pose: the FIX-ed vertices, or, in a
// connected component without any, its first vertex.
#pragma once

#include <vector>

#include <bdpgo/core/costs.hpp>
#include <bdpgo/core/pose_graph.hpp>

namespace bdpgo::solver {

// One bool per vertex: the vertices that hold the gauge as described above.
template <int D>
std::vector<bool> GaugeAnchors(const PoseGraph<D>& graph);
// The first vertex GaugeAnchors marks (kInvalidVertex for an empty graph): the anchor whose frame
// the others' poses are expressed in.
template <int D>
VertexIndex FirstGaugeAnchor(const PoseGraph<D>& graph);

// The initialized poses, by dense index. Fails only if a linear system is singular, which the
// anchors rule out for valid graphs.
template <int D>
Result<std::vector<Pose<D>>> ChordalInitialization(
    const PoseGraph<D>& graph, ChordalWeighting weighting = ChordalWeighting::kSeSync);

}  // namespace bdpgo::solver
