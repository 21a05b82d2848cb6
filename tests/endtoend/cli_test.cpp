// The bdpgo program as a user runs it: arguments in, exit code, stdout and stderr out.
#include <algorithm>
#include <cstdlib>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <sys/wait.h>
#include <tuple>
#include <vector>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <bdpgo/io/g2o.hpp>

#include "testing/testing.hpp"

namespace bdpgo {
namespace {

using testing::TestDataPath;

struct CliRun {
  int exit_code = -1;
  std::string out;
  std::string err;
};

std::string ReadAll(const std::filesystem::path& path) {
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

std::size_t Occurrences(const std::string& text, const std::string& needle) {
  std::size_t count = 0;
  for (std::size_t at = text.find(needle); at != std::string::npos; at = text.find(needle, at + 1))
    ++count;
  return count;
}

void ExpectKeys(const nlohmann::json& document, std::initializer_list<const char*> keys) {
  for (const char* key : keys) EXPECT_TRUE(document.contains(key)) << key;
}

class CliTest : public ::testing::Test {
 protected:
  void SetUp() override {
    const char* binary = std::getenv("BDPGO_BINARY");
    ASSERT_NE(binary, nullptr) << "BDPGO_BINARY is set by ctest";
    binary_ = binary;
    dir_ = std::filesystem::temp_directory_path() /
           ("bdpgo_cli_" +
            std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()));
    std::filesystem::create_directories(dir_);
  }
  void TearDown() override { std::filesystem::remove_all(dir_); }

  CliRun Run(const std::string& arguments) {
    const std::string command = binary_ + " " + arguments + " > " + (dir_ / "out").string() +
                                " 2> " + (dir_ / "err").string();
    const int status = std::system(command.c_str());
    CliRun run;
    run.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
    run.out = ReadAll(dir_ / "out");
    run.err = ReadAll(dir_ / "err");
    return run;
  }

  std::string binary_;
  std::filesystem::path dir_;
};

TEST_F(CliTest, InfoPrintsJsonCounts) {
  const CliRun run = Run("info --json " + TestDataPath("small_2d.g2o").string());
  ASSERT_EQ(run.exit_code, 0) << run.err;
  const auto json = nlohmann::json::parse(run.out);
  EXPECT_EQ(json["dimension"], 2);
  EXPECT_EQ(json["vertices"], 4);
  EXPECT_EQ(json["edges"], 5);
  EXPECT_EQ(json["components"], 1);
  EXPECT_EQ(json["odometry_edges"], 3);
  EXPECT_EQ(json["loop_closure_edges"], 2);
}

TEST_F(CliTest, InfoOnAMultiRobotFolderCountsRobots) {
  const CliRun run = Run("info --json " + TestDataPath("multi_robot/two_robots").string());
  ASSERT_EQ(run.exit_code, 0) << run.err;
  const auto json = nlohmann::json::parse(run.out);
  EXPECT_EQ(json["robots"], 2);
  EXPECT_EQ(json["edges"], 3);
  EXPECT_NE(run.err.find("merged 1 separator"), std::string::npos);
}

TEST_F(CliTest, BadInputExitsWithTwoAndNamesFileAndLine) {
  const std::string file = TestDataPath("bad/duplicate_vertex.g2o").string();
  const CliRun run = Run("info " + file);
  EXPECT_EQ(run.exit_code, 2);
  EXPECT_NE(run.err.find(file + ":3: duplicate vertex id 1"), std::string::npos) << run.err;
  EXPECT_TRUE(run.out.empty());
}

TEST_F(CliTest, MissingFileAndBadOptionsExitWithTwo) {
  EXPECT_EQ(Run("info /no/such/file.g2o").exit_code, 2);
  EXPECT_EQ(Run("solve " + TestDataPath("small_2d.g2o").string() + " --cost nonsense").exit_code,
            2);
  EXPECT_EQ(Run("solve " + TestDataPath("small_2d.g2o").string() + " --max-iterations 0").exit_code,
            2);
  EXPECT_EQ(Run("frobnicate").exit_code, 2);
  EXPECT_EQ(Run("--help").exit_code, 0);
  // A negative seed is refused, not wrapped round to 2^64 − 1.
  const CliRun seed = Run("generate torus --seed -1 -o " + (dir_ / "torus.g2o").string());
  EXPECT_EQ(seed.exit_code, 2);
  EXPECT_NE(seed.err.find("--seed: must be at least 0, not -1"), std::string::npos) << seed.err;
}

TEST_F(CliTest, PartitionerOptionsOutOfRangeNameTheirFlags) {
  const std::string file = TestDataPath("small_2d.g2o").string();
  const std::vector<std::pair<std::string, std::string>> refused = {
      {"--interval 0", "--interval: must be at least 1, not 0"},
      {"--growth-trigger 11", "--growth-trigger: must be in [0, 10], not 11"},
      {"--fennel-nu 0.5", "--fennel-nu: must be at least 1, not 0.5"},
      {"--fennel-nu inf", "--fennel-nu: must be at least 1, not inf"},
      {"--fennel-max-imbalance 0.5",
       "--fennel-max-imbalance: must be 0 (off) or at least 1, not 0.5"},
      {"--fennel-max-work -1", "--fennel-max-work: must be 0 (off) or at least 1, not -1"},
      {"--work-tolerance 2", "--work-tolerance: must be in [0, 1], not 2"},
      {"--factor-tolerance nan", "--factor-tolerance: must be in [0, 1], not nan"},
      {"--migration-cost 0", "--migration-cost: must be at least 0.01, not 0"},
      {"--tolerance -0.1", "--tolerance: must be in [0, 1], not -0.1"},
      {"--robots 0", "--robots: must be in [1, 256], not 0"},
  };
  for (const auto& [option, says] : refused) {
    for (const std::string command : {"partition ", "solve "}) {
      const CliRun run = Run(command + file + " " + option);
      EXPECT_EQ(run.exit_code, 2) << command << option;
      EXPECT_NE(run.err.find(says), std::string::npos) << command << option << ": " << run.err;
    }
  }
  // The ends of the ranges are taken.
  EXPECT_EQ(Run("partition " + file +
                " --robots 1 --growth-trigger 0 --fennel-max-imbalance 0 --tolerance 1")
                .exit_code,
            0);
}

TEST_F(CliTest, WarningsGoToStderrAndTheGraphIsStillRead) {
  const CliRun run = Run("info " + TestDataPath("unknown_tags.g2o").string());
  EXPECT_EQ(run.exit_code, 0);
  EXPECT_NE(run.err.find("warning:"), std::string::npos);
  EXPECT_NE(run.err.find("skipped 3 record(s)"), std::string::npos);
}

TEST_F(CliTest, StrictRejectsWhatIsOtherwiseRepaired) {
  const std::string file = TestDataPath("bad/indefinite_information.g2o").string();
  EXPECT_EQ(Run("info " + file).exit_code, 0);
  EXPECT_EQ(Run("info --strict " + file).exit_code, 2);
}

// The id of the first keyframe of a scenario file's stream.
KeyframeId FirstKeyframe(const std::string& scenario_text) {
  std::istringstream lines(scenario_text);
  std::string tag;
  double time = 0.0;
  std::uint64_t id = 0;
  for (std::string line; std::getline(lines, line);) {
    std::istringstream fields(line);
    if (fields >> tag && tag == "SCENARIO_KEYFRAME" && fields >> time >> id)
      return KeyframeId::FromRaw(id);
  }
  ADD_FAILURE() << "no SCENARIO_KEYFRAME record";
  return {};
}

TEST_F(CliTest, SolveOfAScenarioIsTheSwarmsGraphWrittenInTheFilesOrder) {
  const std::string graph = (dir_ / "city.g2o").string();
  const std::string scenario = (dir_ / "city.scen").string();
  const std::string solved = (dir_ / "solved.g2o").string();
  ASSERT_EQ(Run("generate manhattan2d --poses 600 -o " + graph).exit_code, 0);
  ASSERT_EQ(Run("scenario " + graph + " --robots 4 -o " + scenario).exit_code, 0);
  const CliRun dgs =
      Run("solve " + scenario + " --solver dgs --robots 4 --no-reference --json -o " + solved);
  ASSERT_EQ(dgs.exit_code, 0) << dgs.err;
  Result<AnyPoseGraph> input = io::ReadG2oFile(scenario);
  Result<AnyPoseGraph> output = io::ReadG2oFile(solved);
  ASSERT_TRUE(input.ok() && output.ok());
  const auto& before = std::get<PoseGraph<2>>(*input);
  const auto& after = std::get<PoseGraph<2>>(*output);
  // DGS solves the graph as the swarm holds it, in arrival order, whose first vertex (the
  // stream's first keyframe, not the file's) is the gauge the partitioner predicted with: it
  // keeps its initial pose.
  const std::optional<VertexIndex> first = before.FindVertex(FirstKeyframe(ReadAll(scenario)));
  ASSERT_TRUE(first.has_value());
  ASSERT_NE(*first, 0u) << "the stream starts elsewhere than the file";
  EXPECT_LT(
      (after.vertex(*first).pose.translation() - before.vertex(*first).pose.translation()).norm(),
      1e-9);
  EXPECT_GT((after.vertex(0).pose.translation() - before.vertex(0).pose.translation()).norm(),
            1e-6);
  // The solved poses are written back at their own vertices, in the file's order: the written
  // graph's cost is DGS's final one.
  ASSERT_EQ(after.num_vertices(), before.num_vertices());
  for (VertexIndex v = 0; v < before.num_vertices(); ++v)
    ASSERT_EQ(after.vertex(v).id, before.vertex(v).id) << v;
  const CliRun again = Run("solve " + solved + " --init file --json");
  ASSERT_EQ(again.exit_code, 0) << again.err;
  const double written = nlohmann::json::parse(again.out)["input_cost_chi2"].get<double>();
  const double final_cost = nlohmann::json::parse(dgs.out)["final_cost_chi2"].get<double>();
  EXPECT_NEAR(written, final_cost, 1e-6 * final_cost);
}

TEST_F(CliTest, GenerateThenSolveWithGroundTruth) {
  const std::string noisy = (dir_ / "grid.g2o").string();
  const CliRun generated = Run("generate grid3d --side 4 --seed 3 --json -o " + noisy);
  ASSERT_EQ(generated.exit_code, 0) << generated.err;
  const auto gen = nlohmann::json::parse(generated.out);
  EXPECT_EQ(gen["vertices"], 64);
  EXPECT_EQ(gen["ground_truth"], (dir_ / "grid_gt.g2o").string());
  ASSERT_TRUE(std::filesystem::exists(dir_ / "grid_gt.g2o"));

  const std::string optimized = (dir_ / "optimized.g2o").string();
  const CliRun solved = Run("solve " + noisy + " --json --ground-truth " +
                            (dir_ / "grid_gt.g2o").string() + " -o " + optimized);
  ASSERT_EQ(solved.exit_code, 0) << solved.err;
  const auto json = nlohmann::json::parse(solved.out);
  ExpectKeys(json,
             {"final_cost_chi2",
              "final_cost_chordal",
              "initial_cost_chi2",
              "initial_cost_chordal",
              "iterations",
              "time_s",
              "termination",
              "initialization"});
  EXPECT_EQ(json["termination"], "converged");
  EXPECT_EQ(json["initialization"], "chordal");
  EXPECT_LT(json["final_cost_chi2"].get<double>(), json["initial_cost_chi2"].get<double>());
  EXPECT_LT(json["final_ate_translation_m"].get<double>(),
            json["input_ate_translation_m"].get<double>());

  // The written graph holds the optimized poses: solving it again from its own values barely moves.
  const CliRun again = Run("solve " + optimized + " --init file --json");
  ASSERT_EQ(again.exit_code, 0) << again.err;
  const auto again_json = nlohmann::json::parse(again.out);
  EXPECT_NEAR(again_json["input_cost_chi2"].get<double>(),
              json["final_cost_chi2"].get<double>(),
              1e-6 * json["final_cost_chi2"].get<double>());
}

TEST_F(CliTest, GeneratedGraphsAreReproducibleFromTheSeed) {
  const std::string a = (dir_ / "a.g2o").string();
  const std::string b = (dir_ / "b.g2o").string();
  ASSERT_EQ(Run("generate torus --rings 5 --poses-per-ring 10 --seed 9 -o " + a).exit_code, 0);
  ASSERT_EQ(Run("generate torus --rings 5 --poses-per-ring 10 --seed 9 -o " + b).exit_code, 0);
  EXPECT_EQ(ReadAll(a), ReadAll(b));
  ASSERT_EQ(Run("generate torus --rings 5 --poses-per-ring 10 --seed 10 -o " + b).exit_code, 0);
  EXPECT_NE(ReadAll(a), ReadAll(b));
}

TEST_F(CliTest, EveryGeneratorRuns) {
  for (const char* type : {"grid3d --side 3",
                           "torus --rings 3 --poses-per-ring 8",
                           "sphere --rings 3 --poses-per-ring 8",
                           "manhattan2d --poses 100"}) {
    const CliRun run = Run(std::string("generate ") + type + " -o " + (dir_ / "g.g2o").string());
    EXPECT_EQ(run.exit_code, 0) << type << ": " << run.err;
  }
  EXPECT_EQ(Run("generate grid3d --side 1 -o " + (dir_ / "g.g2o").string()).exit_code, 2);
}

TEST_F(CliTest, SolveChordalOnASmallPlanarGraph) {
  const CliRun run =
      Run("solve " + TestDataPath("small_2d.g2o").string() + " --cost chordal --json");
  ASSERT_EQ(run.exit_code, 0) << run.err;
  const auto json = nlohmann::json::parse(run.out);
  EXPECT_EQ(json["cost"], "chordal");
  EXPECT_LE(json["final_cost_chordal"].get<double>(), json["initial_cost_chordal"].get<double>());
}

TEST_F(CliTest, DemoRunsOnASmallGrid) {
  const CliRun run = Run("demo --side 5 --json");
  ASSERT_EQ(run.exit_code, 0) << run.err;
  const auto json = nlohmann::json::parse(run.out);
  EXPECT_EQ(json["dataset"]["vertices"], 125);
  EXPECT_EQ(json["termination"], "converged");
  EXPECT_LT(json["final_ate_translation_m"].get<double>(),
            json["input_ate_translation_m"].get<double>());
  // The swarm part: Baseline and BDPGO's partition, each solved by DGS.
  ASSERT_EQ(json["swarm"].size(), 2u);
  EXPECT_EQ(json["swarm"][0]["partition"], "baseline");
  EXPECT_EQ(json["swarm"][1]["partition"], "proposed");
  EXPECT_LT(json["swarm"][1]["imbalance"].get<double>(),
            json["swarm"][0]["imbalance"].get<double>());
  EXPECT_GE(json["swarm"][1]["chordal_gap"].get<double>(), -1e-6);
}

TEST_F(CliTest, BenchCentralWritesTheSameRowsAsMarkdownCsvAndJson) {
  // A data folder without the paper's files: only the generated Grid is measured.
  const std::string common = "bench central --repeat 1 --grid-side 4 --data-dir " + dir_.string();
  const CliRun json_run = Run(common + " --json --csv " + (dir_ / "central.csv").string());
  ASSERT_EQ(json_run.exit_code, 0) << json_run.err;
  const auto json = nlohmann::json::parse(json_run.out);
  ASSERT_EQ(json["rows"].size(), 2u);  // chi2 and chordal
  EXPECT_EQ(json["rows"][0]["dataset"], "Grid");
  EXPECT_EQ(json["rows"][0]["poses"], 64);
  EXPECT_EQ(json["rows"][1]["cost"], "chordal");
  EXPECT_EQ(json["rows"][0]["termination"], "converged");
  EXPECT_NE(json_run.err.find("Torus skipped"), std::string::npos);
  const std::string csv = ReadAll(dir_ / "central.csv");
  EXPECT_EQ(csv.substr(0, csv.find('\n')),
            "dataset,poses,edges,cost,lm_time_s,init_time_s,iterations,termination,final_chi2,"
            "final_chordal");
  EXPECT_EQ(std::count(csv.begin(), csv.end(), '\n'), 3);
  const CliRun markdown = Run(common);
  ASSERT_EQ(markdown.exit_code, 0) << markdown.err;
  EXPECT_NE(markdown.out.find("| Grid | 64 |"), std::string::npos) << markdown.out;
  EXPECT_NE(markdown.out.find("Machine: "), std::string::npos);
  EXPECT_EQ(Run(common + " --repeat 0").exit_code, 2);
}

TEST_F(CliTest, PartitionReportsTheTableIMetrics) {
  const std::string graph = (dir_ / "city.g2o").string();
  ASSERT_EQ(Run("generate manhattan2d --poses 800 -o " + graph).exit_code, 0);
  const CliRun baseline = Run("partition " + graph + " --method baseline --json");
  const CliRun proposed = Run("partition " + graph + " --method proposed --json");
  ASSERT_EQ(baseline.exit_code, 0) << baseline.err;
  ASSERT_EQ(proposed.exit_code, 0) << proposed.err;
  const auto b = nlohmann::json::parse(baseline.out);
  const auto p = nlohmann::json::parse(proposed.out);
  ExpectKeys(p,
             {"imbalance",
              "cut",
              "volume",
              "overhead_ms_per_keyframe",
              "metis_full_ms",
              "additional_edges",
              "keyframes"});
  EXPECT_EQ(p["keyframes"], 800);
  EXPECT_GT(b["imbalance"].get<double>(), 5.0);
  EXPECT_LT(p["imbalance"].get<double>(), b["imbalance"].get<double>());
  EXPECT_EQ(p["backend"], "ura-pick");
  // The paper's rule repartitions every 100 keyframes only; bdpgo's rule more often, and more
  // evenly balanced.
  const CliRun paper_run = Run("partition " + graph + " --paper-rule --json");
  ASSERT_EQ(paper_run.exit_code, 0) << paper_run.err;
  const auto paper = nlohmann::json::parse(paper_run.out);
  EXPECT_EQ(paper["repartitions"], 8);
  EXPECT_EQ(paper["backend"], "scotch");
  EXPECT_GT(p["repartitions"].get<int>(), 16);
  EXPECT_LT(p["imbalance"].get<double>(), paper["imbalance"].get<double>());
  EXPECT_EQ(Run("partition " + graph + " --paper-rule --interval 10").exit_code, 2);
  // Balancing the solvers' work as well evens the parts' work at the end.
  const CliRun work_run =
      Run("partition " + graph + " --fennel-max-work 1.05 --work-tolerance 0.02 --json");
  ASSERT_EQ(work_run.exit_code, 0) << work_run.err;
  const auto work = nlohmann::json::parse(work_run.out);
  EXPECT_LT(work["final_work_imbalance"].get<double>(), p["final_work_imbalance"].get<double>());
  const CliRun bad_work = Run("partition " + graph + " --work-tolerance 2");
  EXPECT_EQ(bad_work.exit_code, 2);
  EXPECT_NE(bad_work.err.find("--work-tolerance: must be in [0, 1], not 2"), std::string::npos)
      << bad_work.err;
  // Parts sized by their work: the work evens out, the pose counts spread.
  const CliRun sized_run = Run("partition " + graph + " --balance work --json");
  ASSERT_EQ(sized_run.exit_code, 0) << sized_run.err;
  const auto sized = nlohmann::json::parse(sized_run.out);
  EXPECT_LT(sized["final_work_imbalance"].get<double>(), p["final_work_imbalance"].get<double>());
  EXPECT_GT(sized["final_imbalance"].get<double>(), p["final_imbalance"].get<double>());
  EXPECT_EQ(Run("partition " + graph + " --balance edges").exit_code, 2);
  const CliRun twice = Run("partition " + graph + " --balance work --work-tolerance 0.02");
  EXPECT_EQ(twice.exit_code, 2);
  EXPECT_NE(twice.err.find("part_size work"), std::string::npos) << twice.err;
  // The trace: a header and one line per keyframe, whose mean imbalance is the reported one.
  const std::string trace = (dir_ / "trace.csv").string();
  ASSERT_EQ(Run("partition " + graph + " --trace " + trace).exit_code, 0);
  std::istringstream lines(ReadAll(trace));
  std::string line;
  std::getline(lines, line);
  EXPECT_EQ(line, "keyframes,repartitions,imbalance,cut,volume,largest_part,smallest_part");
  double imbalance_sum = 0.0;
  int steps = 0;
  while (std::getline(lines, line)) {
    std::vector<std::string> cells;
    std::istringstream row(line);
    for (std::string cell; std::getline(row, cell, ',');) cells.push_back(cell);
    ASSERT_EQ(cells.size(), 7u) << line;
    EXPECT_EQ(std::stoi(cells[0]), ++steps);
    imbalance_sum += std::stod(cells[2]);
  }
  EXPECT_EQ(steps, 800);
  EXPECT_NEAR(imbalance_sum / steps, p["imbalance"].get<double>(), 1e-9);
  const CliRun unwritable =
      Run("partition " + graph + " --trace " + (dir_ / "no" / "t.csv").string());
  EXPECT_EQ(unwritable.exit_code, 2);
  EXPECT_NE(unwritable.err.find("cannot open"), std::string::npos) << unwritable.err;
  EXPECT_EQ(Run("partition " + graph + " --method magic").exit_code, 2);
  EXPECT_EQ(Run("partition " + graph + " --robots 0").exit_code, 2);
}

// A scenario whose graph has fallen apart into single poses (its edges cut off after the first
// 20) is partitioned as any other. Scotch's refinement leaks on such graphs; the ASan build passes
// over that leak of the library (cmake/lsan_suppressions.cpp) and would fail here without it.
TEST_F(CliTest, PartitionsAGraphThatHasFallenApart) {
  const std::string graph = (dir_ / "city.g2o").string();
  const std::string scenario = (dir_ / "city.scenario").string();
  ASSERT_EQ(Run("generate manhattan2d --poses 150 -o " + graph).exit_code, 0);
  ASSERT_EQ(Run("scenario " + graph + " --robots 4 -o " + scenario).exit_code, 0);
  std::istringstream lines(ReadAll(scenario));
  std::ofstream cut(scenario);
  int edges = 0;
  for (std::string line; std::getline(lines, line);) {
    if (line.rfind("EDGE", 0) == 0 && ++edges > 20) continue;
    cut << line << "\n";
  }
  cut.close();
  const CliRun run = Run("partition " + scenario + " --robots 4 --method proposed --json");
  ASSERT_EQ(run.exit_code, 0) << run.err;
  const auto p = nlohmann::json::parse(run.out);
  EXPECT_EQ(p["keyframes"], 150);
  EXPECT_LT(p["final_cut"].get<double>(), 0.1);  // 20 edges among 150 poses
}

TEST_F(CliTest, BenchPartitionPrintsTableIBesideThePaper) {
  const CliRun run = Run("bench partition --grid-side 6 --seeds 2 --json --csv " +
                         (dir_ / "t1.csv").string() + " --data-dir " + dir_.string());
  ASSERT_EQ(run.exit_code, 0) << run.err;
  const auto json = nlohmann::json::parse(run.out);
  ASSERT_EQ(json["rows"].size(), 4u);  // the Grid with four methods
  EXPECT_EQ(json["rows"][0]["method"], "baseline");
  EXPECT_EQ(json["rows"][2]["method"], "proposed");
  EXPECT_DOUBLE_EQ(json["rows"][2]["paper_imbalance"].get<double>(), 1.21);
  EXPECT_EQ(json["rows"][3]["paper_imbalance"], "-");  // the paper has no METIS row
  EXPECT_LT(json["rows"][2]["imbalance"].get<double>(), json["rows"][0]["imbalance"].get<double>());
  const std::string csv = ReadAll(dir_ / "t1.csv");
  EXPECT_EQ(std::count(csv.begin(), csv.end(), '\n'), 5);
  EXPECT_EQ(json["seeds"], nlohmann::json::array({1, 2}));
  EXPECT_GE(json["rows"][2]["worst_imbalance"].get<double>(),
            json["rows"][2]["imbalance"].get<double>());
  EXPECT_NE(run.err.find("[8/8] Grid metis seed 2"), std::string::npos) << run.err;
  EXPECT_EQ(json["length_ratio"], 40.0);
  // Paths of one length: Baseline's parts, the robots' own keyframes, grow evenly.
  const CliRun even =
      Run("bench partition --grid-side 6 --seeds 2 --json --length-ratio 1 --data-dir " +
          dir_.string());
  ASSERT_EQ(even.exit_code, 0) << even.err;
  const auto e = nlohmann::json::parse(even.out);
  EXPECT_EQ(e["length_ratio"], 1.0);
  EXPECT_LT(e["rows"][0]["imbalance"].get<double>(), json["rows"][0]["imbalance"].get<double>());
  EXPECT_EQ(Run("bench partition --seeds 0 --data-dir " + dir_.string()).exit_code, 2);
}

// The largest entry of a JSON array of counts over its smallest.
double Spread(const nlohmann::json& counts) {
  const std::vector<double> values = counts.get<std::vector<double>>();
  return *std::max_element(values.begin(), values.end()) /
         *std::min_element(values.begin(), values.end());
}

TEST_F(CliTest, SolveDistributesOverTheSwarmsPartition) {
  const std::string graph = (dir_ / "city.g2o").string();
  ASSERT_EQ(Run("generate manhattan2d --poses 600 -o " + graph).exit_code, 0);
  const std::string trace = (dir_ / "steps.csv").string();
  const CliRun dgs = Run("solve " + graph +
                         " --solver dgs --partition proposed --robots 4 --json --trace " + trace);
  ASSERT_EQ(dgs.exit_code, 0) << dgs.err;
  const auto d = nlohmann::json::parse(dgs.out);
  ExpectKeys(d,
             {"time_ms",
              "utilization",
              "iterations",
              "initial_cost",
              "final_cost",
              "final_cost_chordal",
              "final_cost_chi2",
              "comm_bytes",
              "iteration_imbalance",
              "robots",
              "additional_edges",
              "chordal_gap"});
  EXPECT_EQ(d["robots"], 4);
  EXPECT_LT(d["final_cost"].get<double>(), d["initial_cost"].get<double>());
  EXPECT_GT(d["utilization"].get<double>(), 0.0);
  EXPECT_GE(d["chordal_gap"].get<double>(), -1e-6);  // nothing beats the central optimum
  // The trace has every robot's rounds, and they add up to its total.
  std::istringstream lines(ReadAll(trace));
  std::string line;
  std::getline(lines, line);
  EXPECT_EQ(line, "robot,step,ms");
  std::vector<double> per_robot(4, 0.0);
  while (std::getline(lines, line)) {
    const auto comma = line.find(',');
    per_robot[std::stoul(line.substr(0, comma))] += std::stod(line.substr(line.rfind(',') + 1));
  }
  for (std::size_t r = 0; r < 4; ++r)
    EXPECT_NEAR(per_robot[r], d["robot_time_ms"][r].get<double>(), 1e-6) << r;
  // Each robot's factor flops, what its factorizations take.
  ASSERT_EQ(d["robot_factor_flops"].size(), 4u);
  for (const auto& flops : d["robot_factor_flops"]) EXPECT_GT(flops.get<double>(), 0.0);
  // By default DGS's parts are balanced by their predicted DGS work: the factor balance moves
  // poses off the paper's even counts.
  EXPECT_EQ(d["part_size"], "poses");
  EXPECT_EQ(d["factor_tolerance"], 0.03);
  const auto solve_json = [&](const std::string& balance) {
    const CliRun run =
        Run("solve " + graph + " --solver dgs --robots 4 --no-reference --json " + balance);
    EXPECT_EQ(run.exit_code, 0) << balance << ": " << run.err;
    return nlohmann::json::parse(run.out);
  };
  const auto p = solve_json("--balance poses");
  EXPECT_EQ(p["factor_tolerance"], 0.0);
  EXPECT_GT(Spread(d["robot_poses"]), Spread(p["robot_poses"]));
  // Parts sized by their DGS work follow the edge ends: those even out more than on the pose
  // counts, and the pose counts less.
  const auto w = solve_json("--balance work");
  EXPECT_EQ(w["part_size"], "work");
  EXPECT_LT(Spread(w["robot_edge_ends"]), Spread(p["robot_edge_ends"]));
  EXPECT_GT(Spread(w["robot_poses"]), Spread(p["robot_poses"]));
  const CliRun asapp = Run("solve " + graph +
                           " --solver asapp --robots 4 --time-budget 0.05 --timing modelled "
                           "--no-reference --json");
  ASSERT_EQ(asapp.exit_code, 0) << asapp.err;
  const auto a = nlohmann::json::parse(asapp.out);
  EXPECT_GT(a["iteration_imbalance"].get<double>(), 0.0);
  EXPECT_LE(a["final_cost_chordal"].get<double>(), a["initial_cost_chordal"].get<double>());
  EXPECT_FALSE(a.contains("chordal_gap"));
  EXPECT_EQ(Run("solve " + graph + " --solver dgs --relaxation 3").exit_code, 2);
  // A scenario file fixes the number of robots: another --robots is an error, not a crash.
  const std::string scenario = (dir_ / "city.scen").string();
  ASSERT_EQ(Run("scenario " + graph + " --robots 4 -o " + scenario).exit_code, 0);
  EXPECT_EQ(Run("solve " + scenario + " --solver dgs --robots 4 --no-reference").exit_code, 0);
  const CliRun mismatch = Run("solve " + scenario + " --solver dgs --robots 5");
  EXPECT_EQ(mismatch.exit_code, 2);
  EXPECT_NE(mismatch.err.find("the scenario has 4 robots, not --robots 5"), std::string::npos)
      << mismatch.err;
  EXPECT_EQ(Run("solve " + graph + " --solver asapp --time-budget 0").exit_code, 2);
}

// A tree's edges always agree: its optimum F* is zero but for round-off, where a relative gap to
// it would be one round-off error over another.
TEST_F(CliTest, NoGapIsReportedToAnOptimumOfRoundOff) {
  const std::string tree = (dir_ / "tree.g2o").string();
  {
    std::ofstream file(tree);
    // A chain of 12 poses whose values disagree with its measurements; its optimum meets them all.
    for (int v = 0; v < 12; ++v) file << "VERTEX_SE2 " << v << " " << v << " " << 0.1 * v << " 0\n";
    for (int v = 0; v + 1 < 12; ++v)
      file << "EDGE_SE2 " << v << " " << v + 1 << " 0.8 0.3 0.2 100 0 0 100 0 400\n";
    file << "FIX 0\n";
  }
  const CliRun json = Run("solve " + tree + " --solver dgs --robots 2 --json");
  ASSERT_EQ(json.exit_code, 0) << json.err;
  const auto d = nlohmann::json::parse(json.out);
  EXPECT_LT(d["optimum_chordal"].get<double>(), 1e-20);
  EXPECT_TRUE(d["chordal_gap"].is_null());
  const CliRun text = Run("solve " + tree + " --solver dgs --robots 2");
  ASSERT_EQ(text.exit_code, 0) << text.err;
  EXPECT_NE(text.out.find("F* is zero but for round-off"), std::string::npos) << text.out;
  const CliRun plot = Run("plot " + tree + " --robots 2 --kind convergence -o " +
                          (dir_ / "convergence.svg").string());
  EXPECT_EQ(plot.exit_code, 2);
  EXPECT_NE(plot.err.find("no gap to F* to draw"), std::string::npos) << plot.err;
}

TEST_F(CliTest, TheConnectivityFixIsTheUsersChoice) {
  // DGS gives each connected piece of a part its own turn, so it solves an unconnected partition
  // as it is; --connect-parts adds the composed edges the paper's DGS needs, as many as the
  // partition command counts for the same stream.
  const std::string graph = (dir_ / "city.g2o").string();
  ASSERT_EQ(Run("generate manhattan2d --poses 600 -o " + graph).exit_code, 0);
  const std::string options = " --partition nofennel --robots 6 --no-reference --json";
  // The fix's edges for the stream's partition, its parts sized as `balance` says.
  const auto fixed_edges = [&](const std::string& balance) {
    const CliRun partition =
        Run("partition " + graph + " --method nofennel --robots 6 --json --balance " + balance);
    EXPECT_EQ(partition.exit_code, 0) << partition.err;
    return nlohmann::json::parse(partition.out)["additional_edges"].get<int>();
  };
  ASSERT_GT(fixed_edges("poses"), 0);  // the stream leaves a part in pieces
  const CliRun as_is = Run("solve " + graph + " --solver dgs" + options);
  ASSERT_EQ(as_is.exit_code, 0) << as_is.err;
  const auto a = nlohmann::json::parse(as_is.out);
  EXPECT_EQ(a["additional_edges"], 0);
  EXPECT_EQ(a["termination"], "converged");
  // Each solver on its default parts: DGS's factor-balanced, ASAPP's sized by their work.
  const std::vector<std::pair<std::string, std::string>> solvers = {
      {"dgs", "poses --factor-tolerance 0.03"},
      {"asapp --time-budget 0.02 --timing modelled", "work"}};
  for (const auto& [solver, balance] : solvers) {
    const CliRun connected =
        Run("solve " + graph + " --solver " + solver + options + " --connect-parts");
    ASSERT_EQ(connected.exit_code, 0) << connected.err;
    EXPECT_EQ(nlohmann::json::parse(connected.out)["additional_edges"], fixed_edges(balance))
        << solver;
  }
}

TEST_F(CliTest, TheCoarseCorrectionIsAnOption) {
  // Fewer rotation sweeps, a final cost no higher after the same pose sweeps, and the
  // correction's values in the traffic. Both stages run to a tight threshold: where the 0.1
  // threshold stops the pose stage depends on the partition (docs/solvers.md).
  const std::string graph = (dir_ / "tube.g2o").string();
  ASSERT_EQ(Run("generate torus --rings 12 --poses-per-ring 16 -o " + graph).exit_code, 0);
  const std::string solve = "solve " + graph +
                            " --solver dgs --robots 8 --rotation-threshold 1e-6 "
                            "--pose-threshold 1e-6 --no-reference --json";
  const CliRun plain = Run(solve);
  ASSERT_EQ(plain.exit_code, 0) << plain.err;
  const CliRun coarse = Run(solve + " --coarse-correction");
  ASSERT_EQ(coarse.exit_code, 0) << coarse.err;
  const auto p = nlohmann::json::parse(plain.out);
  const auto c = nlohmann::json::parse(coarse.out);
  EXPECT_LT(c["rotation_iterations"].get<int>(), p["rotation_iterations"].get<int>());
  EXPECT_LT(c["final_cost"].get<double>(), (1 + 1e-3) * p["final_cost"].get<double>());
  const double per_sweep_plain = p["comm_bytes"].get<double>() / p["iterations"].get<double>();
  const double per_sweep_coarse = c["comm_bytes"].get<double>() / c["iterations"].get<double>();
  EXPECT_GT(per_sweep_coarse, per_sweep_plain);
}

TEST_F(CliTest, TheTranslationStageIsAnOption) {
  // Its sweeps are reported beside the two stages' and counted in the iterations.
  const std::string graph = (dir_ / "tube.g2o").string();
  ASSERT_EQ(Run("generate torus --rings 12 --poses-per-ring 16 -o " + graph).exit_code, 0);
  const CliRun staged =
      Run("solve " + graph + " --solver dgs --robots 8 --translation-stage --no-reference --json");
  ASSERT_EQ(staged.exit_code, 0) << staged.err;
  const auto s = nlohmann::json::parse(staged.out);
  EXPECT_GT(s["translation_iterations"].get<int>(), 0);
  EXPECT_EQ(s["iterations"].get<int>(),
            s["rotation_iterations"].get<int>() + s["translation_iterations"].get<int>() +
                s["pose_iterations"].get<int>());
  EXPECT_NE(s["message"].get<std::string>().find("translation"), std::string::npos);
}

TEST_F(CliTest, BenchDgsAndAsappRunThePapersProtocol) {
  const CliRun dgs = Run("bench dgs --grid-side 6 --max-solves 3 --seeds 2 --json --csv " +
                         (dir_ / "t2.csv").string() + " --data-dir " + dir_.string());
  ASSERT_EQ(dgs.exit_code, 0) << dgs.err;
  const auto d = nlohmann::json::parse(dgs.out);
  ASSERT_EQ(d["rows"].size(), 3u);  // the Grid with baseline, nofennel, proposed
  const auto& proposed = d["rows"][2];
  EXPECT_EQ(proposed["method"], "proposed");
  EXPECT_EQ(proposed["solves"], 6);  // both seeds' solves, pooled
  EXPECT_EQ(d["seeds"], nlohmann::json::array({1, 2}));
  EXPECT_EQ(proposed["failures"], 0);
  EXPECT_DOUBLE_EQ(proposed["paper_time_ms"].get<double>(), 299.3);
  EXPECT_LT(proposed["final_cost"].get<double>(), proposed["initial_cost"].get<double>());
  // The pooled mean lies between the seeds' own means, and two scenarios differ.
  EXPECT_LE(proposed["final_cost_lowest_seed"].get<double>(), proposed["final_cost"].get<double>());
  EXPECT_GE(proposed["final_cost_highest_seed"].get<double>(),
            proposed["final_cost"].get<double>());
  EXPECT_LT(proposed["final_cost_lowest_seed"].get<double>(),
            proposed["final_cost_highest_seed"].get<double>());
  ASSERT_EQ(d["full_graph"].size(), 2u);  // unit and information weights
  EXPECT_LE(d["full_graph"][0]["ratio_to_one_robot"].get<double>(), 1.0);
  EXPECT_TRUE(std::filesystem::exists(dir_ / "t2.csv"));
  EXPECT_NE(dgs.err.find("Grid seed 2 proposed at 210 keyframes"), std::string::npos) << dgs.err;
  // The clock the robots' times come from, as steady as the machine keeps it.
  EXPECT_EQ(d["clock_noise"]["slices"], 10000);
  EXPECT_GE(d["clock_noise"]["p99_us"].get<double>(), d["clock_noise"]["median_us"].get<double>());
  EXPECT_GT(d["clock_noise"]["reading_cost_us"].get<double>(), 0.0);
  EXPECT_GT(d["clock_noise"]["wall_reading_cost_us"].get<double>(), 0.0);

  const CliRun asapp =
      Run("bench asapp --grid-side 6 --max-solves 2 --time-budget 0.01 --json "
          "--data-dir " +
          dir_.string());
  ASSERT_EQ(asapp.exit_code, 0) << asapp.err;
  const auto a = nlohmann::json::parse(asapp.out);
  ASSERT_EQ(a["rows"].size(), 3u);
  EXPECT_GT(a["rows"][2]["iteration_imbalance_percent"].get<double>(), 0.0);
  EXPECT_FALSE(a.contains("full_graph"));
  EXPECT_EQ(a["seeds"], nlohmann::json::array({1, 1}));  // ASAPP's default: one scenario
  // Unless another balance is asked for, ASAPP's parts are sized by ASAPP's work, and DGS's keep
  // their pose counts and are then balanced by their predicted DGS work.
  EXPECT_EQ(a["part_size"], "work");
  EXPECT_EQ(a["work_model"], "asapp");
  EXPECT_EQ(a["factor_tolerance"], 0.0);
  EXPECT_EQ(d["part_size"], "poses");
  EXPECT_EQ(d["work_model"], "dgs");
  EXPECT_EQ(d["factor_tolerance"], 0.03);
  const std::string tiny =
      " --grid-side 4 --max-solves 1 --time-budget 0.01 --json --data-dir " + dir_.string();
  for (const std::string other : {"--balance poses", "--work-tolerance 0.02", "--paper-rule"}) {
    const CliRun run = Run("bench asapp " + other + tiny);
    ASSERT_EQ(run.exit_code, 0) << other << ": " << run.err;
    EXPECT_EQ(nlohmann::json::parse(run.out)["part_size"], "poses") << other;
  }
  // What each other balance gives DGS: part size, factor tolerance.
  const std::vector<std::tuple<std::string, std::string, double>> dgs_balances = {
      {"--balance poses", "poses", 0.0},
      {"--balance work", "work", 0.0},
      {"--factor-tolerance 0.05", "poses", 0.05},
      {"--paper-rule", "poses", 0.0}};
  for (const auto& [other, part_size, factor_tolerance] : dgs_balances) {
    const CliRun run = Run("bench dgs --no-full-graph --seeds 1 --grid-side 4 --max-solves 1 " +
                           other + " --json --data-dir " + dir_.string());
    ASSERT_EQ(run.exit_code, 0) << other << ": " << run.err;
    const auto j = nlohmann::json::parse(run.out);
    EXPECT_EQ(j["part_size"], part_size) << other;
    EXPECT_EQ(j["factor_tolerance"], factor_tolerance) << other;
  }
  EXPECT_EQ(Run("bench dgs --solve-every 0 --data-dir " + dir_.string()).exit_code, 2);
  const CliRun no_seeds = Run("bench dgs --seeds 0 --data-dir " + dir_.string());
  EXPECT_EQ(no_seeds.exit_code, 2);
  EXPECT_NE(no_seeds.err.find("--seeds = 0 must be at least 1"), std::string::npos) << no_seeds.err;
}

TEST_F(CliTest, BenchDgsWalksTheRobotsPathsAsked) {
  const std::string common =
      "bench dgs --no-full-graph --seeds 1 --grid-side 5 --max-solves 2 --json --data-dir " +
      dir_.string();
  const CliRun uneven = Run(common);
  const CliRun even = Run(common + " --length-ratio 1");
  const CliRun walk = Run(common + " --paths walk");
  ASSERT_EQ(uneven.exit_code, 0) << uneven.err;
  ASSERT_EQ(even.exit_code, 0) << even.err;
  ASSERT_EQ(walk.exit_code, 0) << walk.err;
  const auto u = nlohmann::json::parse(uneven.out);
  const auto e = nlohmann::json::parse(even.out);
  const auto w = nlohmann::json::parse(walk.out);
  EXPECT_EQ(u["length_ratio"], 40.0);
  EXPECT_EQ(e["length_ratio"], 1.0);
  EXPECT_EQ(u["paths"], "depth-first");
  EXPECT_EQ(w["paths"], "walk");
  // Other paths, another keyframe stream: the robots' solves start from other graphs.
  EXPECT_NE(u["rows"][0]["initial_cost"], e["rows"][0]["initial_cost"]);
  EXPECT_NE(u["rows"][0]["initial_cost"], w["rows"][0]["initial_cost"]);
  const CliRun short_paths = Run(common + " --length-ratio 0.5");
  EXPECT_NE(short_paths.exit_code, 0);
  EXPECT_NE(short_paths.err.find("length_ratio = 0.5 must be >= 1"), std::string::npos)
      << short_paths.err;
  const CliRun no_cover = Run(common + " --paths tsp");
  EXPECT_NE(no_cover.exit_code, 0);
  EXPECT_NE(no_cover.err.find("--paths"), std::string::npos) << no_cover.err;
}

TEST_F(CliTest, BenchLogsEverySampledSolveOnALineOfItsOwn) {
  const std::filesystem::path log = dir_ / "solves.jsonl";
  const CliRun run =
      Run("bench dgs --no-full-graph --seeds 2 --grid-side 5 --max-solves 3 --json "
          "--log-solves " +
          log.string() + " --data-dir " + dir_.string());
  ASSERT_EQ(run.exit_code, 0) << run.err;
  const auto table = nlohmann::json::parse(run.out);
  std::map<std::string, std::vector<nlohmann::json>> by_method;
  std::istringstream lines(ReadAll(log));
  for (std::string line; std::getline(lines, line);) {
    const auto solve = nlohmann::json::parse(line);
    EXPECT_EQ(solve["dataset"], "Grid");
    EXPECT_EQ(solve["robot_time_ms"].size(), 10u) << line;
    // The factor balance's prediction, of every robot that holds a pose and of no other.
    const auto& predicted = solve["robot_predicted_work"];
    ASSERT_EQ(predicted.size(), 10u) << line;
    for (std::size_t r = 0; r < 10; ++r) {
      EXPECT_EQ(predicted[r].get<double>() > 0.0, solve["robot_poses"][r].get<int>() > 0) << line;
    }
    by_method[solve["method"].get<std::string>()].push_back(solve);
  }
  ASSERT_EQ(by_method.size(), 3u);
  for (const auto& row : table["rows"]) {
    const std::vector<nlohmann::json>& solves = by_method[row["method"].get<std::string>()];
    ASSERT_EQ(solves.size(), 6u) << row["method"];  // 3 solve points of each of the 2 seeds
    double utilization = 0.0;
    for (std::size_t i = 0; i < solves.size(); ++i) {
      EXPECT_EQ(solves[i]["seed"], i < 3 ? 1 : 2);
      if (i % 3 != 0) {
        EXPECT_GT(solves[i]["keyframes"].get<std::size_t>(),
                  solves[i - 1]["keyframes"].get<std::size_t>());
      }
      utilization += solves[i]["utilization"].get<double>();
    }
    // The table's means are the log's.
    EXPECT_NEAR(100.0 * utilization / 6.0, row["utilization_percent"].get<double>(), 1e-9);
  }
  const std::string nowhere = (dir_ / "no such folder" / "solves.jsonl").string();
  const CliRun refused =
      Run("bench dgs --log-solves '" + nowhere + "' --data-dir " + dir_.string());
  EXPECT_NE(refused.exit_code, 0);
  EXPECT_NE(refused.err.find(nowhere + ": cannot open for writing"), std::string::npos)
      << refused.err;
  EXPECT_EQ(refused.err.find("keyframes"), std::string::npos) << "refused before any solve";
}

TEST_F(CliTest, BenchDgsLearnsFromTheRobotsTimesWhenAsked) {
  const std::string small =
      " --no-full-graph --seeds 1 --grid-side 5 --max-solves 3 --data-dir " + dir_.string();
  const CliRun plain = Run("bench dgs --json" + small);
  ASSERT_EQ(plain.exit_code, 0) << plain.err;
  EXPECT_EQ(nlohmann::json::parse(plain.out)["time_feedback"], false);
  const CliRun learning = Run("bench dgs --json --time-feedback" + small);
  ASSERT_EQ(learning.exit_code, 0) << learning.err;
  const auto j = nlohmann::json::parse(learning.out);
  EXPECT_EQ(j["time_feedback"], true);
  // Its corrected prediction is even enough to balance tighter, unless told otherwise.
  EXPECT_DOUBLE_EQ(nlohmann::json::parse(plain.out)["factor_tolerance"].get<double>(), 0.03);
  EXPECT_DOUBLE_EQ(j["factor_tolerance"].get<double>(), 0.015);
  const CliRun told = Run("bench dgs --json --time-feedback --factor-tolerance 0.05" + small);
  ASSERT_EQ(told.exit_code, 0) << told.err;
  EXPECT_DOUBLE_EQ(nlohmann::json::parse(told.out)["factor_tolerance"].get<double>(), 0.05);
  ASSERT_EQ(j["rows"].size(), 3u);
  for (const auto& row : j["rows"]) {
    EXPECT_EQ(row["solves"], 3) << row["method"];  // the solves before them are not counted
    EXPECT_EQ(row["failures"], 0) << row["method"];
  }
  EXPECT_EQ(learning.err.find("refused"), std::string::npos) << learning.err;
  const CliRun text = Run("bench dgs --time-feedback" + small);
  ASSERT_EQ(text.exit_code, 0) << text.err;
  EXPECT_NE(text.out.find("corrected by the robots' measured times at the solve before"),
            std::string::npos)
      << text.out;
  // It corrects the factor balance's prediction: not on partitions balanced otherwise.
  const CliRun by_poses = Run("bench dgs --time-feedback --balance poses" + small);
  EXPECT_EQ(by_poses.exit_code, 2);
  EXPECT_NE(by_poses.err.find("--time-feedback corrects the factor balance's predicted DGS work"),
            std::string::npos)
      << by_poses.err;
  const CliRun asapp = Run("bench asapp --time-feedback --data-dir " + dir_.string());
  EXPECT_EQ(asapp.exit_code, 2);  // DGS's alone
  EXPECT_NE(asapp.err.find("--time-feedback"), std::string::npos) << asapp.err;
}

TEST_F(CliTest, BenchTablesSayHowTheirSolverTimesTheSteps) {
  const std::string small = " --grid-side 4 --max-solves 1 --data-dir " + dir_.string();
  const CliRun dgs = Run("bench dgs --no-full-graph --seeds 1" + small);
  ASSERT_EQ(dgs.exit_code, 0) << dgs.err;
  EXPECT_NE(dgs.out.find("Clock: DGS times each robot's step on the wall clock"), std::string::npos)
      << dgs.out;
  EXPECT_EQ(dgs.out.find("ASAPP"), std::string::npos) << dgs.out;
  EXPECT_NE(dgs.out.find("each solve runs as many times as fit in 40 ms at its first run's wall "
                         "time, at least 3 and at most 15, and a robot's time in each round is "
                         "the median"),
            std::string::npos)
      << dgs.out;
  const CliRun thrice = Run("bench dgs --no-full-graph --seeds 1 --timing-budget 0" + small);
  ASSERT_EQ(thrice.exit_code, 0) << thrice.err;
  EXPECT_NE(thrice.out.find("each solve runs 3 times, and a robot's time in each round is the "
                            "median"),
            std::string::npos)
      << thrice.out;
  const CliRun once = Run(
      "bench dgs --no-full-graph --seeds 1 --timing-repeats 1 --timing-budget 0 --no-flagged-init" +
      small);
  ASSERT_EQ(once.exit_code, 0) << once.err;
  EXPECT_EQ(once.out.find("each solve runs"), std::string::npos) << once.out;
  EXPECT_NE(once.out.find("(DGS with every separator from the first sweep)"), std::string::npos)
      << once.out;
  const CliRun none = Run("bench dgs --no-full-graph --timing-repeats 0" + small);
  EXPECT_EQ(none.exit_code, 2);
  EXPECT_NE(none.err.find("--timing-repeats: must be at least 1, not 0"), std::string::npos)
      << none.err;
  const CliRun negative = Run("bench dgs --no-full-graph --timing-budget -1" + small);
  EXPECT_EQ(negative.exit_code, 2);
  EXPECT_NE(negative.err.find("--timing-budget: must be at least 0, not -1"), std::string::npos)
      << negative.err;
  const CliRun asapp = Run("bench asapp --time-budget 0.01" + small);
  ASSERT_EQ(asapp.exit_code, 0) << asapp.err;
  EXPECT_NE(asapp.out.find("Clock: ASAPP times each robot's step on the wall clock"),
            std::string::npos)
      << asapp.out;
  EXPECT_NE(asapp.out.find("after any step over 20 µs"), std::string::npos) << asapp.out;
}

TEST_F(CliTest, ScenarioFilesReplayTheSameStream) {
  const std::string graph = (dir_ / "city.g2o").string();
  const std::string scenario = (dir_ / "city.scen").string();
  ASSERT_EQ(Run("generate manhattan2d --poses 600 -o " + graph).exit_code, 0);
  const CliRun made = Run("scenario " + graph + " --robots 5 --seed 4 --json -o " + scenario);
  ASSERT_EQ(made.exit_code, 0) << made.err;
  const auto description = nlohmann::json::parse(made.out);
  EXPECT_EQ(description["robots"], 5);
  EXPECT_EQ(description["keyframes"], 600);
  EXPECT_GT(description["baseline_imbalance"].get<double>(), 5.0);
  // Every dataset command takes the scenario; partition replays its stream exactly.
  const CliRun info = Run("info --json " + scenario);
  ASSERT_EQ(info.exit_code, 0) << info.err;
  EXPECT_EQ(nlohmann::json::parse(info.out)["robots"], 5);
  EXPECT_TRUE(info.err.empty()) << info.err;
  const auto from_file = nlohmann::json::parse(Run("partition --robots 5 --json " + scenario).out);
  const auto from_dataset =
      nlohmann::json::parse(Run("partition --robots 5 --seed 4 --json " + graph).out);
  EXPECT_EQ(from_file["imbalance"], from_dataset["imbalance"]);
  EXPECT_EQ(from_file["cut"], from_dataset["cut"]);
  EXPECT_EQ(Run("partition --robots 6 " + scenario).exit_code, 2);
}

TEST_F(CliTest, SimulateReportsTheSubSwarms) {
  const std::string graph = (dir_ / "city.g2o").string();
  ASSERT_EQ(Run("generate manhattan2d --poses 300 -o " + graph).exit_code, 0);
  const CliRun run = Run("simulate " + graph + " --robots 4 --loss 0.05 --fail 3@40 --json");
  ASSERT_EQ(run.exit_code, 0) << run.err;
  const auto json = nlohmann::json::parse(run.out);
  ExpectKeys(json,
             {"subswarms",
              "total_keyframes",
              "coverage_min",
              "dropped_invalid_messages",
              "dpgo_sessions",
              "traffic",
              "agents"});
  ASSERT_EQ(json["subswarms"].size(), 1u);
  ExpectKeys(json["subswarms"][0], {"members", "keyframes", "connected"});
  EXPECT_EQ(json["subswarms"][0]["members"], (std::vector<int>{0, 1, 2}));
  EXPECT_EQ(json["subswarms"][0]["keyframes"], json["total_keyframes"]);
  EXPECT_EQ(json["coverage_min"], 1.0);
  EXPECT_GT(json["dpgo_sessions"].get<int>(), 0);
  EXPECT_EQ(json["agents"][3]["alive"], false);
  EXPECT_NE(run.err.find("[10/10] simulated 90 %"), std::string::npos) << run.err;
  const CliRun bad = Run("simulate " + graph + " --robots 4 --fail 7@10");
  EXPECT_EQ(bad.exit_code, 2);
  EXPECT_NE(bad.err.find("robot 7"), std::string::npos) << bad.err;
  EXPECT_EQ(Run("simulate " + graph + " --cut 1@oops").exit_code, 2);
}

TEST_F(CliTest, AgentAndReplayNameBadOptionsBeforeJoiningTheSwarm) {
  const CliRun id = Run("agent --id 7 --robots 5");
  EXPECT_EQ(id.exit_code, 2);
  EXPECT_NE(id.err.find("--id 7: not one of the swarm's robots 0…4"), std::string::npos) << id.err;
  const CliRun missing = Run("agent --id 0 --swarm-key /nonexistent/swarm.key");
  EXPECT_NE(missing.exit_code, 0);
  EXPECT_NE(missing.err.find("/nonexistent/swarm.key"), std::string::npos) << missing.err;
  const std::filesystem::path short_key = dir_ / "short.key";
  std::ofstream(short_key) << "tiny";
  const CliRun weak = Run("agent --id 0 --swarm-key " + short_key.string());
  EXPECT_EQ(weak.exit_code, 2);
  EXPECT_NE(weak.err.find("at least 16 bytes"), std::string::npos) << weak.err;
  const CliRun prefix = Run("agent --id 0 --channel-prefix 'A.*'");
  EXPECT_EQ(prefix.exit_code, 2);
  EXPECT_NE(prefix.err.find("--channel-prefix"), std::string::npos) << prefix.err;
  const CliRun speed =
      Run("replay " + TestDataPath("small_2d.g2o").string() + " --robot 0 --robots 2 --speed 0");
  EXPECT_EQ(speed.exit_code, 2);
  EXPECT_NE(speed.err.find("--speed"), std::string::npos) << speed.err;
}

// The whole evaluation, quick, on small stand-ins for two of the paper's files (and the Grid it
// generates): every stage runs, the page holds each table and picture, and a second run keeps
// what is done unless its options changed.
TEST_F(CliTest, BenchPaperWritesTheResultsPageAndResumes) {
  const std::filesystem::path data = dir_ / "data";
  std::filesystem::create_directories(data);
  ASSERT_EQ(
      Run("generate torus --rings 4 --poses-per-ring 25 -o " + (data / "torus3D.g2o").string())
          .exit_code,
      0);
  ASSERT_EQ(Run("generate manhattan2d --poses 120 -o " + (data / "input_INTEL_g2o.g2o").string())
                .exit_code,
            0);
  const std::filesystem::path out = dir_ / "page";  // dir_ / "out" holds stdout
  const std::string command =
      "bench paper --quick --data-dir " + data.string() + " --out " + out.string();
  const CliRun first = Run(command + " --grid-side 4");
  ASSERT_EQ(first.exit_code, 0) << first.err;
  const std::string page = ReadAll(out / "results.md");
  for (const char* heading : {"## Central reference solver",
                              "## Partitioning (Table I)",
                              "## DGS (Table II)",
                              "## ASAPP (Table III)",
                              "## DGS on pose-count-balanced partitions",
                              "## DGS on parts sized by their DGS work",
                              "## DGS on partitions that learn from the robots' times",
                              "## DGS with the coarse correction",
                              "## DGS with all of bdpgo's additions",
                              "## ASAPP on pose-count-balanced partitions",
                              "## The network-split experiment",
                              "## Pictures"})
    EXPECT_NE(page.find(heading), std::string::npos) << heading;
  EXPECT_NE(page.find("| Torus | proposed |"), std::string::npos);
  EXPECT_NE(page.find("paper time ms"), std::string::npos);     // the paper's numbers beside ours
  EXPECT_NE(page.find("hardware threads"), std::string::npos);  // the machine
  for (const char* image : {"torus_partition",
                            "intel_partition",
                            "intel_metrics",
                            "intel_split",
                            "intel_convergence"}) {
    const std::string file = std::string("images/") + image + ".png";
    EXPECT_NE(page.find("](" + file + ")"), std::string::npos) << image;
    EXPECT_EQ(ReadAll(out / file).substr(1, 3), "PNG") << image;
  }
  const auto dgs_time = std::filesystem::last_write_time(out / "results/dgs.csv");
  const CliRun again = Run(command + " --grid-side 4");
  ASSERT_EQ(again.exit_code, 0) << again.err;
  EXPECT_EQ(Occurrences(again.err, "done earlier"), 16u) << again.err;
  EXPECT_EQ(std::filesystem::last_write_time(out / "results/dgs.csv"), dgs_time);
  // Another Grid: the benchmarks that include the Grid run again, the rest is kept.
  const CliRun changed = Run(command + " --grid-side 5");
  ASSERT_EQ(changed.exit_code, 0) << changed.err;
  EXPECT_EQ(Occurrences(changed.err, "done earlier"), 6u) << changed.err;
  EXPECT_NE(ReadAll(out / "results.md").find("--grid-side 5"), std::string::npos);
}

TEST_F(CliTest, BenchPaperNamesAMissingDataFolder) {
  const CliRun run = Run("bench paper --data-dir " + (dir_ / "nowhere").string());
  EXPECT_EQ(run.exit_code, 2);
  EXPECT_NE(run.err.find("nowhere: no such folder"), std::string::npos) << run.err;
  const CliRun dgs = Run("bench dgs --data-dir " + (dir_ / "nowhere").string());
  EXPECT_EQ(dgs.exit_code, 2);
  EXPECT_NE(dgs.err.find("--data-dir " + (dir_ / "nowhere").string() + ": no such folder"),
            std::string::npos)
      << dgs.err;
}

TEST_F(CliTest, PlotDrawsBothPartitionsColouredByRobot) {
  const std::string graph = (dir_ / "city.g2o").string();
  ASSERT_EQ(Run("generate manhattan2d --poses 200 -o " + graph).exit_code, 0);
  const std::string svg = (dir_ / "city.svg").string();
  const CliRun run = Run("plot " + graph + " --robots 4 -o " + svg);
  ASSERT_EQ(run.exit_code, 0) << run.err;
  const std::string text = ReadAll(svg);
  EXPECT_EQ(text.rfind("<svg", 0), 0u);
  EXPECT_NE(text.find(">baseline<"), std::string::npos);
  EXPECT_NE(text.find(">proposed<"), std::string::npos);
  EXPECT_NE(text.find(">robot 3<"), std::string::npos);
  EXPECT_EQ(Occurrences(text, "<circle"), 2u * 200u);  // every keyframe, in each panel
  const std::string png = (dir_ / "city.png").string();
  ASSERT_EQ(Run("plot " + graph + " --robots 4 --method proposed -o " + png).exit_code, 0);
  EXPECT_EQ(ReadAll(png).substr(1, 3), "PNG");
  const std::string metrics = (dir_ / "metrics.svg").string();
  ASSERT_EQ(Run("plot " + graph + " --robots 4 --kind metrics -o " + metrics).exit_code, 0);
  const std::string chart = ReadAll(metrics);
  EXPECT_EQ(Occurrences(chart, "<polyline"), 9u);  // imbalance, cut and volume, three methods
  EXPECT_NE(chart.find(">nofennel<"), std::string::npos);
  const std::string split = (dir_ / "split.svg").string();
  ASSERT_EQ(Run("plot " + graph + " --robots 4 --kind subswarms --range 5 -o " + split).exit_code,
            0);
  const std::string subswarms = ReadAll(split);
  EXPECT_NE(subswarms.find("baseline: robots {"), std::string::npos);
  EXPECT_NE(subswarms.find("proposed: robots {"), std::string::npos);
  EXPECT_NE(subswarms.find(" of 200 keyframes"), std::string::npos);
  const std::string convergence = (dir_ / "convergence.svg").string();
  ASSERT_EQ(Run("plot " + graph + " --robots 4 --kind convergence -o " + convergence).exit_code, 0);
  const std::string curves = ReadAll(convergence);
  EXPECT_NE(curves.find(">DGS (sweeps per stage)<"), std::string::npos);
  EXPECT_NE(curves.find(">ASAPP (simulated s)<"), std::string::npos);
  EXPECT_EQ(Occurrences(curves, "<polyline"), 2u);  // two curves
  const CliRun bad = Run("plot " + graph + " --robots 4 -o " + (dir_ / "city.pdf").string());
  EXPECT_EQ(bad.exit_code, 2);
  EXPECT_NE(bad.err.find(".svg or .png"), std::string::npos) << bad.err;
  const CliRun no_time =
      Run("plot " + graph + " --kind convergence --time-budget 0 -o " + convergence);
  EXPECT_EQ(no_time.exit_code, 2);
  EXPECT_NE(no_time.err.find("--time-budget: must be above 0, not 0"), std::string::npos)
      << no_time.err;
}

}  // namespace
}  // namespace bdpgo
