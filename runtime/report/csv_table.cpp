#include "runtime/report/csv_table.h"

#include <cassert>
#include <cstdio>
#include <fstream>

#include "formats/file_write.h"

namespace fvss::report {

CsvTable::CsvTable(std::vector<std::string> columns) : columns_(std::move(columns)) {}

void CsvTable::add_row(std::span<const double> row) {
  assert(row.size() == columns_.size());
  values_.insert(values_.end(), row.begin(), row.end());
}

int CsvTable::column(const std::string& name) const {
  for (std::size_t i = 0; i < columns_.size(); ++i)
    if (columns_[i] == name) return static_cast<int>(i);
  return -1;
}

Status CsvTable::write(const std::filesystem::path& path) const {
  std::string text;
  text.reserve(values_.size() * 14 + 256);
  for (std::size_t i = 0; i < columns_.size(); ++i) text += (i ? "," : "") + columns_[i];
  text += '\n';
  char number[32];
  const std::size_t n = columns_.size();
  for (std::size_t r = 0; r < row_count(); ++r) {
    for (std::size_t c = 0; c < n; ++c) {
      std::snprintf(number, sizeof number, "%.10g", values_[r * n + c]);
      if (c) text += ',';
      text += number;
    }
    text += '\n';
  }
  return formats::write_file_atomically(path, text);
}

}  // namespace fvss::report
