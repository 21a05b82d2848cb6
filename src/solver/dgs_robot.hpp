// Private to solver: the local steps of one robot in DGS (solvers.md §2). The runner (dgs.cpp)
// owns the shared copies every robot reads and decides when a robot's new values are published.
//
// Stage 1 unknowns are the relaxed rotations, stored transposed (X_v = R_vᵀ, D×D), so that the
// D columns are D right-hand sides of one matrix. Stage 2 unknowns are the increments
// δ_v = [δt; δθ] of ChordalResidual's perturbation at a fixed linearization point. Anchor
// vertices (the gauge) are never unknowns. A separator is active when its other robot has
// updated in the stage (flagged initialization) or always; the factorization of the local matrix
// is kept while the set of active separators stays the same, so a stage factors at most twice.
//
// The unit of work is a block: one connected component of a robot's part, or the whole part (see
// DgsOptions::robot_blocks). Block ids index `block_of` and the `updated` flags.
#pragma once

#include <memory>
#include <optional>
#include <span>
#include <vector>

#include <bdpgo/core/costs.hpp>
#include <bdpgo/core/pose_graph.hpp>
#include <bdpgo/solver/robot_problem.hpp>

#include "solver/block_sparse_matrix.hpp"
#include "solver/local_cholesky.hpp"
#include "solver/sparse_blocks.hpp"

namespace bdpgo::solver::detail {

template <int D>
using RotationBlock = Eigen::Matrix<double, D, D>;

// Where every vertex of the graph sits among the blocks: its block, and its position in that
// block's `own` list.
struct BlockIndex {
  std::vector<std::uint32_t> block_of;
  std::vector<std::uint32_t> position;
};
BlockIndex IndexBlocks(std::size_t num_vertices, std::span<const RobotProblem> blocks);

template <int D>
class DgsRobot {
 public:
  // `problem` is block `block` of robot problem.robot; `index` locates every vertex (IndexBlocks
  // over all blocks). `graph`, `problem`, `index` and `anchors` must outlive the robot.
  DgsRobot(const PoseGraph<D>& graph,
           const RobotProblem& problem,
           std::uint32_t block,
           const BlockIndex& index,
           const std::vector<bool>& anchors,
           ChordalWeighting weighting);

  [[nodiscard]] RobotId robot() const { return problem_.robot; }
  // Σ c_j² of the factor with one entry per pose block, in the order the block chose.
  [[nodiscard]] double block_factor_flops() const { return block_factor_flops_; }
  // The factorizations of its local matrix so far, over all stages.
  [[nodiscard]] int factorizations() const { return factorizations_; }
  [[nodiscard]] std::uint32_t block() const { return block_; }
  [[nodiscard]] bool HasUnknowns() const { return num_unknowns_ > 0; }
  // Borrowed poses behind the active separators: what one step reads from the other robots.
  [[nodiscard]] std::size_t ActiveBorrowed(const std::vector<bool>& updated) const;

  // Whether the local system is solvable with these blocks updated: with flagged
  // initialization a block that borders only blocks yet to update is tied to nothing. Valid once
  // a stage has begun.
  [[nodiscard]] bool CanStep(const std::vector<bool>& updated) const {
    std::vector<bool> active;
    FillActiveMask(updated, &active);
    return CheckAnchored(active).ok();
  }

  // --- Stage 1 ---
  // Starts from the rotations of `poses` (own entries).
  void BeginRotationStage(std::span<const Pose<D>> poses);
  // One exact solve with the neighbours' copies in `shared`; returns ‖X_new − X_old‖_F after the
  // relaxation x ← (1 − γ)·x + γ·x_new, or the reason the local system is singular.
  Result<double> RotationStep(const std::vector<bool>& updated,
                              std::span<const RotationBlock<D>> shared,
                              double relaxation);
  void PublishRotations(std::span<RotationBlock<D>> shared) const;
  // Takes the own estimates from `shared`, where the coarse correction moved them.
  void ReadRotations(std::span<const RotationBlock<D>> shared);
  // Writes the nearest rotations of the own relaxed estimates into `poses` (translations kept).
  void ProjectRotations(std::span<Pose<D>> poses) const;

  // --- The translation stage (DgsOptions::translation_stage) ---
  // Unknowns t_v at the rotations of `poses` (the whole graph's), from its translations; the
  // residual is t_j − t_i − R_i t̃. The matrix is a scalar Laplacian, the D coordinates its
  // right-hand sides.
  void BeginTranslationStage(std::span<const Pose<D>> poses);
  Result<double> TranslationStep(const std::vector<bool>& updated,
                                 std::span<const Vector<D>> shared,
                                 double relaxation);
  void PublishTranslations(std::span<Vector<D>> shared) const;
  // Takes the own translations from `shared`, where the coarse correction moved them.
  void ReadTranslations(std::span<const Vector<D>> shared);
  // Writes the own translations into `poses` (rotations kept).
  void WriteTranslations(std::span<Pose<D>> poses) const;

