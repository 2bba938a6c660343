// Reads a reference trajectory CSV (NASA check-case files): a header of column names, then
// rows of numbers. Test helper: failures are reported through gtest.
#pragma once

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

namespace fvss::test {

struct ReferenceCsv {
  std::map<std::string, std::vector<double>> columns;
  std::size_t rows = 0;
  const std::vector<double>& operator[](const std::string& name) const {
    static const std::vector<double> none;
    auto it = columns.find(name);
    EXPECT_NE(it, columns.end()) << "no column " << name;
    return it == columns.end() ? none : it->second;
  }
};

inline ReferenceCsv read_reference_csv(const std::filesystem::path& path) {
  ReferenceCsv csv;
  std::ifstream in(path);
  EXPECT_TRUE(in.good()) << path;
  std::string line;
  std::getline(in, line);
  std::vector<std::string> names;
  std::stringstream header(line);
  // A repeated name (sim_05 lists feVelocity_ft_s_Z twice) keeps its first column only.
  for (std::string n; std::getline(header, n, ',');) {
    for (const std::string& seen : names)
      if (seen == n) n.clear();
    names.push_back(n);
  }
  while (std::getline(in, line)) {
    std::stringstream row(line);
    std::size_t i = 0;
    for (std::string cell; std::getline(row, cell, ',') && i < names.size(); ++i)
      if (!names[i].empty()) csv.columns[names[i]].push_back(std::stod(cell));
    ++csv.rows;
  }
  return csv;
}

}  // namespace fvss::test
