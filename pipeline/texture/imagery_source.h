// Imagery to drape over the terrain: any raster GDAL reads (GeoTIFF, JPEG/PNG with a world file,
// JPEG2000, ...), 8-bit grey, RGB or RGBA, in any CRS it declares, warped per tile onto the
// tile's texel grid in the database frame (bilinear when the imagery is coarser than a texel,
// averaging when it is finer, so coarse levels do not alias). Texels the imagery does not cover
// come back transparent, and the caller fills them with the baked colours.
//
// Thread-safe: each call borrows a dataset handle of its own from a small pool (GDAL handles
// are not shared between threads).
#pragma once

#include <memory>
#include <mutex>
#include <string>
#include <vector>

#include "formats/manifest.h"
#include "formats/result.h"
#include "pipeline/texture/rgba_image.h"
#include "pipeline/texture/terrain_texture.h"

namespace fvss::pipeline {

// A rectangle of the database frame (metres).
struct FrameExtent {
  double min_x_m = 0, min_y_m = 0, max_x_m = 0, max_y_m = 0;
};

class ImagerySource {
 public:
  // Fails with one line when the file is not a raster, declares no CRS, is not 8-bit, has no
  // usable bands, or does not overlap `database` (the data extent of the build).
  static Result<std::unique_ptr<ImagerySource>> open(const std::string& path, const formats::Frame& frame,
                                                     const FrameExtent& database);
  ~ImagerySource();
  ImagerySource(const ImagerySource&) = delete;
  ImagerySource& operator=(const ImagerySource&) = delete;

  // n x n texels whose centres are the tile's texel grid (terrain_texture.h), row 0 south.
  Result<RgbaImage> sample(const TileFootprint& tile, std::uint32_t n) const;

  const std::string& path() const { return path_; }
  // The imagery's footprint in the frame (the bounding box of its warped outline).
  const FrameExtent& extent() const { return extent_; }
  // The imagery's own pixel size in the frame (metres, geometric mean of both axes).
  double pixel_size_m() const { return pixel_size_m_; }

 private:
  ImagerySource() = default;
  void* borrow() const;
  void give_back(void* dataset) const;

  std::string path_;
  std::string frame_wkt_;
  FrameExtent extent_;
  double pixel_size_m_ = 0;
  int bands_ = 0;  // 1 grey, 3 RGB, 4 RGBA
  mutable std::mutex mutex_;
  mutable std::vector<void*> idle_;  // GDALDatasetH
};

}  // namespace fvss::pipeline
