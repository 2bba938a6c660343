// DB/input-digests.bin: what each finest tile was built from, so `fvss-db build --update DB`
// rebuilds only the tiles whose inputs changed (and their ancestors) and keeps the rest.
//
// A finest tile's digest is a 64-bit hash of the resampled samples in its half-open square
// (the grid's last row and column in the last tiles), made while the samples are resampled, in
// strips on any rank: each strip's hash is mixed with its number and the strips are summed, so
// the digest is the same whoever resampled which strip. The file also keeps each level's height
// step and skirt depth: tiles store heights in those steps, so when new data changes them
// (a new highest peak, say) every tile changes and an update rebuilds them all.
//
// Which tiles an update rebuilds (tiles_to_rebuild): a finest tile reads its posts with a
// one-post margin and the border lines it shares, so it is rebuilt when it or one of its eight
// neighbours changed; a coarser tile reads its posts with a margin of one of its posts, so it
// is rebuilt when a changed finest tile lies within that margin of its square. The update
// proves itself in tests/pipeline/distributed_build_test.cpp: byte for byte the database a full
// build of the new inputs gives.
#pragma once

#include <cstdint>
#include <span>
#include <vector>

#include "formats/result.h"
#include "formats/tile_key.h"
#include "pipeline/plan/quadtree_plan.h"

namespace fvss::pipeline {

inline constexpr const char* kInputDigestsFile = "input-digests.bin";

struct LevelSteps {
  double height_step_m = 0;
  double skirt_depth_m = 0;
  bool operator==(const LevelSteps&) const = default;
};

struct InputDigests {
  std::uint32_t columns = 0, rows = 0;  // finest tiles
  std::vector<LevelSteps> levels;
  std::vector<std::uint64_t> digests;   // row-major from the south, columns x rows
  std::uint64_t at(std::uint32_t x, std::uint32_t y) const { return digests[static_cast<std::size_t>(y) * columns + x]; }
};

// One strip's share of its tiles' digests (the samples of `rows` grid rows from `first_row`,
// `columns` per row), added into `digests` (columns x rows of finest tiles). Strips may be
// added from several threads at once: the hashing is the caller's thread's, each addition atomic.
void add_strip_digests(std::span<const float> samples, std::int64_t first_row, int rows, std::int64_t grid_columns,
                       std::int64_t strip, std::uint32_t tile_columns, std::uint32_t tile_rows,
                       std::vector<std::uint64_t>& digests);

std::vector<std::uint8_t> encode_input_digests(const InputDigests& digests);
Result<InputDigests> decode_input_digests(std::span<const std::uint8_t> bytes);

// Per key of `keys` (any levels of `plan`), whether an update from `before` to `after` must
// rebuild it. Both must be of the plan's finest grid.
std::vector<std::uint8_t> tiles_to_rebuild(const QuadtreePlan& plan, const InputDigests& before,
                                           const InputDigests& after, const std::vector<formats::TileKey>& keys,
                                           std::uint64_t& changed_finest);

}  // namespace fvss::pipeline
