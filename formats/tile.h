// A decoded terrain tile: what the pipeline produces and the runtime draws. The codec
// (formats/tile_codec.h) turns it into one .fvt file and back, losslessly.
//
// Horizontal positions are exact integers on the database's finest sample grid: a vertex at
// (u, v) is at x = origin_x_m + u * sample_spacing_m, y = origin_y_m + v * sample_spacing_m
// (x east, y north, in the database's projected frame). A tile's own posts are every
// post_step-th sample (post_step = 2^(finest level - level)), so a coarse tile may still place a
// vertex on any finest sample when its own posts cannot hold the error budget. Heights are
// quantised integers: height = height_offset_m + q * height_step_m. The pipeline measures a
// tile's error on these quantised heights, so the recorded error includes quantisation.
#pragma once

#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "formats/tile_key.h"

namespace fvss::formats {

inline constexpr std::uint16_t kTileFormatVersion = 1;

struct MeshVertex {
  std::uint32_t u = 0;         // finest-grid sample column from the tile's west edge
  std::uint32_t v = 0;         // finest-grid sample row from the tile's south edge
  std::uint16_t height_q = 0;  // quantised height, see TileMesh::height_offset_m / height_step_m
  std::array<std::int8_t, 2> normal_oct{};  // unit normal from the DEM (formats/vertex_attributes.h)

  bool operator==(const MeshVertex&) const = default;
};
static_assert(sizeof(MeshVertex) == 12, "the vertex codec needs a multiple-of-4 stride");

struct TileMesh {
  double height_offset_m = 0;
  double height_step_m = 0;
  // Surface vertices first, then skirt vertices (each a copy of a border vertex, lowered).
  std::vector<MeshVertex> vertices;
  std::uint32_t surface_vertex_count = 0;
  // Triangle list, counter-clockwise seen from above: surface triangles first, then skirts.
  std::vector<std::uint32_t> indices;
  std::uint32_t surface_index_count = 0;

  bool operator==(const TileMesh&) const = default;
};

// An opaque section the codec carries without interpreting it (textures, culture, ...): new
// kinds of content are added as sections without breaking readers of older kinds.
struct TileSection {
  std::uint32_t type = 0;
  std::vector<std::uint8_t> bytes;

  bool operator==(const TileSection&) const = default;
};

// What a tile says about itself, apart from its contents: the fixed header of its file, what
// tools that walk a database (info, reference checks) read without decoding meshes, and what a
// pager keeps of a tile once its mesh has gone to the renderer and the ground field.
struct TileHeader {
  TileKey key;
  // South-west corner of the tile in the database frame (metres, double: placed exactly).
  double origin_x_m = 0;
  double origin_y_m = 0;
  double sample_spacing_m = 0;       // the finest level's post spacing: the unit of u and v
  std::uint32_t post_step = 1;       // finest samples per post of this tile's own grid
  std::uint16_t posts_per_side = 0;  // the tile's fixed grid is posts_per_side x posts_per_side
  float error_budget_m = 0;    // the level's budget
  float measured_error_m = 0;  // max |mesh - source| over every source sample the tile covers
  float min_height_m = 0;      // of the surface (skirts excluded)
  float max_height_m = 0;
  // External references: paths, relative to the database directory, of the child tile files
  // that exist (0 to 4; a child outside the data is absent).
  std::vector<std::string> child_paths;

  double post_spacing_m() const { return sample_spacing_m * post_step; }
  double size_m() const { return post_spacing_m() * (posts_per_side - 1); }
  bool operator==(const TileHeader&) const = default;
};

struct Tile : TileHeader {
  TileMesh mesh;
  std::vector<TileSection> extra_sections;

  bool operator==(const Tile&) const = default;
};

}  // namespace fvss::formats
