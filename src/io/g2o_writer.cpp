#include <fstream>
#include <ostream>

#include <Eigen/Geometry>
#include <fmt/format.h>
#include <fmt/ostream.h>

#include <bdpgo/io/g2o.hpp>

namespace bdpgo::io {
namespace {

// 17 significant digits make every double round-trip exactly.
constexpr const char* kNumber = " {:.17g}";

template <int D>
void WritePose(const Pose<D>& pose, std::string* line);

template <>
void WritePose<2>(const Pose<2>& pose, std::string* line) {
  fmt::format_to(std::back_inserter(*line), kNumber, pose.translation().x());
  fmt::format_to(std::back_inserter(*line), kNumber, pose.translation().y());
  fmt::format_to(std::back_inserter(*line), kNumber, Angle(pose.rotation()));
}

template <>
void WritePose<3>(const Pose<3>& pose, std::string* line) {
  for (int k = 0; k < 3; ++k)
    fmt::format_to(std::back_inserter(*line), kNumber, pose.translation()(k));
  const Eigen::Quaterniond q(pose.rotation());
  for (double c : {q.x(), q.y(), q.z(), q.w()})
    fmt::format_to(std::back_inserter(*line), kNumber, c);
}

template <int D>
constexpr const char* kVertexTag = D == 2 ? "VERTEX_SE2" : "VERTEX_SE3:QUAT";
template <int D>
constexpr const char* kEdgeTag = D == 2 ? "EDGE_SE2" : "EDGE_SE3:QUAT";

}  // namespace

template <int D>
void WriteG2o(const PoseGraph<D>& graph, std::ostream& out) {
  std::string line;
  for (const Vertex<D>& v : graph.vertices()) {
    line = fmt::format("{} {}", kVertexTag<D>, v.id.raw());
    WritePose<D>(v.pose, &line);
    out << line << '\n';
  }
  for (const Edge<D>& e : graph.edges()) {
    line = fmt::format(
        "{} {} {}", kEdgeTag<D>, graph.vertex(e.from).id.raw(), graph.vertex(e.to).id.raw());
    WritePose<D>(e.measurement, &line);
    for (int r = 0; r < kTangentDim<D>; ++r) {
      for (int c = r; c < kTangentDim<D>; ++c) {
        fmt::format_to(std::back_inserter(line), kNumber, e.information(r, c));
      }
    }
    out << line << '\n';
  }
  for (const Vertex<D>& v : graph.vertices()) {
    if (v.fixed) out << "FIX " << v.id.raw() << '\n';
  }
}

template <int D>
Status WriteG2oFile(const PoseGraph<D>& graph, const std::filesystem::path& path) {
  std::ofstream out(path);
  if (!out) return Status::IoError(fmt::format("{}: cannot open for writing", path.string()));
  WriteG2o(graph, out);
  out.flush();
  if (!out) return Status::IoError(fmt::format("{}: write failed", path.string()));
  return Status::Ok();
}

Status WriteG2oFile(const AnyPoseGraph& graph, const std::filesystem::path& path) {
  return std::visit([&](const auto& g) { return WriteG2oFile(g, path); }, graph);
}

template void WriteG2o<2>(const PoseGraph<2>&, std::ostream&);
template void WriteG2o<3>(const PoseGraph<3>&, std::ostream&);
template Status WriteG2oFile<2>(const PoseGraph<2>&, const std::filesystem::path&);
template Status WriteG2oFile<3>(const PoseGraph<3>&, const std::filesystem::path&);

}  // namespace bdpgo::io
