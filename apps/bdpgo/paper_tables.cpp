#include "paper_tables.hpp"

#include <array>

namespace bdpgo::cli {
namespace {

struct Entry {
  std::string_view dataset;
  std::string_view method;
  PaperPartitionRow row;
};

constexpr std::array<Entry, 18> kTableI = {{
    {"Torus", "baseline", {26.91, 0.17, 0.30, std::nullopt}},
    {"Torus", "nofennel", {1.42, 0.09, 0.16, 1.9}},
    {"Torus", "proposed", {1.21, 0.08, 0.15, 1.9}},
    {"Grid", "baseline", {18.82, 0.54, 0.76, std::nullopt}},
    {"Grid", "nofennel", {1.31, 0.15, 0.25, 4.1}},
    {"Grid", "proposed", {1.21, 0.13, 0.23, 4.2}},
    {"Sphere", "baseline", {6.54, 0.38, 0.38, std::nullopt}},
    {"Sphere", "nofennel", {1.43, 0.29, 0.31, 1.7}},
    {"Sphere", "proposed", {1.30, 0.24, 0.26, 1.7}},
    {"Cubicle", "baseline", {64.74, 0.31, 0.46, std::nullopt}},
    {"Cubicle", "nofennel", {1.39, 0.10, 0.17, 2.4}},
    {"Cubicle", "proposed", {1.22, 0.08, 0.14, 2.5}},
    {"Intel", "baseline", {57.81, 0.11, 0.16, std::nullopt}},
    {"Intel", "nofennel", {2.63, 0.10, 0.18, 0.4}},
    {"Intel", "proposed", {1.39, 0.10, 0.19, 0.4}},
    {"Manhattan", "baseline", {82.96, 0.17, 0.29, std::nullopt}},
    {"Manhattan", "nofennel", {1.64, 0.08, 0.15, 1.2}},
    {"Manhattan", "proposed", {1.23, 0.07, 0.14, 1.3}},
}};

}  // namespace

std::optional<PaperPartitionRow> PaperTableI(std::string_view dataset, std::string_view method) {
  for (const Entry& e : kTableI) {
    if (e.dataset == dataset && e.method == method) return e.row;
  }
  return std::nullopt;
}

}  // namespace bdpgo::cli
