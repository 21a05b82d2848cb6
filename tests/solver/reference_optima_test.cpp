// The central solver reaches the optima certified by SE-Sync (chordal cost) and the χ² optima of
// Ceres LM on the shared datasets. Skipped without ../shared/datasets.
#include <gtest/gtest.h>

#include <bdpgo/io/dataset.hpp>
#include <bdpgo/solver/central.hpp>

#include "testing/testing.hpp"

namespace bdpgo::solver {
namespace {

struct ReferenceOptimum {
  const char* dataset;
  CostType cost;
  double optimum;
};

class ReferenceOptimumTest : public ::testing::TestWithParam<ReferenceOptimum> {};

TEST_P(ReferenceOptimumTest, IsReachedFromTheChordalInitialization) {
  BDPGO_SKIP_WITHOUT_SHARED_DATASETS(dir);
  const ReferenceOptimum& reference = GetParam();
  AnyPoseGraph graph = testing::ValueOrDie(io::LoadDataset(dir / reference.dataset));
  CentralOptions options;
  options.cost = reference.cost;
  const Summary summary =
      testing::ValueOrDie(std::visit([&](auto& g) { return SolveCentral(&g, options); }, graph));
  EXPECT_EQ(summary.termination, TerminationType::kConverged) << summary.message;
  const double reached =
      reference.cost == CostType::kChi2 ? summary.final.chi2 : summary.final.chordal;
  EXPECT_NEAR(reached / reference.optimum, 1.0, 1e-4) << "reached " << reached;
}

INSTANTIATE_TEST_SUITE_P(
    SharedDatasets,
    ReferenceOptimumTest,
    ::testing::Values(ReferenceOptimum{"torus3D.g2o", CostType::kChordal, 24227.0456},
                      ReferenceOptimum{
                          "sphere_bignoise_vertex3.g2o", CostType::kChordal, 2961756.49},
                      ReferenceOptimum{"cubicle.g2o", CostType::kChordal, 717.12599},
                      ReferenceOptimum{"input_M3500_g2o.g2o", CostType::kChordal, 193.862259},
                      ReferenceOptimum{"input_INTEL_g2o.g2o", CostType::kChordal, 393.652541},
                      ReferenceOptimum{"input_M3500_g2o.g2o", CostType::kChi2, 137.912951},
                      ReferenceOptimum{"input_INTEL_g2o.g2o", CostType::kChi2, 215.830235},
                      ReferenceOptimum{"torus3D.g2o", CostType::kChi2, 24233.0187}),
    [](const ::testing::TestParamInfo<ReferenceOptimum>& param_info) {
      std::string name = param_info.param.dataset;
      name = name.substr(0, name.find('.')) + "_" + ToString(param_info.param.cost);
      return name;
    });

TEST(ReferenceOptimumTest, IntelFromTheFileValuesEndsWorseThanFromTheChordalInitialization) {
  BDPGO_SKIP_WITHOUT_SHARED_DATASETS(dir);
  const AnyPoseGraph graph = testing::ValueOrDie(io::LoadDataset(dir / "input_INTEL_g2o.g2o"));
  PoseGraph<2> from_file = std::get<PoseGraph<2>>(graph);
  PoseGraph<2> from_chordal = from_file;
  CentralOptions options;
  options.initialization = InitializationType::kFile;
  const Summary file = testing::ValueOrDie(SolveCentral(&from_file, options));
  options.initialization = InitializationType::kChordal;
  const Summary chordal = testing::ValueOrDie(SolveCentral(&from_chordal, options));
  EXPECT_EQ(file.initialization, "file");
  EXPECT_DOUBLE_EQ(file.initial.chi2, file.input.chi2);
  EXPECT_GT(file.final.chi2, 1.01 * chordal.final.chi2);
}

}  // namespace
}  // namespace bdpgo::solver
