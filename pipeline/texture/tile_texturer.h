// The texture step of the database build: what the build calls once per tile (from any worker
// thread) to get the tile's TEXR section. Baked from the elevation by default; with imagery,
// the imagery draped on the tile's texel grid, the baked colours filling where it has no data.
#pragma once

#include <memory>
#include <string>

#include "formats/manifest.h"
#include "formats/result.h"
#include "formats/tile.h"
#include "pipeline/surface/elevation_surface.h"
#include "pipeline/texture/imagery_source.h"
#include "pipeline/texture/terrain_texture.h"

namespace fvss::pipeline {

class TileTexturer {
 public:
  // `imagery_path` empty: baked only. Fails on bad options or imagery (imagery_source.h).
  static Result<std::unique_ptr<TileTexturer>> create(const TextureOptions& options, const std::string& imagery_path,
                                                      const formats::Frame& frame, const FrameExtent& data);

  // `heights`: the tile's posts with a margin (see bake_terrain_colours).
  Result<formats::TileSection> texture_section(const HeightGrid& heights, const TileFootprint& tile) const;
  Result<formats::TileTexture> texture(const HeightGrid& heights, const TileFootprint& tile) const;
  // The same in two steps, for a caller that paints over the colours before they are
  // compressed (the build's features: pipeline/visual/feature_paint.h).
  struct Colours {
    RgbaImage image;
    formats::TextureOrigin origin = formats::TextureOrigin::kBakedFromElevation;
  };
  Result<Colours> colours(const HeightGrid& heights, const TileFootprint& tile) const;
  formats::TileTexture compress(Colours colours, const TileFootprint& tile) const;

  const TextureOptions& options() const { return options_; }

 private:
  TileTexturer() = default;
  TextureOptions options_;
  std::unique_ptr<ImagerySource> imagery_;
};

}  // namespace fvss::pipeline
