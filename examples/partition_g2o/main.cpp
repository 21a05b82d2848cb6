// Partitions a g2o file the way a swarm does: the vertices arrive one by one (in file order, as
// keyframes would), FENNEL places each, and the graph is repartitioned every few keyframes.
//   example_partition_g2o FILE.g2o [PARTS]
#include <cstdlib>
#include <iostream>
#include <variant>

#include <bdpgo/io/g2o.hpp>
#include <bdpgo/partition/incremental_partitioner.hpp>
#include <bdpgo/partition/metrics.hpp>

template <int D>
int Partition(const bdpgo::PoseGraph<D>& graph, std::size_t parts) {
  bdpgo::partition::IncrementalOptions options;
  options.num_parts = parts;
  if (const bdpgo::Status valid = options.Validate(); !valid.ok()) {
    std::cerr << valid.ToString() << '\n';
    return 2;
  }
  // Each vertex arrives with its edges to vertices that arrived before it.
  std::vector<std::vector<bdpgo::VertexIndex>> earlier(graph.num_vertices());
  for (const bdpgo::Edge<D>& e : graph.edges()) {
    earlier[std::max(e.from, e.to)].push_back(std::min(e.from, e.to));
  }
  bdpgo::partition::IncrementalPartitioner partitioner(options);
  for (bdpgo::VertexIndex v = 0; v < graph.num_vertices(); ++v) {
    // A single-robot dataset: the keyframes come from robots in turn, 20 at a time.
    const auto robot = static_cast<bdpgo::RobotId>((v / 20) % parts);
    partitioner.AddKeyframe(robot, earlier[v]);
  }
  const bdpgo::partition::PartitionMetrics metrics =
      bdpgo::partition::ComputeMetrics(partitioner.CurrentAdjacency(), partitioner.partition());
  std::cout << graph.num_vertices() << " vertices in " << metrics.parts_in_use << " parts: "
            << "largest " << metrics.largest_part << ", smallest " << metrics.smallest_part
            << ", imbalance " << metrics.imbalance << ", cut " << metrics.cut << ", volume "
            << metrics.volume << " (" << partitioner.statistics().repartitions
            << " repartitions)\n";
  return 0;
}

int main(int argc, char** argv) {
  if (argc < 2) {
    std::cerr << "usage: example_partition_g2o FILE.g2o [PARTS]\n";
    return 2;
  }
  const std::size_t parts = argc > 2 ? std::strtoul(argv[2], nullptr, 10) : 10;
  bdpgo::Result<bdpgo::AnyPoseGraph> graph = bdpgo::io::ReadG2oFile(argv[1]);
  if (!graph.ok()) {
    std::cerr << graph.status().ToString() << '\n';
    return 2;
  }
  return std::visit([&](const auto& g) { return Partition(g, parts); }, *graph);
}
