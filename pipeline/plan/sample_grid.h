// Finest-grid samples of a database, addressed by global integer sample (column, row), row 0
// at the south. Reads outside the stored grid are clamped to its edge: every tile, also one
// that hangs over the data's edge, has a sample at every finest-grid position it covers.
// Thread-safe: tiles are built (and checked) on several threads at once.
#pragma once

#include <cstdint>
#include <vector>

#include "formats/result.h"

namespace fvss::pipeline {

struct SampleBlock {
  std::int64_t first_column = 0;
  std::int64_t first_row = 0;
  int columns = 0;
  int rows = 0;
  std::vector<float> heights_m;  // row-major from the south row

  float at(std::int64_t column, std::int64_t row) const {
    return heights_m[static_cast<std::size_t>(row - first_row) * static_cast<std::size_t>(columns) +
                     static_cast<std::size_t>(column - first_column)];
  }
};

class SampleGrid {
 public:
  virtual ~SampleGrid() = default;
  // Fills `block` (its first_column, first_row, columns, rows set by the caller) with samples.
  virtual Status read(SampleBlock& block) const = 0;
};

// Convenience: a block of the given placement, read.
Result<SampleBlock> read_block(const SampleGrid& grid, std::int64_t first_column, std::int64_t first_row,
                               int columns, int rows);

}  // namespace fvss::pipeline
