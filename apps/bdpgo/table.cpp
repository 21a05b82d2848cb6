#include "table.hpp"

#include <fstream>

#include <fmt/format.h>

namespace bdpgo::cli {

void Table::AddRow(std::vector<nlohmann::json> cells) {
  BDPGO_ASSERT(cells.size() == columns_.size(), "one cell per column");
  rows_.push_back(std::move(cells));
}

std::string Table::Format(const nlohmann::json& cell, const Column& column) const {
  if (cell.is_string()) return cell.get<std::string>();
  if (cell.is_number_float()) {
    const double value = cell.get<double>();
    return column.precision < 0 ? fmt::format("{}", value)
                                : fmt::format("{:.{}f}", value, column.precision);
  }
  return cell.dump();
}

std::string Table::ToMarkdown() const {
  std::string out = "|";
  std::string rule = "|";
  for (const Column& c : columns_) {
    out += " " + c.header + " |";
    rule += "---|";
  }
  out += "\n" + rule + "\n";
  for (const auto& row : rows_) {
    out += "|";
    for (std::size_t k = 0; k < row.size(); ++k) out += " " + Format(row[k], columns_[k]) + " |";
    out += "\n";
  }
  return out;
}

std::string Table::ToCsv() const {
  std::string out;
  for (std::size_t k = 0; k < columns_.size(); ++k) out += (k > 0 ? "," : "") + columns_[k].key;
  out += "\n";
  for (const auto& row : rows_) {
    for (std::size_t k = 0; k < row.size(); ++k) {
      // Full precision in CSV: it is for programs.
      out += (k > 0 ? "," : "") + (row[k].is_string() ? row[k].get<std::string>() : row[k].dump());
    }
    out += "\n";
  }
  return out;
}

nlohmann::json Table::ToJson() const {
  nlohmann::json rows = nlohmann::json::array();
  for (const auto& row : rows_) {
    nlohmann::json object;
    for (std::size_t k = 0; k < row.size(); ++k) object[columns_[k].key] = row[k];
    rows.push_back(std::move(object));
  }
  return rows;
}

Status Table::WriteCsv(const std::string& path) const {
  std::ofstream out(path);
  if (!out) return Status::IoError(fmt::format("{}: cannot open for writing", path));
  out << ToCsv();
  return out ? Status::Ok() : Status::IoError(fmt::format("{}: write failed", path));
}

}  // namespace bdpgo::cli