  // --- Stage 2 ---
  // Linearizes every own edge at `linearization`, the poses of the whole graph.
  void BeginPoseStage(std::span<const Pose<D>> linearization);
  Result<double> PoseStep(const std::vector<bool>& updated,
                          std::span<const Tangent<D>> shared,
                          double relaxation);
  void PublishIncrements(std::span<Tangent<D>> shared) const;
  // Takes the own increments from `shared`, where the coarse correction moved them.
  void ReadIncrements(std::span<const Tangent<D>> shared);
  // The own poses of `linearization` moved by their increments, written into `poses`.
  void Retract(std::span<const Pose<D>> linearization, std::span<Pose<D>> poses) const;

 private:
  // A stage's block, at most kTangentDim × kTangentDim, stored in place: a stage begins with new
  // terms for every separator, and heap blocks cost three allocations per separator and stage.
  using StageBlock =
      Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, 0, kTangentDim<D>, kTangentDim<D>>;
  using StageVector = Eigen::Matrix<double, Eigen::Dynamic, 1, 0, kTangentDim<D>, 1>;
  // A separator's coupling to its borrowed pose: rhs[slot] += coupling · copy(borrowed)
  // (stage 1), += (constant + coupling · t(borrowed))ᵀ (the translation stage), or
  // −= constant + coupling · δ(borrowed) (stage 2).
  struct Coupling {
    EdgeIndex edge = 0;
    VertexIndex own = kInvalidVertex;
    VertexIndex borrowed = kInvalidVertex;
    std::uint32_t neighbour = 0;  // block of `borrowed`
    std::size_t position = 0;     // of `own` in problem_.own
    int slot = -1;                // of `own`; −1 for an anchor: the separator changes nothing
    StageBlock diagonal;          // its term of the local matrix, at `slot` (when active)
    StageBlock coupling;
    StageVector constant;  // the translation stage and stage 2
  };

  // Which separators are active: those whose neighbour has updated.
  void FillActiveMask(const std::vector<bool>& updated, std::vector<bool>* active) const;
  // OK, or which own poses no anchor or active separator ties down.
  [[nodiscard]] Status CheckAnchored(const std::vector<bool>& active) const;
  // Starts a stage's matrices, zero, on pattern_ with blocks of `block` rows per unknown pose.
  void ResetMatrices(int block);
  // Factors the local matrix for the active set, unless the current factorization is for that
  // set already.
  Status Factor(const std::vector<bool>& active);
  // One step of either stage: factors for the active set, adds contribution(c) (a block of
  // `Rows` rows) to the right-hand side for every active separator c, solves and relaxes.
  template <int Rows, typename Contribution>
  Result<double> Step(const std::vector<bool>& updated,
                      double relaxation,
                      Contribution contribution);
  // Solves for the right-hand side, relaxes, returns the change (see RotationStep).
  double SolveAndRelax(const Eigen::MatrixXd& rhs, double relaxation);
  // Writes the own unknowns (blocks of `Rows` rows) into the shared copies.
  template <int Rows, typename Block>
  void Publish(std::span<Block> shared) const;
  // Reads the own unknowns back from the shared copies.
  template <int Rows, typename Block>
  void Read(std::span<const Block> shared);
  // The edge's terms of the normal equations at the linearization point, with its weights.
  ChordalNormalTerms<D> Linearize(const Edge<D>& edge,
                                  std::span<const Pose<D>> linearization) const;
  // The own positions of each internal edge's ends, and the components they make.
  void FindInternalComponents();
  // Numbers the free own poses (slot_) in a fill-reducing elimination order.
  void NumberUnknownsInEliminationOrder();
  // The position of an own vertex in problem_.own.
  [[nodiscard]] std::size_t Position(VertexIndex v) const { return index_.position[v]; }

  const PoseGraph<D>& graph_;
  const RobotProblem& problem_;
  std::uint32_t block_;
  const BlockIndex& index_;
  const std::vector<bool>& anchors_;
  ChordalWeighting weighting_;
  std::vector<std::pair<std::size_t, std::size_t>> internal_ends_;  // by problem_.internal
  std::vector<std::size_t> component_of_;  // by own position: its component by internal edges
  std::vector<bool> component_anchored_;   // by component: holds an anchor
  std::vector<int> slot_;                  // by own position; −1 for anchors
  int num_unknowns_ = 0;
  // The block pattern of every stage's local matrix: the internal edges between unknowns.
  std::shared_ptr<const BlockPattern> pattern_;
  double block_factor_flops_ = 0.0;  // of the factor with one entry per pose block
  int factorizations_ = 0;

  // The current stage.
  // H of the internal edges, and the local matrix factored: H plus the active separators' terms.
  std::optional<BlockSparseMatrix> internal_matrix_;
  std::optional<BlockSparseMatrix> local_matrix_;
  Eigen::MatrixXd internal_rhs_;  // from the internal edges to anchors
  std::vector<Coupling> couplings_;
  std::unique_ptr<LocalCholesky> factorization_;
  std::vector<bool> factored_mask_;
  // stage 1: D·m × D; the translation stage: m × D (row v is t_vᵀ); stage 2: kTangentDim·m × 1
  Eigen::MatrixXd x_;
  // A sweep's right-hand side, active separators and solution, kept for their storage: a sweep
  // of a small part is a few microseconds, and allocating these took a tenth of it.
  Eigen::MatrixXd rhs_;
  std::vector<bool> active_;
  Eigen::MatrixXd step_;
};

}  // namespace bdpgo::solver::detail
