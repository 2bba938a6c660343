// Model textures from image files (PNG, JPEG, TGA, BMP, ... anything GDAL reads) or from bytes
// embedded in a model file: RGBA8 with row 0 at the bottom (formats/model.h), at most 4096
// texels a side (larger images are halved with a box filter until they fit).
#pragma once

#include <cstdint>
#include <span>
#include <string>

#include "formats/model.h"
#include "formats/result.h"

namespace fvss::pipeline {

Result<formats::ModelTexture> read_texture_file(const std::string& path);
// `name_hint` names the image in errors and its extension helps GDAL ("png", "jpg").
Result<formats::ModelTexture> read_texture_bytes(std::span<const std::uint8_t> bytes, const std::string& name_hint);

}  // namespace fvss::pipeline
