#include <algorithm>
#include <array>
#include <charconv>
#include <cmath>
#include <fstream>
#include <sstream>
#include <unordered_map>

#include <Eigen/Cholesky>
#include <Eigen/Geometry>
#include <fmt/format.h>

#include <bdpgo/io/g2o.hpp>

#include "io/g2o_records.hpp"
#include "io/initial_values.hpp"

namespace bdpgo::io {
namespace detail {
namespace {

constexpr double kQuaternionNormTolerance = 1e-3;
constexpr double kSymmetryTolerance = 1e-9;

using Tokens = std::vector<std::string_view>;

// Splits a line at white space, dropping a trailing '#' comment.
Tokens Tokenize(std::string_view line) {
  Tokens tokens;
  std::size_t pos = 0;
  while (pos < line.size()) {
    while (pos < line.size() && std::isspace(static_cast<unsigned char>(line[pos]))) ++pos;
    if (pos >= line.size() || line[pos] == '#') break;
    std::size_t end = pos;
    while (end < line.size() && !std::isspace(static_cast<unsigned char>(line[end]))) ++end;
    tokens.push_back(line.substr(pos, end - pos));
    pos = end;
  }
  return tokens;
}

// Reads the fields of one record in order, producing messages that name the record and field.
class FieldReader {
 public:
  FieldReader(const Tokens& tokens, SourceLine where) : tokens_(tokens), where_(where) {}

  Status Id(std::string_view field, std::uint64_t* value) {
    std::string_view token;
    BDPGO_RETURN_IF_ERROR(Next(field, &token));
    const auto [end, ec] = std::from_chars(token.data(), token.data() + token.size(), *value);
    if (ec != std::errc() || end != token.data() + token.size()) {
      return Error(fmt::format(
          "field {} ({}) is not a non-negative integer id: '{}'", next_ - 1, field, token));
    }
    return Status::Ok();
  }

  Status Number(std::string_view field, double* value) {
    std::string_view token;
    BDPGO_RETURN_IF_ERROR(Next(field, &token));
    const char* first = token.data();
    if (*first == '+') ++first;  // from_chars rejects a leading '+', which C printf may write
    const auto [end, ec] = std::from_chars(first, token.data() + token.size(), *value);
    if (ec == std::errc::result_out_of_range) {
      return Error(fmt::format("field {} ({}) is out of range: '{}'", next_ - 1, field, token));
    }
    if (ec != std::errc() || end != token.data() + token.size()) {
      return Error(fmt::format("field {} ({}) is not a number: '{}'", next_ - 1, field, token));
    }
    if (!std::isfinite(*value)) {
      return Error(fmt::format("field {} ({}) is not finite: '{}'", next_ - 1, field, token));
    }
    return Status::Ok();
  }

  [[nodiscard]] std::size_t remaining() const { return tokens_.size() - next_; }

  Status ExpectEnd() const {
    if (remaining() == 0) return Status::Ok();
    return Error(fmt::format("unexpected extra field {}: '{}'", next_, tokens_[next_]));
  }

  [[nodiscard]] Status Error(std::string_view what) const {
    return Status::ParseError(fmt::format("{}: {}: {}", where_.ToString(), tokens_[0], what));
  }

 private:
  Status Next(std::string_view field, std::string_view* token) {
    if (next_ >= tokens_.size()) {
      return Error(fmt::format("missing field {} ({})", next_, field));
    }
    *token = tokens_[next_++];
    return Status::Ok();
  }

