// Tiles for the formats tests, benchmarks and fuzz seeds: a hand-built golden tile, realistic
// terrain tiles shaped like the pipeline's (a simplified post grid with skirts, GPU-ordered) and
// random valid tiles.
#pragma once

#include <cstdint>
#include <random>
#include <string>

#include "formats/tile.h"

namespace fvss::test {

// Small and fixed forever: its bytes are the golden file of tile format version 1.
formats::Tile golden_tile();

// A terrain tile of posts x posts posts (2^k + 1; fractal heights, seeded), simplified to about
// `target_triangles` surface triangles by an RTIN (rtin_fixture.h), plus skirts, with the
// vertex and index order optimised by meshoptimizer as the pipeline does. post_step 1: a
// finest-level tile.
formats::Tile terrain_tile(int posts, std::size_t target_triangles, std::uint32_t seed);

// A valid tile with random everything: sizes, vertices, triangles (degenerate ones too), child
// paths and extra sections. Small (up to a few hundred vertices) so many can be tried.
formats::Tile random_tile(std::mt19937& rng);

}  // namespace fvss::test

namespace fvss::test {

// The first field in which two tiles differ ("mesh.indices[12]: 5 vs 7"), or "" when equal: a
// readable failure message for round-trip tests.
std::string tile_difference(const formats::Tile& a, const formats::Tile& b);

}  // namespace fvss::test
