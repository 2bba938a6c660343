// Which tiles hold data: a source's raster may cover only part of the data box (disjoint
// sources of a mosaic, a source turned against the frame), and no tile is built where no source
// reaches. The finest tiles are marked from the resampled posts; a coarser tile is covered when
// one of its four children is, so the quadtree stays connected.
#pragma once

#include <cstdint>
#include <vector>

#include "formats/manifest.h"
#include "formats/result.h"
#include "formats/tile_key.h"

namespace fvss::pipeline {

class TileCoverage {
 public:
  // No finest tile covered yet, on a grid of columns x rows finest tiles at `finest_level`.
  TileCoverage(int finest_level, std::uint32_t columns, std::uint32_t rows);
  // From a manifest's runs; fails when a run leaves the grid.
  static Result<TileCoverage> from_runs(int finest_level, std::uint32_t columns, std::uint32_t rows,
                                        const std::vector<formats::TileRun>& runs);

  void cover(std::uint32_t x, std::uint32_t y);  // a finest tile
  // Unites another coverage of the same grid into this one.
  void unite(const TileCoverage& other);

  bool covers(const formats::TileKey& key) const;
  std::uint64_t finest_count() const;
  std::vector<formats::TileRun> runs() const;

 private:
  bool finest(std::uint32_t x, std::uint32_t y) const { return cells_[static_cast<std::size_t>(y) * columns_ + x] != 0; }

  int finest_level_;
  std::uint32_t columns_, rows_;
  std::vector<std::uint8_t> cells_;  // finest tiles, row-major from the south
};

}  // namespace fvss::pipeline
