#include <algorithm>

#include <gtest/gtest.h>

#include <bdpgo/core/rng.hpp>
#include <bdpgo/io/generators.hpp>
#include <bdpgo/solver/robot_problem.hpp>

#include "solver/coarse_rotation.hpp"
#include "solver/coarse_translation.hpp"
#include "testing/testing.hpp"

namespace bdpgo::solver::detail {
namespace {

using Block3 = CoarseEntry<3>;

// The rotation stage's cost Σ ‖X_j − R̃ᵀX_i‖² (unit weights).
double StageCost(const PoseGraph<3>& graph, const std::vector<Block3>& x) {
  double cost = 0.0;
  for (const Edge<3>& e : graph.edges())
    cost += (x[e.to] - e.measurement.rotation().transpose() * x[e.from]).squaredNorm();
  return cost;
}

// A 4×4×4 grid cut into four slabs of the dense order, vertex 0 the anchor.
struct Swarm {
  PoseGraph<3> graph;
  PoseGraph<3> truth;
  std::vector<RobotId> owner;
  std::vector<RobotProblem> blocks;
  std::vector<bool> anchors;
};

// Measurements from the truth when `rotation_noise` is 0, else the generator's noisy ones.
Swarm SlabSwarm(double rotation_noise) {
  io::Grid3dOptions options;
  options.side = 4;
  options.noise = {0.01, std::max(rotation_noise, 1e-3)};
  io::GeneratedDataset<3> data = testing::ValueOrDie(io::GenerateGrid3d(options));
  Swarm swarm;
  swarm.truth = std::move(data.ground_truth);
  for (VertexIndex v = 0; v < swarm.truth.num_vertices(); ++v)
    testing::ValueOrDie(
        swarm.graph.AddVertex(swarm.truth.vertex(v).id, swarm.truth.vertex(v).pose));
  for (Edge<3> e : data.noisy.edges()) {
    if (rotation_noise == 0.0)
      e.measurement = swarm.truth.vertex(e.from).pose.Between(swarm.truth.vertex(e.to).pose);
    testing::ValueOrDie(swarm.graph.AddEdge(e));
  }
  const std::size_t n = swarm.graph.num_vertices();
  for (std::size_t v = 0; v < n; ++v) swarm.owner.push_back(static_cast<RobotId>(v * 4 / n));
  swarm.blocks = testing::ValueOrDie(SplitIntoRobots(swarm.graph, swarm.owner, 4));
  swarm.anchors.assign(n, false);
  swarm.anchors[0] = true;
  return swarm;
}

// One coarse correction of `x` over the swarm's blocks, as DGS's runner does it, with the terms'
// BeginStage reading `source`.
template <typename Terms, typename Source, typename Value>
void Correct(const Swarm& swarm, const Source& source, std::vector<Value>* x) {
  const std::span<const std::uint32_t> block_of(swarm.owner.data(), swarm.owner.size());
  std::vector<Terms> terms;
  CoarseSystem<3> system(swarm.blocks.size());
  for (std::uint32_t b = 0; b < swarm.blocks.size(); ++b) {
    terms.emplace_back(CoarseBlockContext<3>{
        swarm.graph, swarm.blocks[b], b, block_of, swarm.anchors, ChordalWeighting::kUnit});
    system.AddRow(b, terms.back().BeginStage(source));
  }
  system.Factor();
  using Move = typename Terms::Move;
  std::vector<Move> rhs;
  for (const auto& t : terms) rhs.push_back(t.RightHandSide(*x));
  const std::vector<Move> moves = system.template Solve<Move::ColsAtCompileTime>(rhs);
  for (std::uint32_t b = 0; b < terms.size(); ++b) terms[b].Apply(moves[b], *x);
}

void CorrectRotations(const Swarm& swarm, std::vector<Block3>* x) {
  Correct<CoarseRotationTerms<3>>(swarm, std::span<const Block3>(*x), x);
}

TEST(CoarseRotationTest, OneCorrectionUndoesATurnOfEachBlock) {
  // Noise-free measurements: the true rotations cost nothing. Each block's poses (but the anchor)
  // turned by a right factor of their own is exactly what the correction can undo.
  const Swarm swarm = SlabSwarm(0.0);
  Rng rng(5);
  std::vector<Block3> turn;
  for (int b = 0; b < 4; ++b)
    turn.push_back(So3Exp(Eigen::Vector3d(rng.Normal(0, 0.3), rng.Normal(0, 0.3), 0.2)));
  std::vector<Block3> x;
  for (VertexIndex v = 0; v < swarm.graph.num_vertices(); ++v) {
    const Block3 exact = swarm.truth.vertex(v).pose.rotation().transpose();
    x.push_back(swarm.anchors[v] ? exact : Block3(exact * turn[swarm.owner[v]]));
  }
  const double before = StageCost(swarm.graph, x);
  ASSERT_GT(before, 1.0);
  CorrectRotations(swarm, &x);
  EXPECT_LT(StageCost(swarm.graph, x), 1e-18 * before);
  for (VertexIndex v = 0; v < swarm.graph.num_vertices(); ++v) {
    EXPECT_LT((x[v] - swarm.truth.vertex(v).pose.rotation().transpose()).norm(), 1e-9) << v;
  }
}

TEST(CoarseRotationTest, NeverRaisesTheStagesCost) {
  // Noisy measurements and estimates scattered around the truth: the correction minimizes the
  // cost over its moves, and no move (all factors zero) is one of them.
  const Swarm swarm = SlabSwarm(0.05);
  Rng rng(9);
  for (int trial = 0; trial < 5; ++trial) {
    std::vector<Block3> x;
    for (VertexIndex v = 0; v < swarm.graph.num_vertices(); ++v) {
      const Eigen::Vector3d w(rng.Normal(0, 0.2), rng.Normal(0, 0.2), rng.Normal(0, 0.2));
      x.push_back(swarm.anchors[v]
                      ? Block3(swarm.truth.vertex(v).pose.rotation().transpose())
                      : Block3((swarm.truth.vertex(v).pose.rotation() * So3Exp(w)).transpose()));
    }
    const double before = StageCost(swarm.graph, x);
    CorrectRotations(swarm, &x);
    const double after = StageCost(swarm.graph, x);
    EXPECT_LT(after, before) << "trial " << trial;
    EXPECT_GT(after, 0.0);
  }
}

// The pose stage's quadratic model Σ ‖r + J_i·δ_i + J_j·δ_j‖² at `linearization` (unit weights).
double ModelCost(const PoseGraph<3>& graph,
                 const std::vector<Pose<3>>& linearization,
                 const std::vector<Tangent<3>>& delta) {
  double cost = 0.0;
  for (const Edge<3>& e : graph.edges()) {
    ChordalJacobian<3> jacobian_i;
    ChordalJacobian<3> jacobian_j;
    const ChordalResidualVector<3> r = ChordalResidual<3>(linearization[e.from],
                                                          linearization[e.to],
                                                          e.measurement,
                                                          ChordalWeight{1.0, 1.0},
                                                          &jacobian_i,
                                                          &jacobian_j);
    cost += (r + jacobian_i * delta[e.from] + jacobian_j * delta[e.to]).squaredNorm();
  }
  return cost;
}

void CorrectTranslations(const Swarm& swarm,
                         const std::vector<Pose<3>>& linearization,
                         std::vector<Tangent<3>>* delta) {
  Correct<CoarseTranslationTerms<3>>(swarm, std::span<const Pose<3>>(linearization), delta);
}

std::vector<Pose<3>> TruePoses(const Swarm& swarm) {
  std::vector<Pose<3>> poses;
  for (VertexIndex v = 0; v < swarm.truth.num_vertices(); ++v)
    poses.push_back(swarm.truth.vertex(v).pose);
  return poses;
}

// One random translation for each of the swarm's four blocks.
std::vector<Eigen::Vector3d> RandomShifts(std::uint64_t seed) {
  Rng rng(seed);
  std::vector<Eigen::Vector3d> shift;
  for (int b = 0; b < 4; ++b)
    shift.emplace_back(rng.Normal(0, 1.0), rng.Normal(0, 1.0), rng.Normal(0, 1.0));
  return shift;
}

TEST(CoarseTranslationTest, OneCorrectionUndoesAShiftOfEachBlock) {
  // Noise-free measurements linearized at the truth: a zero step costs nothing, and each block's
  // free increments shifted by a translation of their own is what the correction can undo.
  const Swarm swarm = SlabSwarm(0.0);
  const std::vector<Pose<3>> truth = TruePoses(swarm);
  const std::vector<Eigen::Vector3d> shift = RandomShifts(3);
  std::vector<Tangent<3>> delta(truth.size(), Tangent<3>::Zero());
  for (VertexIndex v = 0; v < truth.size(); ++v) {
    if (!swarm.anchors[v]) delta[v].head<3>() = shift[swarm.owner[v]];
  }
  const double before = ModelCost(swarm.graph, truth, delta);
  ASSERT_GT(before, 1.0);
  CorrectTranslations(swarm, truth, &delta);
  EXPECT_LT(ModelCost(swarm.graph, truth, delta), 1e-18 * before);
  for (VertexIndex v = 0; v < truth.size(); ++v) EXPECT_LT(delta[v].norm(), 1e-9) << v;
}

TEST(CoarseTranslationTest, NeverRaisesTheModelsCost) {
  // Noisy measurements, a linearization point scattered around the truth and random steps: the
  // correction minimizes the model over its moves, and no move is one of them.
  const Swarm swarm = SlabSwarm(0.05);
  Rng rng(11);
  for (int trial = 0; trial < 5; ++trial) {
    std::vector<Pose<3>> linearization;
    std::vector<Tangent<3>> delta;
    for (VertexIndex v = 0; v < swarm.graph.num_vertices(); ++v) {
      Tangent<3> xi;
      Tangent<3> step;
      for (int k = 0; k < 6; ++k) {
        xi(k) = rng.Normal(0, 0.2);
        step(k) = swarm.anchors[v] ? 0.0 : rng.Normal(0, 0.3);
      }
      const Pose<3>& exact = swarm.truth.vertex(v).pose;
      linearization.push_back(swarm.anchors[v] ? exact : exact * Exp<3>(xi));
      delta.push_back(step);
    }
    const double before = ModelCost(swarm.graph, linearization, delta);
    CorrectTranslations(swarm, linearization, &delta);
    const double after = ModelCost(swarm.graph, linearization, delta);
    EXPECT_LT(after, before) << "trial " << trial;
    EXPECT_GT(after, 0.0);
  }
}

// The translation stage's cost Σ ‖t_j − t_i − R_i t̃‖² at the rotations of `poses` (unit weights).
double TranslationStageCost(const PoseGraph<3>& graph,
                            const std::vector<Pose<3>>& poses,
                            const std::vector<Eigen::Vector3d>& t) {
  double cost = 0.0;
  for (const Edge<3>& e : graph.edges()) {
    const Eigen::Vector3d a = poses[e.from].rotation() * e.measurement.translation();
    cost += (t[e.to] - t[e.from] - a).squaredNorm();
  }
  return cost;
}

void CorrectStageTranslations(const Swarm& swarm,
                              const std::vector<Pose<3>>& poses,
                              std::vector<Eigen::Vector3d>* t) {
  Correct<CoarseTranslationTerms<3, 3>>(swarm, std::span<const Pose<3>>(poses), t);
}

TEST(CoarseTranslationStageTest, OneCorrectionUndoesAShiftOfEachBlock) {
  // Noise-free measurements at the true rotations: the true translations cost nothing, and each
  // block's free translations shifted by one of their own is what the correction can undo.
  const Swarm swarm = SlabSwarm(0.0);
  const std::vector<Pose<3>> truth = TruePoses(swarm);
  const std::vector<Eigen::Vector3d> shift = RandomShifts(7);
  std::vector<Eigen::Vector3d> t;
  for (VertexIndex v = 0; v < truth.size(); ++v) {
    t.push_back(truth[v].translation());
    if (!swarm.anchors[v]) t.back() += shift[swarm.owner[v]];
  }
  const double before = TranslationStageCost(swarm.graph, truth, t);
  ASSERT_GT(before, 1.0);
  CorrectStageTranslations(swarm, truth, &t);
  EXPECT_LT(TranslationStageCost(swarm.graph, truth, t), 1e-18 * before);
  for (VertexIndex v = 0; v < truth.size(); ++v)
    EXPECT_LT((t[v] - truth[v].translation()).norm(), 1e-9) << v;
}

TEST(CoarseTranslationStageTest, FindsTheBestShiftsAtOnce) {
  // Noisy measurements and scattered translations: the correction lowers the cost, and since it
  // is the exact minimum over the blocks' shifts, a second one right after moves nothing.
  const Swarm swarm = SlabSwarm(0.05);
  const std::vector<Pose<3>> truth = TruePoses(swarm);
  Rng rng(13);
  for (int trial = 0; trial < 5; ++trial) {
    std::vector<Eigen::Vector3d> t;
    for (VertexIndex v = 0; v < truth.size(); ++v) {
      t.push_back(truth[v].translation());
      if (!swarm.anchors[v])
        t.back() += Eigen::Vector3d(rng.Normal(0, 0.5), rng.Normal(0, 0.5), rng.Normal(0, 0.5));
    }
    const double before = TranslationStageCost(swarm.graph, truth, t);
    CorrectStageTranslations(swarm, truth, &t);
    const double once = TranslationStageCost(swarm.graph, truth, t);
    const std::vector<Eigen::Vector3d> corrected = t;
    CorrectStageTranslations(swarm, truth, &t);
    EXPECT_LT(once, before) << "trial " << trial;
    EXPECT_GT(once, 0.0);
    for (VertexIndex v = 0; v < truth.size(); ++v)
      EXPECT_LT((t[v] - corrected[v]).norm(), 1e-9) << "trial " << trial << ", vertex " << v;
  }
}

}  // namespace
}  // namespace bdpgo::solver::detail
