#include <functional>
#include <memory>

#include <fmt/format.h>

#include <bdpgo/io/g2o.hpp>
#include <bdpgo/io/generators.hpp>

#include "cli_common.hpp"
#include "commands.hpp"
#include "graph_statistics.hpp"

namespace bdpgo::cli {
namespace {

// The options every generator shares; each generator's own options point into its struct.
struct GenerateOptions {
  std::string output;
  std::string ground_truth;  // default: beside the output, see GroundTruthPathFor
  CommonOptions common;
};

template <int D>
int WriteDataset(const std::string& type,
                 const GenerateOptions& options,
                 const io::GeneratedDataset<D>& data) {
  const std::filesystem::path truth_path = options.ground_truth.empty()
                                               ? GroundTruthPathFor(options.output)
                                               : std::filesystem::path(options.ground_truth);
  if (const Status s = io::WriteG2oFile(data.noisy, options.output); !s.ok()) return ReportError(s);
  if (const Status s = io::WriteG2oFile(data.ground_truth, truth_path); !s.ok())
    return ReportError(s);
  const GraphStatistics statistics = ComputeStatistics(AnyPoseGraph(data.noisy));
  if (options.common.json) {
    nlohmann::json document = ToJson(statistics);
    document["type"] = type;
    document["output"] = options.output;
    document["ground_truth"] = truth_path.string();
    PrintJson(document);
  } else {
    fmt::print("{}: generated\n", type);
    PrintStatistics(statistics);
    fmt::print("  wrote {} (noisy measurements, dead-reckoning initial values)\n", options.output);
    fmt::print("  wrote {} (ground truth)\n", truth_path.string());
  }
  return kExitOk;
}

// Registers one generator as a subcommand of `generate`, with the shared options and the noise
// and seed options of its own options struct.
template <typename Options, typename Generator>
CLI::App* AddGenerator(CLI::App* generate,
                       const char* type,
                       const char* description,
                       std::shared_ptr<Options> own,
                       Generator generator,
                       int* exit_code) {
  auto shared = std::make_shared<GenerateOptions>();
  CLI::App* command = generate->add_subcommand(type, description);
  command->add_option("-o,--output", shared->output, "The noisy graph, a g2o file")->required();
  command->add_option("--ground-truth",
                      shared->ground_truth,
                      "Where to write the ground truth (default: OUTPUT_gt.g2o)");
  AddSeedOption(command, &own->seed, "Seed of the random choices");
  command
      ->add_option("--translation-noise",
                   own->noise.translation_stddev,
                   "Std. dev. of translation noise [m]")
      ->capture_default_str();
  command
      ->add_option(
          "--rotation-noise", own->noise.rotation_stddev, "Std. dev. of rotation noise [rad]")
      ->capture_default_str();
  AddCommonOptions(command, &shared->common);
  command->callback([=] {
    auto data = generator(*own);
    *exit_code = data.ok() ? WriteDataset(type, *shared, *data) : ReportError(data.status());
  });
  return command;
}

}  // namespace

void AddGenerateCommand(CLI::App* app, int* exit_code) {
  CLI::App* generate = app->add_subcommand(
      "generate",
      "Make a synthetic dataset with ground truth\n"
      "  e.g. bdpgo generate grid3d --side 20 -o grid.g2o   (the paper's Grid)\n"
      "       bdpgo generate torus -o torus.g2o");
  generate->require_subcommand(1);

  auto grid = std::make_shared<io::Grid3dOptions>();
  CLI::App* c = AddGenerator(generate,
                             "grid3d",
                             "The paper's Grid: a walk through a side^3 lattice\n"
                             "  e.g. bdpgo generate grid3d --side 20 -o grid.g2o",
                             grid,
                             io::GenerateGrid3d,
                             exit_code);
  c->add_option("--side", grid->side, "Lattice points per axis")->capture_default_str();
  c->add_option("--spacing", grid->spacing, "Metres between lattice points")->capture_default_str();
  c->add_option(
       "--loop-fraction", grid->loop_closure_fraction, "Share of neighbour pairs closed as loops")
      ->capture_default_str();

  auto torus = std::make_shared<io::TorusOptions>();
  c = AddGenerator(generate,
                   "torus",
                   "A helix around a torus (like torus3D)\n"
                   "  e.g. bdpgo generate torus --rings 50 --poses-per-ring 100 -o torus.g2o",
                   torus,
                   io::GenerateTorus,
                   exit_code);
  c->add_option("--rings", torus->rings, "Turns around the tube")->capture_default_str();
  c->add_option("--poses-per-ring", torus->poses_per_ring, "Poses per turn")->capture_default_str();
  c->add_option("--major-radius", torus->major_radius, "Torus radius [m]")->capture_default_str();
  c->add_option("--minor-radius", torus->minor_radius, "Tube radius [m]")->capture_default_str();
  c->add_option("--loop-fraction",
                torus->loop_closure_fraction,
                "Share of one-turn-back pairs closed as loops")
      ->capture_default_str();

  auto sphere = std::make_shared<io::SphereOptions>();
  c = AddGenerator(generate,
                   "sphere",
                   "A pole-to-pole helix on a sphere (like sphere2500)\n"
                   "  e.g. bdpgo generate sphere --seed 3 -o sphere.g2o",
                   sphere,
                   io::GenerateSphere,
                   exit_code);
  c->add_option("--rings", sphere->rings, "Turns around the sphere")->capture_default_str();
  c->add_option("--poses-per-ring", sphere->poses_per_ring, "Poses per turn")
      ->capture_default_str();
  c->add_option("--radius", sphere->radius, "Sphere radius [m]")->capture_default_str();
  c->add_option("--loops-per-pose",
                sphere->loop_closures_per_pose,
                "Loop closures to the previous ring: 1 or 3")
      ->capture_default_str();

  auto manhattan = std::make_shared<io::ManhattanOptions>();
  c = AddGenerator(generate,
                   "manhattan2d",
                   "A planar Manhattan world (like M3500)\n"
                   "  e.g. bdpgo generate manhattan2d --poses 3500 -o city.g2o",
                   manhattan,
                   io::GenerateManhattan,
                   exit_code);
  c->add_option("--poses", manhattan->poses, "Poses on the trajectory")->capture_default_str();
  c->add_option("--city-size", manhattan->city_size, "Metres across the city")
      ->capture_default_str();
  c->add_option("--block", manhattan->block, "Metres between crossings")->capture_default_str();
  c->add_option("--loop-probability",
                manhattan->loop_closure_probability,
                "Chance of a loop closure at a revisit")
      ->capture_default_str();
}

}  // namespace bdpgo::cli
