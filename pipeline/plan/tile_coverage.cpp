#include "pipeline/plan/tile_coverage.h"

#include <algorithm>
#include <string>

namespace fvss::pipeline {

TileCoverage::TileCoverage(int finest_level, std::uint32_t columns, std::uint32_t rows)
    : finest_level_(finest_level), columns_(columns), rows_(rows),
      cells_(static_cast<std::size_t>(columns) * rows, 0) {}

Result<TileCoverage> TileCoverage::from_runs(int finest_level, std::uint32_t columns, std::uint32_t rows,
                                             const std::vector<formats::TileRun>& runs) {
  TileCoverage c(finest_level, columns, rows);
  for (const formats::TileRun& r : runs) {
    if (r.y >= rows || r.x0 >= r.x1 || r.x1 > columns)
      return Error{"tile run [" + std::to_string(r.y) + ", " + std::to_string(r.x0) + ", " + std::to_string(r.x1) +
                   "] leaves the finest level's " + std::to_string(columns) + " x " + std::to_string(rows) + " tiles"};
    for (std::uint32_t x = r.x0; x < r.x1; ++x) c.cover(x, r.y);
  }
  return c;
}

void TileCoverage::cover(std::uint32_t x, std::uint32_t y) { cells_[static_cast<std::size_t>(y) * columns_ + x] = 1; }

void TileCoverage::unite(const TileCoverage& other) {
  for (std::size_t k = 0; k < cells_.size(); ++k) cells_[k] |= other.cells_[k];
}

// A tile of level L spans 2^(finest - L) finest tiles a side: covered when any of them is.
bool TileCoverage::covers(const formats::TileKey& key) const {
  if (key.level < 0 || key.level > finest_level_) return false;
  const int shift = finest_level_ - key.level;
  const std::uint64_t x0 = std::uint64_t{key.x} << shift, y0 = std::uint64_t{key.y} << shift;
  if (x0 >= columns_ || y0 >= rows_) return false;
  const std::uint64_t x1 = std::min<std::uint64_t>(x0 + (std::uint64_t{1} << shift), columns_);
  const std::uint64_t y1 = std::min<std::uint64_t>(y0 + (std::uint64_t{1} << shift), rows_);
  for (std::uint64_t y = y0; y < y1; ++y)
    for (std::uint64_t x = x0; x < x1; ++x)
      if (finest(static_cast<std::uint32_t>(x), static_cast<std::uint32_t>(y))) return true;
  return false;
}

std::uint64_t TileCoverage::finest_count() const {
  return static_cast<std::uint64_t>(std::count(cells_.begin(), cells_.end(), std::uint8_t{1}));
}

std::vector<formats::TileRun> TileCoverage::runs() const {
  std::vector<formats::TileRun> out;
  for (std::uint32_t y = 0; y < rows_; ++y)
    for (std::uint32_t x = 0; x < columns_; ++x) {
      if (!finest(x, y)) continue;
      if (!out.empty() && out.back().y == y && out.back().x1 == x) {
        ++out.back().x1;
      } else {
        out.push_back({y, x, x + 1});
      }
    }
  return out;
}

}  // namespace fvss::pipeline
