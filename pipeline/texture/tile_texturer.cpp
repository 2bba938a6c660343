#include "pipeline/texture/tile_texturer.h"

#include <bit>

namespace fvss::pipeline {

Result<std::unique_ptr<TileTexturer>> TileTexturer::create(const TextureOptions& options,
                                                           const std::string& imagery_path,
                                                           const formats::Frame& frame, const FrameExtent& data) {
  const std::uint32_t n = options.texels_per_side;
  if (n < 4 || n > formats::kMaxTextureExtent || !std::has_single_bit(n))
    return Error{"--texture-size " + std::to_string(n) + " is not a power of two in 4.." +
                 std::to_string(formats::kMaxTextureExtent)};
  std::unique_ptr<TileTexturer> texturer(new TileTexturer);
  texturer->options_ = options;
  if (!imagery_path.empty()) {
    auto imagery = ImagerySource::open(imagery_path, frame, data);
    if (!imagery) return imagery.take_error();
    texturer->imagery_ = std::move(*imagery);
  }
  return texturer;
}

Result<formats::TileTexture> TileTexturer::texture(const HeightGrid& heights, const TileFootprint& tile) const {
  auto made = colours(heights, tile);
  if (!made) return made.take_error();
  return compress(std::move(*made), tile);
}

formats::TileTexture TileTexturer::compress(Colours colours, const TileFootprint& tile) const {
  return compress_tile_texture(std::move(colours.image), tile, colours.origin);
}

Result<TileTexturer::Colours> TileTexturer::colours(const HeightGrid& heights, const TileFootprint& tile) const {
  auto baked = bake_terrain_colours(heights, tile, options_);
  if (!baked) return baked.take_error();
  formats::TextureOrigin origin = formats::TextureOrigin::kBakedFromElevation;
  if (imagery_) {
    auto draped = imagery_->sample(tile, options_.texels_per_side);
    if (!draped) return draped.take_error();
    bool covered = false;
    for (std::size_t t = 0; t < baked->texels.size(); t += 4) {
      const unsigned alpha = draped->texels[t + 3];
      covered = covered || alpha > 0;
      for (int ch = 0; ch < 3; ++ch)
        baked->texels[t + ch] =
            static_cast<std::uint8_t>((draped->texels[t + ch] * alpha + baked->texels[t + ch] * (255 - alpha) + 127) / 255);
    }
    if (covered) origin = formats::TextureOrigin::kDrapedImagery;
  }
  return Colours{std::move(*baked), origin};
}

Result<formats::TileSection> TileTexturer::texture_section(const HeightGrid& heights, const TileFootprint& tile) const {
  auto built = texture(heights, tile);
  if (!built) return built.take_error();
  return formats::encode_texture_section(*built);
}

}  // namespace fvss::pipeline
