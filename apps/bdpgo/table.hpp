// A results table that prints as markdown, CSV and JSON from one definition of its columns, so the
// three outputs of a benchmark cannot disagree.
#pragma once

#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include <bdpgo/core/status.hpp>

namespace bdpgo::cli {

class Table {
 public:
  struct Column {
    std::string header;  // for people: "LM time s"
    std::string key;     // for CSV and JSON: "lm_time_s"
    int precision = -1;  // digits after the point for floating-point cells; −1: shortest exact
  };

  explicit Table(std::vector<Column> columns) : columns_(std::move(columns)) {}

  // One cell per column, in order.
  void AddRow(std::vector<nlohmann::json> cells);

  [[nodiscard]] std::string ToMarkdown() const;
  [[nodiscard]] std::string ToCsv() const;
  // An array with one object per row, keyed by the columns' keys.
  [[nodiscard]] nlohmann::json ToJson() const;
  Status WriteCsv(const std::string& path) const;

 private:
  [[nodiscard]] std::string Format(const nlohmann::json& cell, const Column& column) const;

  std::vector<Column> columns_;
  std::vector<std::vector<nlohmann::json>> rows_;
};

}  // namespace bdpgo::cli
