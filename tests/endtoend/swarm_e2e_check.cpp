// The checks of the swarm end-to-end test (swarm_netns_test.sh), from the agents' reports:
//   swarm_e2e_check SCENARIO OUT_DIR EVENTS.json
// OUT_DIR holds r0 … r{N-1} (each agent's --out); EVENTS.json says which robot was killed, what
// it held shortly before, when the merge happened, the solve period, and what the intruder sent.
// Prints every check with its numbers; exits 1 when one fails.
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <set>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include <bdpgo/sim/scenario_io.hpp>
#include <bdpgo/sim/swarm_simulation.hpp>

namespace bdpgo {
namespace {

using nlohmann::json;

class Checks {
 public:
  void Expect(bool ok, const std::string& what) {
    std::cout << (ok ? "  ok    " : "  FAIL  ") << what << '\n';
    failed_ |= !ok;
  }
  [[nodiscard]] bool failed() const { return failed_; }

 private:
  bool failed_ = false;
};

json Load(const std::filesystem::path& path) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error(path.string() + ": missing");
  return json::parse(in);
}

// The first time `report` took a partition of epoch ≥ `epoch`, or NaN.
double AdoptedAt(const json& report, std::uint64_t epoch) {
  for (const json& change : report["partitions"]) {
    if (change["epoch"].get<std::uint64_t>() >= epoch) return change["unix_s"].get<double>();
  }
  return std::nan("");
}

// After a topology change at `when`: the first partition the main made over all `members`,
// and how long until every survivor had it.
void CheckAgreement(Checks& checks,
                    const std::vector<json>& reports,
                    const std::vector<RobotId>& members,
                    double when,
                    const char* event) {
  const json& main = reports.front();
  std::uint64_t epoch = 0;
  for (const json& change : main["partitions"]) {
    if (change["unix_s"].get<double>() > when &&
        change["members"].get<std::vector<RobotId>>() == members) {
      epoch = change["epoch"].get<std::uint64_t>();
      break;
    }
  }
  double last = when;
  for (const json& r : reports) last = std::max(last, AdoptedAt(r, epoch));
  const double delay = last - when;
  checks.Expect(epoch > 0 && std::isfinite(delay) && delay <= 2.6,
                fmt::format("after the {}: every member took epoch {} {:.2f} s later (target: 2 s "
                            "after membership settles, which takes 0.5 s)",
                            event,
                            epoch,
                            delay));
}

template <int D>
double SimulatedCost(const sim::Scenario<D>& full,
                     const std::vector<std::uint64_t>& known,
                     double solve_period_s,
                     double* optimum) {
  sim::Scenario<D> same = full;
  std::erase_if(same.stream, [&](const sim::KeyframeEvent& e) {
    const KeyframeId id = full.graph.vertex(e.vertex).id;
    return id.sequence() >= known[id.robot()];
  });
  sim::SimulationOptions options;
  options.agent.solve_period_s = solve_period_s;
  Result<sim::SimulationReport> report = sim::SimulateSwarm(same, options, {});
  if (!report.ok() || report->subswarms.empty()) return std::nan("");
  *optimum = report->subswarms.front().optimum_cost;
  return report->subswarms.front().final_cost;
}

int Run(int argc, char** argv) {
  if (argc != 4) {
    std::cerr << "usage: swarm_e2e_check SCENARIO OUT_DIR EVENTS.json\n";
    return 2;
  }
  Result<sim::AnyScenario> scenario = sim::ReadScenarioFile(argv[1]);
  if (!scenario.ok()) {
    std::cerr << scenario.status().ToString() << '\n';
    return 2;
  }
  const std::filesystem::path out = argv[2];
  const json events = Load(argv[3]);
  const auto robots = events["robots"].get<RobotId>();
  const auto killed = events["killed"].get<RobotId>();
  const json& intruder = events["intruder"];
  const std::vector<std::size_t> paths =
      std::visit([](const auto& sc) { return sc.path_lengths; }, *scenario);

  Checks checks;
  std::vector<json> reports;
  std::vector<RobotId> survivors;
  for (RobotId r = 0; r < robots; ++r) {
    if (r == killed) continue;
    survivors.push_back(r);
    reports.push_back(Load(out / fmt::format("r{}", r) / "report.json"));
  }
  std::cout << "survivors:\n";
  for (const json& r : reports) {
    std::cout << fmt::format(
        "  robot {}: {} keyframes ({}), epoch {}, {} sessions, cost {:.4f}, "
        "rejected {}, exit {}\n",
        r["robot"].get<int>(),
        r["keyframes"].get<std::size_t>(),
        r["keyframes_digest"].get<std::string>(),
        r["partition_epoch"].get<std::uint64_t>(),
        r["dpgo_sessions"].get<std::size_t>(),
        r["final_cost"].get<double>(),
        r["rejected"].dump(),
        r["exit_reason"].get<std::string>());
  }
  const json& first = reports.front();
  const auto known = first["known"].get<std::vector<std::uint64_t>>();
  const auto killed_known = Load(std::filesystem::path(argv[3]).parent_path() /
                                 events["killed_before"].get<std::string>())["known"][killed]
                                .get<std::uint64_t>();

  std::cout << "checks:\n";
  for (const json& r : reports) {
    checks.Expect(
        r["exit_reason"] == "idle",
        fmt::format("robot {} exited by itself once the swarm was idle", r["robot"].get<int>()));
  }
  bool all_own = true;
  for (RobotId r : survivors) all_own &= known[r] == paths[r];
  checks.Expect(all_own, "every survivor's own keyframes are all held");
  checks.Expect(known[killed] >= killed_known,
                fmt::format("robot {}'s keyframes: {} held, {} announced 1.5 s before its kill, "
                            "{} in its path",
                            killed,
                            known[killed],
                            killed_known,
                            paths[killed]));
  bool same_set = true;
  bool same_epoch = true;
  bool exact = true;
  for (const json& r : reports) {
    same_set &= r["keyframes_digest"] == first["keyframes_digest"] && r["known"] == first["known"];
    same_epoch &= r["partition_epoch"] == first["partition_epoch"] &&
                  r["partition_main"] == first["partition_main"];
    std::uint64_t sum = 0;
    for (std::uint64_t k : r["known"].get<std::vector<std::uint64_t>>()) sum += k;
    exact &= r["keyframes"].get<std::uint64_t>() == sum;
  }
  checks.Expect(same_set, "the survivors hold the same keyframes (digests and version vectors)");
  checks.Expect(exact, "no survivor holds a keyframe beyond its version vector (none forged)");
  checks.Expect(same_epoch,
                fmt::format("the survivors agree on the last partition: epoch {}",
                            first["partition_epoch"].get<std::uint64_t>()));
  checks.Expect(
      first["partition_epoch"].get<std::uint64_t>() < intruder["forged_epoch"].get<std::uint64_t>(),
      "the intruder's partition was not taken");

  const double merge = events["merge_unix"].get<double>();
  bool after_merge = true;
  bool covered = true;
  for (const json& r : reports) {
    after_merge &= !r["last_session_start_unix"].is_null() &&
                   r["last_session_start_unix"].get<double>() > merge;
    covered &= r["last_session_keyframes"] == r["graph_keyframes"];
  }
  // Each survivor's estimates of the others' keyframes are the results they sent it: the same
  // estimates everywhere give the same cost.
  const double cost = first["final_cost"].get<double>();
  bool same_estimates = true;
  for (const json& r : reports)
    same_estimates &= std::abs(r["final_cost"].get<double>() - cost) <= 1e-9 * cost;
  checks.Expect(same_estimates,
                "the survivors end with the same estimates (the same final cost on each)");
  checks.Expect(after_merge, "DPGO ran after the merge on every survivor");
  checks.Expect(covered, "the last session covered every keyframe held");
  std::vector<RobotId> everyone;
  for (RobotId r = 0; r < robots; ++r) everyone.push_back(r);
  CheckAgreement(
      checks, reports, everyone, events["restore_unix"].get<double>(), "restore of the cut robot");
  CheckAgreement(checks, reports, everyone, merge, "merge");

  double optimum = 0.0;
  const double simulated = std::visit(
      [&](const auto& sc) {
        return SimulatedCost(sc, known, events["solve_period"].get<double>(), &optimum);
      },
      *scenario);
  const double gap = std::abs(cost - simulated) / simulated;
  checks.Expect(gap <= 0.01,
                fmt::format("final cost {:.4f} vs the in-process simulator's {:.4f} "
                            "on the same keyframes: {:.3f} % apart (F* {:.4f})",
                            cost,
                            simulated,
                            100.0 * gap,
                            optimum));

  const std::size_t forged = intruder["forged_unsigned"].get<std::size_t>() +
                             intruder["forged_wrong_key"].get<std::size_t>();
  const std::size_t replayed = intruder["replayed"].get<std::size_t>();
  for (const json& r : reports) {
    const json& rejected = r["rejected"];
    const auto unauthenticated = rejected["unauthenticated"].get<std::size_t>();
    const auto replays = rejected["replayed"].get<std::size_t>();
    checks.Expect(unauthenticated * 5 >= forged * 4 && unauthenticated <= forged && replays > 0 &&
                      replays <= replayed && rejected["invalid"] == 0 && rejected["malformed"] == 0,
                  fmt::format("robot {} rejected {} of the {} forged packets and {} of the {} "
                              "replayed ones (the rest were lost, the robot's own or for others); "
                              "nothing else",
                              r["robot"].get<int>(),
                              unauthenticated,
                              forged,
                              replays,
                              replayed));
  }
  std::cout << (checks.failed() ? "swarm end-to-end: FAILED\n" : "swarm end-to-end: passed\n");
  return checks.failed() ? 1 : 0;
}

}  // namespace
}  // namespace bdpgo

int main(int argc, char** argv) {
  try {
    return bdpgo::Run(argc, argv);
  } catch (const std::exception& e) {
    std::cerr << "swarm_e2e_check: " << e.what() << '\n';
    return 1;
  }
}
