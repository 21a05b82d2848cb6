#include <algorithm>
#include <charconv>
#include <fstream>
#include <list>
#include <map>

#include <fmt/format.h>

#include <bdpgo/io/multi_robot.hpp>

#include "io/g2o_records.hpp"

namespace bdpgo::io {
namespace {

constexpr std::uint64_t kFirstRobotLetter = 'a';

// Robot files of the folder, by robot number; non-robot files are ignored.
std::map<RobotId, std::filesystem::path> RobotFiles(const std::filesystem::path& dir) {
  std::map<RobotId, std::filesystem::path> files;
  std::error_code ec;
  for (const auto& entry : std::filesystem::directory_iterator(dir, ec)) {
    if (!entry.is_regular_file() || entry.path().extension() != ".g2o") continue;
    const std::string stem = entry.path().stem().string();
    RobotId robot = 0;
    const auto [end, err] = std::from_chars(stem.data(), stem.data() + stem.size(), robot);
    if (err == std::errc() && end == stem.data() + stem.size()) files.emplace(robot, entry.path());
  }
  return files;
}

// Drops an edge that repeats an earlier one exactly (the separator copy from the other robot).
template <int D>
std::size_t RemoveDuplicateSeparators(detail::RawRecords<D>* raw) {
  std::vector<detail::RawEdge<D>> kept;
  std::map<std::pair<std::uint64_t, std::uint64_t>, std::vector<std::size_t>> by_pair;
  std::size_t removed = 0;
  for (const detail::RawEdge<D>& e : raw->edges) {
    auto& same_pair = by_pair[{e.from, e.to}];
    const bool repeat = std::any_of(same_pair.begin(), same_pair.end(), [&](std::size_t k) {
      return kept[k].where.file != e.where.file &&
             IsApprox(kept[k].measurement, e.measurement, 1e-12) &&
             kept[k].information.isApprox(e.information, 1e-12);
    });
    if (repeat) {
      ++removed;
      continue;
    }
    same_pair.push_back(kept.size());
    kept.push_back(e);
  }
  raw->edges = std::move(kept);
  return removed;
}

template <int D>
Status CheckVertexOwners(const detail::RawRecords<D>& raw,
                         const std::map<const std::string*, RobotId>& robot_of_file) {
  for (const detail::RawVertex<D>& v : raw.vertices) {
    Result<KeyframeId> id = KeyframeFromGtsamSymbol(v.id);
    if (!id.ok()) return Status::ParseError(v.where.ToString() + ": " + id.status().message());
    const RobotId owner = robot_of_file.at(v.where.file);
    if (id->robot() != owner) {
      return Status::ParseError(
          fmt::format("{}: vertex {} belongs to robot {} but is in robot {}'s file",
                      v.where.ToString(),
                      v.id,
                      id->robot(),
                      owner));
    }
  }
  return Status::Ok();
}

template <int D>
Result<AnyPoseGraph> AssembleFolder(detail::G2oRecords* records,
                                    const std::map<const std::string*, RobotId>& robot_of_file,
                                    ReadReport* report) {
  detail::RawRecords<D>& raw = detail::RecordsOf<D>(*records);
  BDPGO_RETURN_IF_ERROR(CheckVertexOwners(raw, robot_of_file));
  report->duplicate_separators += RemoveDuplicateSeparators(&raw);
  Result<PoseGraph<D>> graph =
      detail::AssembleGraph<D>(raw, records->fixes, &KeyframeFromGtsamSymbol, report);
  if (!graph.ok()) return graph.status();
  return AnyPoseGraph(std::move(graph).value());
}

}  // namespace

bool IsMultiRobotFolder(const std::filesystem::path& dir) {
  std::error_code ec;
  return std::filesystem::is_directory(dir, ec) &&
         std::filesystem::is_regular_file(dir / "0.g2o", ec);
}

std::uint64_t GtsamSymbolKey(KeyframeId id) {
  return ((kFirstRobotLetter + id.robot()) << KeyframeId::kSequenceBits) | id.sequence();
}

Result<KeyframeId> KeyframeFromGtsamSymbol(std::uint64_t key) {
  const std::uint64_t letter = key >> KeyframeId::kSequenceBits;
  if (letter < kFirstRobotLetter || letter > 'z') {
    return Status::ParseError(
        fmt::format("key {} is not a GTSAM symbol with a robot letter a-z in its top byte", key));
  }
  return KeyframeId(static_cast<RobotId>(letter - kFirstRobotLetter),
                    key & KeyframeId::kMaxSequence);
}

Result<AnyPoseGraph> ReadMultiRobotFolder(const std::filesystem::path& dir,
                                          const ReadOptions& options,
                                          ReadReport* report) {
  ReadReport local_report;
  ReadReport* r = report != nullptr ? report : &local_report;
  const auto files = RobotFiles(dir);
  if (files.empty() || files.begin()->first != 0) {
    return Status::NotFound(fmt::format("{}: no 0.g2o, not a multi-robot folder", dir.string()));
  }
  if (files.rbegin()->first + 1 != files.size()) {
    RobotId expected = 0;
    for (const auto& [robot, path] : files) {
      if (robot != expected) break;
      ++expected;
    }
    return Status::NotFound(fmt::format(
        "{}: {}.g2o is missing (robots must be numbered 0..N-1)", dir.string(), expected));
  }
  std::list<std::string> names;  // stable addresses for the records' SourceLine
  std::map<const std::string*, RobotId> robot_of_file;
  detail::G2oRecords records;
  for (const auto& [robot, path] : files) {
    names.push_back(path.string());
    robot_of_file[&names.back()] = robot;
    std::ifstream in(path);
    if (!in) return Status::IoError(fmt::format("{}: cannot open for reading", path.string()));
    BDPGO_RETURN_IF_ERROR(detail::ParseRecords(in, names.back(), options, r, &records));
  }
  if (!records.dimension) {
    return Status::ParseError(
        fmt::format("{}: no vertex or edge records in any file", dir.string()));
  }
  Result<AnyPoseGraph> graph = *records.dimension == 2
                                   ? AssembleFolder<2>(&records, robot_of_file, r)
                                   : AssembleFolder<3>(&records, robot_of_file, r);
  if (graph.ok()) detail::AddWarnings(r);
  return graph;
}

}  // namespace bdpgo::io
