// The structural rules every Tile obeys, shared by the encoder (the pipeline must not write a
// tile that breaks them) and the decoder (a file that decodes into a tile breaking them is
// rejected). Rules about the terrain itself (error within budget, shared borders) are the
// validator's, not these.
#pragma once

#include <cstdint>

#include "formats/result.h"
#include "formats/tile.h"

namespace fvss::formats {

// Section types are four ASCII characters, stored so the file spells them: fourcc("TEXR").
constexpr std::uint32_t fourcc(const char (&name)[5]) {
  return static_cast<std::uint32_t>(static_cast<unsigned char>(name[0])) |
         static_cast<std::uint32_t>(static_cast<unsigned char>(name[1])) << 8 |
         static_cast<std::uint32_t>(static_cast<unsigned char>(name[2])) << 16 |
         static_cast<std::uint32_t>(static_cast<unsigned char>(name[3])) << 24;
}

// The codec's own sections; an extra section may use any other type.
inline constexpr std::uint32_t kSectionVertices = fourcc("VERT");
inline constexpr std::uint32_t kSectionSurfaceIndices = fourcc("SURF");
inline constexpr std::uint32_t kSectionSkirtIndices = fourcc("SKRT");
bool is_core_section_type(std::uint32_t type);

// "VERT" for printable types, "0x00000007" otherwise: how errors name a section.
std::string section_type_name(std::uint32_t type);

inline constexpr std::size_t kMaxChildPaths = 4;
// Limits of one tile: far above what a tile of 1025 x 1025 posts could need, far below what
// would hurt a reader; with them a tile file stays well inside the 256 MiB a database file
// may have (formats/database.h).
inline constexpr std::uint32_t kMaxTileVertices = 1u << 22;
inline constexpr std::uint32_t kMaxTileIndices = 3u << 23;
inline constexpr std::size_t kMaxExtraSectionBytes = 128u << 20;  // all extra sections together
inline constexpr std::size_t kMaxExtraSections = 4096;

// Ok when: the counts are within the limits above; the key is valid; origin, spacings and heights are finite; sample_spacing_m and
// height_step_m are positive; post_step is a power of two; posts_per_side >= 2; errors are >= 0
// and min_height_m <= max_height_m; the surface counts fit the totals; index counts are whole
// triangles; every index names a vertex (surface triangles only surface vertices); every vertex's
// u/v lies inside the tile (0..(posts_per_side - 1) * post_step); at most 4 child paths, each a
// safe reference path; no extra section uses a core type.
Status check_tile(const Tile& tile);

// The surface is a height field over the whole square: no surface triangle is clockwise seen
// from above (folded over its neighbours; zero-area slivers are allowed) and the triangles'
// areas add up exactly to the tile's square, so with no folds there is neither a hole nor an
// overlap. Exact integer arithmetic on u/v. Not part of check_tile (decoding does not run it):
// it is the validator's, and the pipeline's test of its meshes. Precondition: check_tile is Ok.
Status check_surface_coverage(const Tile& tile);

}  // namespace fvss::formats
