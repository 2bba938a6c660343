// A tile's terrain texture, baked from the elevation: hypsometric tint (colour by height), slope
// shading (steep ground turns to rock) and a hillshade (Lambert, sun from the north-west at 45
// degrees, the cartographic convention), plus a faint ground pattern that follows the frame's
// coordinates so it is continuous across tiles and levels. Land cover on top: forest on slopes
// between 4 and 10 degrees (below the tree line, above the rock band), and, given the culture's
// building density, town fabric (grey roofs and concrete, with the street grid where texels are
// fine enough to show it) and villages where the culture places its buildings. What is left is
// farmland: the runtime lays its field pattern where the colour is bright green or tan.
//
// Texel grid: N x N texels whose outermost centres lie on the tile's edges (spacing size/(N-1)),
// so neighbouring tiles agree on their shared edge. With the build's 257-post tiles and N = 256
// a texel is 1.004 post spacings: each level's texels are as large as its posts and its error
// budget allows, and halve from one level to the next finer one.
#pragma once

#include <cstdint>
#include <functional>

#include "formats/result.h"
#include "formats/texture_section.h"
#include "pipeline/surface/elevation_surface.h"
#include "pipeline/texture/rgba_image.h"

namespace fvss::pipeline {

struct TextureOptions {
  std::uint32_t texels_per_side = 256;  // a power of two, 4..4096
  double sun_azimuth_deg = 315;         // clockwise from north
  double sun_elevation_deg = 45;
  // Buildings per km2 at a point of the frame (the procedural culture's rules); empty: no town.
  // Sampled on a lattice of 8 texels per tile and interpolated: it must vary smoothly.
  std::function<double(double x_m, double y_m)> built_up_per_km2;
};

// A tile's square in the database frame.
struct TileFootprint {
  double origin_x_m = 0;  // south-west corner
  double origin_y_m = 0;
  double size_m = 0;
};

// Where texel (i, j)'s centre lies: (origin + i * spacing, origin + j * spacing).
inline double texel_spacing_m(const TileFootprint& tile, std::uint32_t texels_per_side) {
  return tile.size_m / (texels_per_side - 1);
}

// `heights` must cover the tile (a margin of one post makes the edge normals exact); heights
// are sampled bilinearly. Fails when the grid does not cover the tile.
Result<RgbaImage> bake_terrain_colours(const HeightGrid& heights, const TileFootprint& tile,
                                       const TextureOptions& options);

// Mip chain (linear-light box filter) and BC1 of every level, placed on the tile as above.
formats::TileTexture compress_tile_texture(RgbaImage base, const TileFootprint& tile, formats::TextureOrigin origin);

}  // namespace fvss::pipeline
