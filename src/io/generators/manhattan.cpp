#include <array>
#include <cmath>
#include <map>
#include <numbers>

#include <bdpgo/io/generators.hpp>

#include "io/generators/synthesis.hpp"

namespace bdpgo::io {
namespace {

using Cell = std::array<int, 2>;
constexpr std::array<Cell, 4> kHeadings = {{{1, 0}, {0, 1}, {-1, 0}, {0, -1}}};  // E, N, W, S

bool InCity(const Cell& c, int size) {
  return c[0] >= 0 && c[1] >= 0 && c[0] <= size && c[1] <= size;
}

// At a crossing: straight with probability ½, else left or right; never off the map, and a
// U-turn only at a dead end.
int ChooseHeading(const Cell& at, int heading, int city_size, Rng* rng) {
  const std::array<int, 3> preference =
      rng->Uniform() < 0.5
          ? std::array<int, 3>{0, 1, 3}
          : (rng->Uniform() < 0.5 ? std::array<int, 3>{1, 3, 0} : std::array<int, 3>{3, 1, 0});
  for (int turn : preference) {
    const int h = (heading + turn) % 4;
    const Cell next = {at[0] + kHeadings[h][0], at[1] + kHeadings[h][1]};
    if (InCity(next, city_size)) return h;
  }
  return (heading + 2) % 4;
}

}  // namespace

Status ManhattanOptions::Validate() const {
  BDPGO_RETURN_IF_ERROR(detail::CheckRange("poses", poses, 2, 1e8));
  BDPGO_RETURN_IF_ERROR(detail::CheckRange("block", block, 1, 1e6));
  BDPGO_RETURN_IF_ERROR(detail::CheckRange("city_size", city_size, block, 1e6));
  BDPGO_RETURN_IF_ERROR(
      detail::CheckRange("loop_closure_probability", loop_closure_probability, 0, 1));
  return noise.Validate();
}

Result<GeneratedDataset<2>> GenerateManhattan(const ManhattanOptions& options) {
  BDPGO_RETURN_IF_ERROR(options.Validate());
  Rng rng(options.seed);
  // Crossings are the points whose coordinates are both multiples of `block`; streets join them.
  const int city = options.city_size - options.city_size % options.block;
  Cell at = {0, 0};
  int heading = 0;
  std::map<Cell, VertexIndex> last_visit;
  std::vector<Pose<2>> truth;
  std::vector<detail::MeasuredPair> pairs;
  for (VertexIndex k = 0; k < static_cast<VertexIndex>(options.poses); ++k) {
    if (k > 0) {
      if (at[0] % options.block == 0 && at[1] % options.block == 0) {
        heading = ChooseHeading(at, heading, city, &rng);
      }
      at = {at[0] + kHeadings[heading][0], at[1] + kHeadings[heading][1]};
      pairs.push_back({k - 1, k});
    }
    truth.emplace_back(Rotation2(heading * std::numbers::pi / 2.0), Eigen::Vector2d(at[0], at[1]));
    const auto seen = last_visit.find(at);
    if (seen != last_visit.end() && seen->second + 1 < k &&
        rng.Uniform() < options.loop_closure_probability) {
      pairs.push_back({seen->second, k});
    }
    last_visit[at] = k;
  }
  return detail::Synthesize<2>(truth, std::move(pairs), options.noise, &rng);
}

}  // namespace bdpgo::io