  const Tokens& tokens_;
  SourceLine where_;
  std::size_t next_ = 1;  // token 0 is the tag
};

template <int D>
Status ReadTranslation(FieldReader& reader, Vector<D>* t) {
  static constexpr std::array<const char*, 3> kNames = {"x", "y", "z"};
  for (int k = 0; k < D; ++k) BDPGO_RETURN_IF_ERROR(reader.Number(kNames[k], &(*t)(k)));
  return Status::Ok();
}

template <int D>
Status ReadRotation(FieldReader& reader, ReadReport* report, RotationMatrix<D>* rotation);

template <>
Status ReadRotation<2>(FieldReader& reader, ReadReport* /*report*/, RotationMatrix<2>* rotation) {
  double theta = 0.0;
  BDPGO_RETURN_IF_ERROR(reader.Number("theta", &theta));
  *rotation = Rotation2(theta);
  return Status::Ok();
}

template <>
Status ReadRotation<3>(FieldReader& reader, ReadReport* report, RotationMatrix<3>* rotation) {
  Eigen::Quaterniond q;
  BDPGO_RETURN_IF_ERROR(reader.Number("qx", &q.x()));
  BDPGO_RETURN_IF_ERROR(reader.Number("qy", &q.y()));
  BDPGO_RETURN_IF_ERROR(reader.Number("qz", &q.z()));
  BDPGO_RETURN_IF_ERROR(reader.Number("qw", &q.w()));
  const double norm = q.norm();
  if (std::abs(norm - 1.0) > kQuaternionNormTolerance) {
    return reader.Error(fmt::format(
        "quaternion norm {:.6g} is not 1 (tolerance {:g})", norm, kQuaternionNormTolerance));
  }
  if (norm != 1.0) ++report->renormalized_quaternions;
  q.coeffs() /= norm;
  *rotation = q.toRotationMatrix();
  return Status::Ok();
}

template <int D>
Status ReadPose(FieldReader& reader, ReadReport* report, Pose<D>* pose) {
  BDPGO_RETURN_IF_ERROR(ReadTranslation<D>(reader, &pose->mutable_translation()));
  return ReadRotation<D>(reader, report, &pose->mutable_rotation());
}

// Reads Ω's values, as an upper triangle or a full row-major matrix (which must be symmetric).
template <int D>
Status ReadInformationValues(FieldReader& reader, Information<D>* info) {
  constexpr int n = kTangentDim<D>;
  constexpr std::size_t kTriangle = n * (n + 1) / 2;
  constexpr std::size_t kFull = n * n;
  const std::size_t count = reader.remaining();
  if (count == kTriangle) {
    for (int r = 0; r < n; ++r) {
      for (int c = r; c < n; ++c) {
        BDPGO_RETURN_IF_ERROR(reader.Number("information", &(*info)(r, c)));
        (*info)(c, r) = (*info)(r, c);
      }
    }
    return Status::Ok();
  }
  if (count == kFull) {
    for (int r = 0; r < n; ++r) {
      for (int c = 0; c < n; ++c)
        BDPGO_RETURN_IF_ERROR(reader.Number("information", &(*info)(r, c)));
    }
    const double scale = std::max(1.0, info->cwiseAbs().maxCoeff());
    if ((*info - info->transpose()).cwiseAbs().maxCoeff() > kSymmetryTolerance * scale) {
      return reader.Error("information matrix is not symmetric");
    }
    return Status::Ok();
  }
  return reader.Error(
      fmt::format("expected {} information values (upper triangle) or {} (full matrix), found {}",
                  kTriangle,
                  kFull,
                  count));
}

// Keeps a positive definite Ω; otherwise, unless options.strict, keeps its translation and
// rotation blocks alone where those are positive definite, and counts the repair.
template <int D>
Status RequirePositiveDefinite(FieldReader& reader,
                               const ReadOptions& options,
                               ReadReport* report,
                               Information<D>* info) {
  if (info->llt().info() == Eigen::Success) return Status::Ok();
  Information<D> block_diagonal = Information<D>::Zero();
  block_diagonal.template topLeftCorner<D, D>() = info->template topLeftCorner<D, D>();
  constexpr int kRot = kRotationDim<D>;
  block_diagonal.template bottomRightCorner<kRot, kRot>() =
      info->template bottomRightCorner<kRot, kRot>();
  if (options.strict) {
    return reader.Error("information matrix is not positive definite (rejected by --strict)");
  }
  if (block_diagonal.llt().info() != Eigen::Success) {
    return reader.Error(
        "information matrix is not positive definite, not even its diagonal blocks");
  }
  *info = block_diagonal;
  ++report->repaired_information;
  return Status::Ok();
}

// Reads Ω and checks it.
template <int D>
Status ReadInformation(FieldReader& reader,
                       const ReadOptions& options,
                       ReadReport* report,
                       Information<D>* info) {
  BDPGO_RETURN_IF_ERROR(ReadInformationValues<D>(reader, info));
  return RequirePositiveDefinite<D>(reader, options, report, info);
}

template <int D>
Status ParseVertex(const Tokens& tokens, SourceLine where, ReadReport* report, RawRecords<D>* out) {
  FieldReader reader(tokens, where);
  RawVertex<D> vertex{where, 0, {}};
  BDPGO_RETURN_IF_ERROR(reader.Id("id", &vertex.id));
  BDPGO_RETURN_IF_ERROR(ReadPose<D>(reader, report, &vertex.pose));
  BDPGO_RETURN_IF_ERROR(reader.ExpectEnd());
  out->vertices.push_back(vertex);
  return Status::Ok();
}

template <int D>
Status ParseEdge(const Tokens& tokens,
                 SourceLine where,
                 const ReadOptions& options,
                 ReadReport* report,
                 RawRecords<D>* out) {
  FieldReader reader(tokens, where);
  RawEdge<D> edge{where, 0, 0, {}, Information<D>::Identity()};
  BDPGO_RETURN_IF_ERROR(reader.Id("from", &edge.from));
  BDPGO_RETURN_IF_ERROR(reader.Id("to", &edge.to));
  BDPGO_RETURN_IF_ERROR(ReadPose<D>(reader, report, &edge.measurement));
  BDPGO_RETURN_IF_ERROR(ReadInformation<D>(reader, options, report, &edge.information));
  if (edge.from == edge.to) return reader.Error(fmt::format("self-loop on vertex {}", edge.from));
  out->edges.push_back(edge);
  return Status::Ok();
}

Status ParseFix(const Tokens& tokens, SourceLine where, std::vector<RawFix>* fixes) {
  FieldReader reader(tokens, where);
  if (reader.remaining() == 0) return reader.Error("missing field 1 (id)");
  while (reader.remaining() > 0) {
    RawFix fix{where, 0};
    BDPGO_RETURN_IF_ERROR(reader.Id("id", &fix.id));
    fixes->push_back(fix);
  }
  return Status::Ok();
}

// Records the dimension of a pose record, rejecting a file that mixes 2D and 3D.
Status CheckDimension(int dimension, const Tokens& tokens, SourceLine where, G2oRecords* records) {
  if (!records->dimension) {
    records->dimension = dimension;
    records->first_pose_record = where;
    return Status::Ok();
  }
  if (*records->dimension == dimension) return Status::Ok();
  return Status::ParseError(fmt::format("{}: {}: a {}D record in a {}D graph (first record at {})",
                                        where.ToString(),
                                        tokens[0],
                                        dimension,
                                        *records->dimension,
                                        records->first_pose_record.ToString()));
}

Status ParseLine(const Tokens& tokens,
                 SourceLine where,
                 const ReadOptions& options,
                 ReadReport* report,
                 G2oRecords* records) {
  const std::string_view tag = tokens[0];
  if (tag == "VERTEX_SE2" || tag == "EDGE_SE2") {
    BDPGO_RETURN_IF_ERROR(CheckDimension(2, tokens, where, records));
    return tag == "VERTEX_SE2" ? ParseVertex<2>(tokens, where, report, &records->planar)
                               : ParseEdge<2>(tokens, where, options, report, &records->planar);
  }
  if (tag == "VERTEX_SE3:QUAT" || tag == "EDGE_SE3:QUAT") {
    BDPGO_RETURN_IF_ERROR(CheckDimension(3, tokens, where, records));
    return tag == "VERTEX_SE3:QUAT"
               ? ParseVertex<3>(tokens, where, report, &records->spatial)
               : ParseEdge<3>(tokens, where, options, report, &records->spatial);
  }
  if (tag == "FIX") return ParseFix(tokens, where, &records->fixes);
  // Scenario files are g2o files with their keyframe stream in SCENARIO_* records; as a dataset
  // they are their graph.
  if (tag.starts_with(kScenarioTagPrefix)) return Status::Ok();
  ++report->unknown_tag_lines;
  if (std::find(report->unknown_tags.begin(), report->unknown_tags.end(), tag) ==
      report->unknown_tags.end()) {
    report->unknown_tags.emplace_back(tag);
  }
  return Status::Ok();
}

// The vertices of an edge-only file: every id its edges name, in ascending order.
template <int D>
RawRecords<D> WithVerticesFromEdges(const RawRecords<D>& raw) {
  std::vector<std::uint64_t> ids;
  for (const RawEdge<D>& e : raw.edges) {
    ids.push_back(e.from);
    ids.push_back(e.to);
  }
  std::sort(ids.begin(), ids.end());
  ids.erase(std::unique(ids.begin(), ids.end()), ids.end());
  RawRecords<D> complete = raw;
  for (std::uint64_t id : ids) complete.vertices.push_back({raw.edges.front().where, id, {}});
  return complete;
}

}  // namespace

std::string SourceLine::ToString() const { return fmt::format("{}:{}", *file, line); }

Status ParseRecords(std::istream& in,
                    const std::string& file,
                    const ReadOptions& options,
                    ReadReport* report,
                    G2oRecords* records) {
  std::string line;
  std::size_t line_number = 0;
  while (std::getline(in, line)) {
    ++line_number;
    const Tokens tokens = Tokenize(line);
    if (tokens.empty()) continue;
    BDPGO_RETURN_IF_ERROR(ParseLine(tokens, {&file, line_number}, options, report, records));
  }
  if (in.bad()) return Status::IoError(fmt::format("{}: read failed", file));
  return Status::Ok();
}

namespace {

// The records' vertices, by their ids in the file.
template <int D>
using DefinedVertices = std::unordered_map<std::uint64_t, const RawVertex<D>*>;

// Adds the vertices, each id once, into *defined too.
template <int D>
Status AddRawVertices(const RawRecords<D>& records,
                      Result<KeyframeId> (*key_to_id)(std::uint64_t),
                      PoseGraph<D>* graph,
                      DefinedVertices<D>* defined) {
  for (const RawVertex<D>& v : records.vertices) {
    const auto [it, inserted] = defined->emplace(v.id, &v);
    if (!inserted) {
      return Status::ParseError(fmt::format("{}: duplicate vertex id {} (first defined at {})",
                                            v.where.ToString(),
                                            v.id,
                                            it->second->where.ToString()));
    }
    Result<KeyframeId> id = key_to_id(v.id);
    if (!id.ok()) return Status::ParseError(v.where.ToString() + ": " + id.status().message());
    BDPGO_RETURN_IF_ERROR(graph->AddVertex(*id, v.pose).status());
  }
  return Status::Ok();
}

// Adds the edges, each between defined vertices.
template <int D>
Status AddRawEdges(const RawRecords<D>& records,
                   const DefinedVertices<D>& defined,
                   Result<KeyframeId> (*key_to_id)(std::uint64_t),
                   PoseGraph<D>* graph) {
  for (const RawEdge<D>& e : records.edges) {
    for (std::uint64_t end : {e.from, e.to}) {
      if (!defined.contains(end)) {
        return Status::ParseError(
            fmt::format("{}: edge {} -> {} refers to vertex {}, which the file does not define",
                        e.where.ToString(),
                        e.from,
                        e.to,
                        end));
      }
    }
    Edge<D> edge;
    edge.from = *graph->FindVertex(*key_to_id(e.from));
    edge.to = *graph->FindVertex(*key_to_id(e.to));
    edge.measurement = e.measurement;
    edge.information = e.information;
    edge.kind = ClassifyEdge(graph->vertex(edge.from).id, graph->vertex(edge.to).id);
    BDPGO_RETURN_IF_ERROR(graph->AddEdge(edge).status());
  }
  return Status::Ok();
}

// Fixes the vertices the FIX records name, each a defined one.
template <int D>
Status ApplyFixes(const std::vector<RawFix>& fixes,
                  const DefinedVertices<D>& defined,
                  Result<KeyframeId> (*key_to_id)(std::uint64_t),
                  PoseGraph<D>* graph) {
  for (const RawFix& fix : fixes) {
    if (!defined.contains(fix.id)) {
      return Status::ParseError(fmt::format(
          "{}: FIX names vertex {}, which the file does not define", fix.where.ToString(), fix.id));
    }
    graph->SetFixed(*graph->FindVertex(*key_to_id(fix.id)), true);
  }
  return Status::Ok();
}

}  // namespace

template <int D>
Result<PoseGraph<D>> AssembleGraph(const RawRecords<D>& raw,
                                   const std::vector<RawFix>& fixes,
                                   Result<KeyframeId> (*key_to_id)(std::uint64_t),
                                   ReadReport* report) {
  const bool edge_only = raw.vertices.empty();
  const RawRecords<D> records = edge_only ? WithVerticesFromEdges(raw) : raw;
  PoseGraph<D> graph;
  DefinedVertices<D> defined;
  BDPGO_RETURN_IF_ERROR(AddRawVertices(records, key_to_id, &graph, &defined));
  BDPGO_RETURN_IF_ERROR(AddRawEdges(records, defined, key_to_id, &graph));
  BDPGO_RETURN_IF_ERROR(ApplyFixes(fixes, defined, key_to_id, &graph));
  if (edge_only) {
    ComposeInitialValues(&graph);
    report->composed_initial_values = true;
  }
  return graph;
}

void AddWarnings(ReadReport* report) {
  if (report->unknown_tag_lines > 0) {
    std::string tags;
    for (const std::string& tag : report->unknown_tags) tags += (tags.empty() ? "" : ", ") + tag;
    report->warnings.push_back(fmt::format(
        "skipped {} record(s) with unknown tags ({})", report->unknown_tag_lines, tags));
  }
  if (report->repaired_information > 0) {
    report->warnings.push_back(fmt::format(
        "{} information matrix(es) were not positive definite; kept their translation and rotation "
        "blocks and dropped the cross terms (use --strict to reject instead)",
        report->repaired_information));
  }
  if (report->duplicate_separators > 0) {
    report->warnings.push_back(
        fmt::format("merged {} separator edge(s) listed by both of their robots",
                    report->duplicate_separators));
  }
}

template Result<PoseGraph<2>> AssembleGraph<2>(const RawRecords<2>&,
                                               const std::vector<RawFix>&,
                                               Result<KeyframeId> (*)(std::uint64_t),
                                               ReadReport*);
template Result<PoseGraph<3>> AssembleGraph<3>(const RawRecords<3>&,
                                               const std::vector<RawFix>&,
                                               Result<KeyframeId> (*)(std::uint64_t),
                                               ReadReport*);

}  // namespace detail

namespace {

Result<KeyframeId> PlainKey(std::uint64_t key) { return KeyframeId::FromRaw(key); }

template <int D>
Result<AnyPoseGraph> AssembleAs(detail::G2oRecords& records, ReadReport* report) {
  Result<PoseGraph<D>> graph =
      detail::AssembleGraph<D>(detail::RecordsOf<D>(records), records.fixes, &PlainKey, report);
  if (!graph.ok()) return graph.status();
  detail::AddWarnings(report);
  return AnyPoseGraph(std::move(graph).value());
}

Result<AnyPoseGraph> Assemble(detail::G2oRecords& records,
                              const std::string& source,
                              ReadReport* report) {
  if (!records.dimension) {
    return Status::ParseError(fmt::format("{}: no vertex or edge records", source));
  }
  return *records.dimension == 2 ? AssembleAs<2>(records, report) : AssembleAs<3>(records, report);
}

Result<AnyPoseGraph> ParseStream(std::istream& in,
                                 const std::string& source,
                                 const ReadOptions& options,
                                 ReadReport* report) {
  ReadReport local_report;
  ReadReport* r = report != nullptr ? report : &local_report;
  detail::G2oRecords records;
  BDPGO_RETURN_IF_ERROR(detail::ParseRecords(in, source, options, r, &records));
  return Assemble(records, source, r);
}

}  // namespace

Result<AnyPoseGraph> ReadG2oFile(const std::filesystem::path& path,
                                 const ReadOptions& options,
                                 ReadReport* report) {
  std::ifstream in(path);
  if (!in) return Status::IoError(fmt::format("{}: cannot open for reading", path.string()));
  return ParseStream(in, path.string(), options, report);
}

Result<AnyPoseGraph> ParseG2o(std::string_view text,
                              std::string_view source_name,
                              const ReadOptions& options,
                              ReadReport* report) {
  std::istringstream in{std::string(text)};
  return ParseStream(in, std::string(source_name), options, report);
}

}  // namespace bdpgo::io
