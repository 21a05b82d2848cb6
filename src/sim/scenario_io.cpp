#include <charconv>
#include <cmath>
#include <fstream>
#include <limits>
#include <sstream>

#include <fmt/format.h>

#include <bdpgo/io/g2o.hpp>
#include <bdpgo/sim/scenario_io.hpp>

#include "sim/delivery.hpp"

namespace bdpgo::sim {
namespace {

constexpr std::string_view kHeader = "# bdpgo scenario 1";
constexpr std::string_view kInfoTag = "SCENARIO_INFO";
constexpr std::string_view kKeyframeTag = "SCENARIO_KEYFRAME";

std::vector<std::string_view> Split(std::string_view line) {
  std::vector<std::string_view> tokens;
  std::size_t pos = 0;
  while (pos < line.size()) {
    while (pos < line.size() && std::isspace(static_cast<unsigned char>(line[pos]))) ++pos;
    std::size_t end = pos;
    while (end < line.size() && !std::isspace(static_cast<unsigned char>(line[end]))) ++end;
    if (end > pos) tokens.push_back(line.substr(pos, end - pos));
    pos = end;
  }
  return tokens;
}

template <typename T>
bool ParseNumber(std::string_view token, T* value) {
  const auto [end, ec] = std::from_chars(token.data(), token.data() + token.size(), *value);
  return ec == std::errc() && end == token.data() + token.size();
}

struct KeyframeRecord {
  std::size_t line;
  double time;
  std::uint64_t id;
  VertexIndex source;
};

struct StreamRecords {
  ScenarioOptions options;
  std::size_t added_odometry_edges = 0;
  std::vector<KeyframeRecord> keyframes;
};

Status ParseInfo(const std::vector<std::string_view>& tokens,
                 const std::string& where,
                 StreamRecords* records) {
  if (tokens.size() % 2 != 1)
    return Status::ParseError(where + ": SCENARIO_INFO needs key value pairs");
  for (std::size_t k = 1; k + 1 < tokens.size(); k += 2) {
    const std::string_view key = tokens[k];
    const std::string_view value = tokens[k + 1];
    bool ok = true;
    if (key == "robots") {
      ok = ParseNumber(value, &records->options.robots);
    } else if (key == "seed") {
      ok = ParseNumber(value, &records->options.seed);
    } else if (key == "rate") {
      ok = ParseNumber(value, &records->options.rate);
    } else if (key == "length_ratio") {
      ok = ParseNumber(value, &records->options.length_ratio);
    } else if (key == "min_path_length") {
      ok = ParseNumber(value, &records->options.min_path_length);
    } else if (key == "added_odometry_edges") {
      ok = ParseNumber(value, &records->added_odometry_edges);
    } else if (key == "odometry") {
      if (!FromString(value, &records->options.odometry_source)) {
        return Status::ParseError(fmt::format(
            "{}: SCENARIO_INFO odometry = '{}' is not chordal or initial", where, value));
      }
    } else if (key == "paths") {
      if (!FromString(value, &records->options.paths)) {
        return Status::ParseError(
            fmt::format("{}: SCENARIO_INFO paths = '{}' is not walk or depth-first", where, value));
      }
    }  // other keys: written by a newer version, ignored
    if (!ok)
      return Status::ParseError(
          fmt::format("{}: SCENARIO_INFO {} = '{}' is not a number", where, key, value));
  }
  return Status::Ok();
}

Result<StreamRecords> ParseStreamRecords(const std::filesystem::path& path) {
  std::ifstream in(path);
  if (!in) return Status::IoError(fmt::format("{}: cannot open for reading", path.string()));
  StreamRecords records;
  std::string line;
  std::size_t number = 0;
  while (std::getline(in, line)) {
    ++number;
    const std::vector<std::string_view> tokens = Split(line);
    if (tokens.empty()) continue;
    const std::string where = fmt::format("{}:{}", path.string(), number);
    if (tokens[0] == kInfoTag) {
      BDPGO_RETURN_IF_ERROR(ParseInfo(tokens, where, &records));
    } else if (tokens[0] == kKeyframeTag) {
      KeyframeRecord r{number, 0.0, 0, 0};
      if (tokens.size() != 4 || !ParseNumber(tokens[1], &r.time) || !std::isfinite(r.time) ||
          !ParseNumber(tokens[2], &r.id) || !ParseNumber(tokens[3], &r.source)) {
        return Status::ParseError(where +
                                  ": SCENARIO_KEYFRAME needs <time> <vertex id> <dataset index>");
      }
      records.keyframes.push_back(r);
    }
  }
  return records;
}

template <int D>
Result<AnyScenario> Assemble(PoseGraph<D> graph,
                             const StreamRecords& records,
                             const std::string& file) {
  Scenario<D> scenario;
  scenario.options = records.options;
  BDPGO_RETURN_IF_ERROR(scenario.options.Validate());
  scenario.added_odometry_edges = records.added_odometry_edges;
  scenario.source_vertex.assign(graph.num_vertices(), kInvalidVertex);
  scenario.path_lengths.assign(static_cast<std::size_t>(scenario.options.robots), 0);
  std::vector<bool> seen(graph.num_vertices(), false);
  double last_time = -std::numeric_limits<double>::infinity();
  for (const KeyframeRecord& r : records.keyframes) {
    const std::string where = fmt::format("{}:{}", file, r.line);
    const std::optional<VertexIndex> v = graph.FindVertex(KeyframeId::FromRaw(r.id));
    if (!v)
      return Status::ParseError(
          fmt::format("{}: keyframe {} is not a vertex of the graph", where, r.id));
    if (seen[*v])
      return Status::ParseError(fmt::format("{}: keyframe {} appears twice", where, r.id));
    if (r.time < last_time) return Status::ParseError(where + ": keyframes are not in time order");
    const RobotId robot = graph.vertex(*v).id.robot();
    if (robot >= scenario.path_lengths.size()) {
      return Status::ParseError(
          fmt::format("{}: keyframe {} is made by robot {}, but the scenario has {} robots",
                      where,
                      r.id,
                      robot,
                      scenario.path_lengths.size()));
    }
    seen[*v] = true;
    last_time = r.time;
    ++scenario.path_lengths[robot];
    scenario.source_vertex[*v] = r.source;
    scenario.stream.push_back({r.time, *v, {}});
  }
  if (scenario.stream.size() != graph.num_vertices()) {
    return Status::ParseError(fmt::format("{}: {} vertices but {} SCENARIO_KEYFRAME records",
                                          file,
                                          graph.num_vertices(),
                                          scenario.stream.size()));
  }
  scenario.graph = std::move(graph);
  detail::DeliverEdges(&scenario);
  return AnyScenario(std::move(scenario));
}

}  // namespace

bool IsScenarioFile(const std::filesystem::path& path) {
  std::ifstream in(path);
  std::string first;
  return in && std::getline(in, first) && first.rfind(kHeader, 0) == 0;
}

template <int D>
Status WriteScenarioFile(const Scenario<D>& scenario, const std::filesystem::path& path) {
  std::ofstream out(path);
  if (!out) return Status::IoError(fmt::format("{}: cannot open for writing", path.string()));
  const ScenarioOptions& o = scenario.options;
  out << kHeader << '\n'
      << fmt::format(
             "{} robots {} seed {} rate {:.17g} length_ratio {:.17g} min_path_length {} "
             "odometry {} paths {} added_odometry_edges {}\n",
             kInfoTag,
             o.robots,
             o.seed,
             o.rate,
             o.length_ratio,
             o.min_path_length,
             ToString(o.odometry_source),
             ToString(o.paths),
             scenario.added_odometry_edges);
  for (const KeyframeEvent& event : scenario.stream) {
    out << fmt::format("{} {:.17g} {} {}\n",
                       kKeyframeTag,
                       event.time,
                       scenario.graph.vertex(event.vertex).id.raw(),
                       scenario.source_vertex[event.vertex]);
  }
  io::WriteG2o(scenario.graph, out);
  out.flush();
  if (!out) return Status::IoError(fmt::format("{}: write failed", path.string()));
  return Status::Ok();
}

Result<AnyScenario> ReadScenarioFile(const std::filesystem::path& path) {
  if (!IsScenarioFile(path)) {
    return Status::ParseError(
        fmt::format("{}:1: not a scenario file (expected '{}')", path.string(), kHeader));
  }
  Result<AnyPoseGraph> graph = io::ReadG2oFile(path);
  if (!graph.ok()) return graph.status();
  Result<StreamRecords> records = ParseStreamRecords(path);
  if (!records.ok()) return records.status();
  return std::visit([&](auto& g) { return Assemble(std::move(g), *records, path.string()); },
                    *graph);
}

template Status WriteScenarioFile<2>(const Scenario<2>&, const std::filesystem::path&);
template Status WriteScenarioFile<3>(const Scenario<3>&, const std::filesystem::path&);

}  // namespace bdpgo::sim
