// BC1 (DXT1) encoding of RGB texels, the pipeline's half of formats/bc1.h. Per 4x4 block: the
// colours' principal axis (power iteration on their covariance) gives the end colours, then two
// rounds of least-squares refinement of the end points for the chosen indices, keeping a round
// only when it lowers the block's squared error. Always the four-colour mode (opaque).
// Deterministic: the same texels give the same blocks.
#pragma once

#include <cstdint>
#include <span>
#include <vector>

namespace fvss::pipeline {

// `rgba`: width * height RGBA8 texels, row-major (alpha ignored). Edge blocks of extents that
// are not multiples of 4 repeat their last row/column. Returns formats::bc1_level_bytes(w, h).
std::vector<std::uint8_t> encode_bc1(std::span<const std::uint8_t> rgba, std::uint32_t width, std::uint32_t height);

}  // namespace fvss::pipeline
