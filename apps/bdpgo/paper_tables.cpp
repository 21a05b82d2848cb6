#include "paper_tables.hpp"

#include <array>

namespace bdpgo::cli {
namespace {

template <typename Row>
struct Entry {
  std::string_view dataset;
  std::string_view method;
  Row row;
};

template <typename Row, std::size_t N>
std::optional<Row> Find(const std::array<Entry<Row>, N>& table,
                        std::string_view dataset,
                        std::string_view method) {
  for (const Entry<Row>& e : table) {
    if (e.dataset == dataset && e.method == method) return e.row;
  }
  return std::nullopt;
}

constexpr std::array<Entry<PaperPartitionRow>, 18> kTableI = {{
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

constexpr std::array<Entry<PaperDgsRow>, 18> kTableII = {{
    {"Torus", "baseline", {std::nullopt, 272.5, 47.0, 56.9, 11462.12, 37.59, 6466041}},
    {"Torus", "nofennel", {8.7, 113.8, 86.7, 44.6, 11947.34, 37.99, 1932129}},
    {"Torus", "proposed", {2.7, 90.6, 88.1, 35.6, 11618.69, 37.54, 1440603}},
    {"Grid", "baseline", {std::nullopt, 614.0, 47.4, 67.0, 318525.29, 118.94, 46983149}},
    {"Grid", "nofennel", {10.1, 443.7, 75.3, 54.6, 323180.48, 119.81, 11840985}},
    {"Grid", "proposed", {2.1, 299.3, 75.0, 42.3, 319925.99, 118.31, 6469528}},
    {"Sphere", "baseline", {std::nullopt, 352.5, 46.8, 98.4, 36803739.59, 58562.76, 2788266}},
    {"Sphere", "nofennel", {7.6, 186.2, 84.0, 100.2, 37199866.58, 112464.94, 1942471}},
    {"Sphere", "proposed", {2.8, 186.7, 85.1, 103.5, 36945114.72, 44052.36, 1529121}},
    {"Cubicle", "baseline", {std::nullopt, 133.5, 45.3, 32.6, 33846.0, 2.00, 4934576}},
    {"Cubicle", "nofennel", {9.9, 66.4, 79.9, 16.0, 34888.0, 1.61, 1081773}},
    {"Cubicle", "proposed", {2.6, 62.7, 79.6, 14.8, 33980.7, 1.57, 799251}},
    {"Intel", "baseline", {std::nullopt, 74.9, 32.7, 38.5, 10308.29, 0.25, 165259}},
    {"Intel", "nofennel", {8.6, 19.1, 71.7, 25.6, 11111.39, 0.22, 94970}},
    {"Intel", "proposed", {6.1, 13.4, 77.3, 18.7, 10887.91, 0.21, 62981}},
    {"Manhattan", "baseline", {std::nullopt, 216.6, 38.0, 66.7, 36638.00, 59.59, 4023810}},
    {"Manhattan", "nofennel", {8.5, 100.3, 85.4, 67.0, 39088.62, 1.24, 1557413}},
    {"Manhattan", "proposed", {3.4, 92.2, 86.7, 63.8, 37794.02, 1.21, 1279589}},
}};

constexpr std::array<Entry<PaperAsappRow>, 18> kTableIII = {{
    {"Torus", "baseline", {13.5, 11.06, 10.10, 60070885}},
    {"Torus", "nofennel", {82.1, 11.06, 9.76, 29527850}},
    {"Torus", "proposed", {82.7, 11.06, 9.76, 27052625}},
    {"Grid", "baseline", {11.8, 25.31, 23.72, 187145260}},
    {"Grid", "nofennel", {80.0, 25.31, 23.57, 63269096}},
    {"Grid", "proposed", {80.4, 25.31, 23.57, 56649352}},
    {"Sphere", "baseline", {26.1, 413.97, 98.28, 19546675}},
    {"Sphere", "nofennel", {79.9, 413.97, 97.19, 15276149}},
    {"Sphere", "proposed", {80.8, 413.97, 97.15, 12421322}},
    {"Cubicle", "baseline", {11.6, 2.80, 1.17, 88970937}},
    {"Cubicle", "nofennel", {80.1, 2.80, 0.99, 35216805}},
    {"Cubicle", "proposed", {79.7, 2.80, 0.99, 27999097}},
    {"Intel", "baseline", {31.1, 0.40, 0.28, 7378052}},
    {"Intel", "nofennel", {75.7, 0.40, 0.28, 8205536}},
    {"Intel", "proposed", {80.7, 0.40, 0.28, 8046855}},
    {"Manhattan", "baseline", {14.8, 48.86, 3.95, 50002552}},
    {"Manhattan", "nofennel", {81.8, 48.86, 3.79, 23948958}},
    {"Manhattan", "proposed", {83.3, 48.86, 3.79, 21740259}},
}};

}  // namespace

std::optional<PaperPartitionRow> PaperTableI(std::string_view dataset, std::string_view method) {
  return Find(kTableI, dataset, method);
}

std::optional<PaperDgsRow> PaperTableII(std::string_view dataset, std::string_view method) {
  return Find(kTableII, dataset, method);
}

std::optional<PaperAsappRow> PaperTableIII(std::string_view dataset, std::string_view method) {
  return Find(kTableIII, dataset, method);
}

}  // namespace bdpgo::cli
