// Height grids and tiny GDAL files for the visual-content tests: analytic surfaces sampled on a
// tile's posts (with the one-post margin the build gives), and 8-bit imagery written on the fly.
#pragma once

#include <functional>
#include <string>

#include "pipeline/surface/elevation_surface.h"
#include "pipeline/texture/terrain_texture.h"

namespace fvss::test {

// posts x posts posts covering `tile` plus one post of margin on every side.
pipeline::HeightGrid sample_tile_grid(const pipeline::TileFootprint& tile, int posts,
                                      const std::function<double(double x_m, double y_m)>& height_m);

// An 8-bit RGB GeoTIFF in EPSG:4326 (longitude-first) covering [west, east] x [south, north],
// width x height pixels, each pixel coloured by colour(lon, lat) as 0xRRGGBB. `with_crs` false
// writes no CRS at all.
void write_geographic_rgb_tiff(const std::string& path, double west, double south, double east, double north,
                               int width, int height, const std::function<unsigned(double, double)>& colour,
                               bool with_crs = true);

}  // namespace fvss::test
