#include "pipeline/plan/sample_grid.h"

namespace fvss::pipeline {

Result<SampleBlock> read_block(const SampleGrid& grid, std::int64_t first_column, std::int64_t first_row,
                               int columns, int rows) {
  SampleBlock block{first_column, first_row, columns, rows, {}};
  if (Status s = grid.read(block); !s) return s.take_error();
  return block;
}

}  // namespace fvss::pipeline
