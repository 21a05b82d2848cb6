// Synthetic pose-graph datasets with known ground truth.
//
// Every generator builds a true trajectory and a list of measured pairs, then:
//  - the ground-truth graph holds the true poses and noise-free measurements;
//  - the noisy graph holds measurements R̃ = R·Exp(n_R), t̃ = t + n_t with n ~ N(0, σ²) per axis,
//    the matching information diag(1/σ_t², 1/σ_R²), and initial values composed along the noisy
//    odometry (dead reckoning), as a robot would have them.
// Vertex ids are 0…n−1 in trajectory order; edges are listed in order of their later vertex, so
// the edge list is also the order in which a robot would make them.
#pragma once

#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include <bdpgo/core/pose_graph.hpp>
#include <bdpgo/core/status.hpp>

namespace bdpgo::io {

struct MeasurementNoise {
  double translation_stddev = 0.05;  // metres per axis, > 0
  double rotation_stddev = 0.01;     // radians per axis, > 0
  [[nodiscard]] Status Validate() const;
};

// The paper's Grid: a boustrophedon walk through every cell of a side³ lattice, with loop
// closures between lattice neighbours that are not consecutive on the walk. Poses have random
// orientations. The default keeps the fraction of loop closures that gives the paper's 22236
// edges on the 20³ lattice.
struct Grid3dOptions {
  int side = 20;                                     // ≥ 2
  double spacing = 1.0;                              // metres between lattice points, > 0
  double loop_closure_fraction = 14237.0 / 14801.0;  // share of candidate pairs kept, [0, 1]
  MeasurementNoise noise;
  std::uint64_t seed = 1;
  [[nodiscard]] Status Validate() const;
};

// A helix around the tube of a torus (like SE-Sync's torus3D: 5000 poses, about 9048 edges),
// with loop closures to the pose one turn earlier, across the seam between the last and the
// first ring too.
struct TorusOptions {
  int rings = 50;                         // turns around the tube, ≥ 2
  int poses_per_ring = 100;               // ≥ 3
  double major_radius = 10.0;             // > minor_radius
  double minor_radius = 3.0;              // > 0
  double loop_closure_fraction = 0.8098;  // share of the one-turn-back pairs kept, [0, 1]
  MeasurementNoise noise;
  std::uint64_t seed = 1;
  [[nodiscard]] Status Validate() const;
};

// A helix from pole to pole on a sphere (like sphere_bignoise_vertex3: 2200 poses, about 8647
// edges), each pose closing loops with 1 or 3 poses of the previous ring.
struct SphereOptions {
  int rings = 44;                  // ≥ 2
  int poses_per_ring = 50;         // ≥ 3
  double radius = 100.0;           // metres, > 0
  int loop_closures_per_pose = 3;  // 1 (same longitude) or 3 (and both neighbours)
  MeasurementNoise noise;
  std::uint64_t seed = 1;
  [[nodiscard]] Status Validate() const;
};

// A planar Manhattan world like M3500: unit steps along the streets of a square city, random
// turns at crossings, and a loop closure (with some probability) whenever the robot returns to a
// place it visited before.
struct ManhattanOptions {
  int poses = 3500;                        // ≥ 2
  int city_size = 30;                      // metres across, ≥ block
  int block = 5;                           // metres between crossings, ≥ 1
  double loop_closure_probability = 0.63;  // [0, 1]; the default gives about M3500's 5453 edges
  MeasurementNoise noise = {0.05, 0.01};
  std::uint64_t seed = 1;
  [[nodiscard]] Status Validate() const;
};

template <int D>
struct GeneratedDataset {
  PoseGraph<D> noisy;
  PoseGraph<D> ground_truth;
};

Result<GeneratedDataset<3>> GenerateGrid3d(const Grid3dOptions& options);
Result<GeneratedDataset<3>> GenerateTorus(const TorusOptions& options);
Result<GeneratedDataset<3>> GenerateSphere(const SphereOptions& options);
Result<GeneratedDataset<2>> GenerateManhattan(const ManhattanOptions& options);

enum class GeneratorType { kGrid3d, kTorus, kSphere, kManhattan2d };
const char* ToString(GeneratorType type);
bool FromString(std::string_view name, GeneratorType* type);
std::vector<std::string> GeneratorNames();

}  // namespace bdpgo::io
