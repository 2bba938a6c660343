#include "pipeline/model/texture_image.h"

#include <cpl_vsi.h>
#include <gdal.h>

#include <algorithm>
#include <atomic>
#include <vector>

#include "formats/model_codec.h"
#include "pipeline/ingest/gdal_session.h"

namespace fvss::pipeline {

namespace {

formats::ModelTexture halved(const formats::ModelTexture& t) {
  formats::ModelTexture h;
  h.name = t.name;
  h.repeat = t.repeat;
  h.width = std::max(1u, t.width / 2);
  h.height = std::max(1u, t.height / 2);
  h.rgba.resize(std::size_t{h.width} * h.height * 4);
  for (std::uint32_t y = 0; y < h.height; ++y)
    for (std::uint32_t x = 0; x < h.width; ++x)
      for (int c = 0; c < 4; ++c) {
        unsigned sum = 0;
        for (std::uint32_t dy = 0; dy < 2; ++dy)
          for (std::uint32_t dx = 0; dx < 2; ++dx) {
            const std::uint32_t sx = std::min(2 * x + dx, t.width - 1), sy = std::min(2 * y + dy, t.height - 1);
            sum += t.rgba[4 * (std::size_t{sy} * t.width + sx) + c];
          }
        h.rgba[4 * (std::size_t{y} * h.width + x) + c] = static_cast<std::uint8_t>((sum + 2) / 4);
      }
  return h;
}

Result<formats::ModelTexture> read_dataset(GDALDatasetH dataset, const std::string& name) {
  const int width = GDALGetRasterXSize(dataset), height = GDALGetRasterYSize(dataset);
  const int bands = GDALGetRasterCount(dataset);
  if (bands < 1 || bands > 4 || width <= 0 || height <= 0 || std::int64_t{width} * height > (std::int64_t{1} << 28))
    return Error{"texture " + name + " is not an image of 1 to 4 bands of a sane size"};
  formats::ModelTexture texture;
  texture.name = name.substr(0, formats::kMaxModelNameBytes);
  texture.width = static_cast<std::uint32_t>(width);
  texture.height = static_cast<std::uint32_t>(height);
  texture.rgba.assign(std::size_t{texture.width} * texture.height * 4, 255);
  std::vector<std::uint8_t> band(static_cast<std::size_t>(width) * height);
  for (int target = 0; target < 4; ++target) {
    // Grey: one band for r, g, b; grey + alpha: the second is alpha; RGB(A) as they come.
    int source = target + 1;
    if (bands <= 2) source = target < 3 ? 1 : (bands == 2 ? 2 : 0);
    else if (target == 3 && bands == 3) source = 0;
    if (source == 0) continue;
    if (GDALRasterIO(GDALGetRasterBand(dataset, source), GF_Read, 0, 0, width, height, band.data(), width, height,
                     GDT_Byte, 0, 0) != CE_None)
      return Error{"texture " + name + " could not be read: " + take_gdal_error()};
    // GDAL's first row is the top; the model's row 0 is the bottom (t = 0).
    for (int y = 0; y < height; ++y)
      for (int x = 0; x < width; ++x)
        texture.rgba[4 * (static_cast<std::size_t>(height - 1 - y) * width + x) + target] =
            band[static_cast<std::size_t>(y) * width + x];
  }
  while (texture.width > formats::kMaxModelTextureExtent || texture.height > formats::kMaxModelTextureExtent)
    texture = halved(texture);
  return texture;
}

}  // namespace

Result<formats::ModelTexture> read_texture_file(const std::string& path) {
  ensure_gdal_ready();
  GDALDatasetH dataset = GDALOpenEx(path.c_str(), GDAL_OF_RASTER | GDAL_OF_READONLY, nullptr, nullptr, nullptr);
  if (!dataset) return Error{"texture " + path + " is not an image GDAL can read"};
  auto texture = read_dataset(dataset, path.substr(path.find_last_of('/') + 1));
  GDALClose(dataset);
  return texture;
}

Result<formats::ModelTexture> read_texture_bytes(std::span<const std::uint8_t> bytes, const std::string& name_hint) {
  ensure_gdal_ready();
  static std::atomic<int> counter{0};
  const std::string path = "/vsimem/fvss_texture_" + std::to_string(counter++) + "_" + name_hint;
  VSILFILE* file = VSIFileFromMemBuffer(path.c_str(), const_cast<GByte*>(bytes.data()), bytes.size(), FALSE);
  if (!file) return Error{"embedded texture " + name_hint + " could not be staged"};
  VSIFCloseL(file);
  GDALDatasetH dataset = GDALOpenEx(path.c_str(), GDAL_OF_RASTER | GDAL_OF_READONLY, nullptr, nullptr, nullptr);
  Result<formats::ModelTexture> texture = Error{"embedded texture " + name_hint + " is not an image GDAL can read"};
  if (dataset) {
    texture = read_dataset(dataset, name_hint);
    GDALClose(dataset);
  }
  VSIUnlink(path.c_str());
  return texture;
}

}  // namespace fvss::pipeline
