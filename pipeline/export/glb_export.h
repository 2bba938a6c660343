// The glTF leg of database_export.h: one .glb per tile, y up (glTF's x = east, y = up, z =
// south), each tile a root node translated to its origin, its texture and the culture models
// its instances use embedded once, instances as nodes sharing those meshes; and tileset.json
// listing every tile with its file, bounds, error and children.
#pragma once

#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include "formats/manifest.h"
#include "formats/model.h"
#include "formats/result.h"
#include "formats/tile.h"
#include "pipeline/export/database_export.h"

namespace fvss::pipeline::exporting {

Status export_glb(const std::vector<formats::Tile>& tiles, const std::map<std::string, formats::Model>& models,
                  const formats::Manifest& manifest, const std::filesystem::path& out, ExportReport& report);

// PNG bytes of an RGBA8 image (rows bottom-up as the formats store them; PNG's go top-down).
std::vector<std::uint8_t> png_bytes(const std::vector<std::uint8_t>& rgba, std::uint32_t width, std::uint32_t height);

}  // namespace fvss::pipeline::exporting
