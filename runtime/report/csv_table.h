// A table of numbers with named columns, written as CSV: one header line of column names
// (units in the names, e.g. "airspeed_m_s"), then one line per row, full double precision
// (%.10g) so plots and comparisons see what the model computed. Writing goes to a temporary
// file renamed into place, so a half-written table never looks complete.
#pragma once

#include <filesystem>
#include <span>
#include <string>
#include <vector>

#include "formats/result.h"

namespace fvss::report {

class CsvTable {
 public:
  explicit CsvTable(std::vector<std::string> columns);

  const std::vector<std::string>& columns() const { return columns_; }
  std::size_t row_count() const { return columns_.empty() ? 0 : values_.size() / columns_.size(); }
  // One value per column (asserted).
  void add_row(std::span<const double> row);
  double at(std::size_t row, std::size_t column) const { return values_[row * columns_.size() + column]; }
  // Index of a column by name, or -1.
  int column(const std::string& name) const;

  Status write(const std::filesystem::path& path) const;

 private:
  std::vector<std::string> columns_;
  std::vector<double> values_;
};


}  // namespace fvss::report
