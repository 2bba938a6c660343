// The visual-content step of the database build, per tile: its texture (every level) and its
// culture (the finest level), added as the tile's TEXR and CULT sections; and, once per build,
// the shared model files under DB/models/ that culture sections refer to, with the default
// Kitty Hawk 500 (models/kitty_hawk_500.fvm) for the viewer.
#pragma once

#include <cstdint>
#include <span>
#include <string>

#include "formats/result.h"
#include "formats/tile.h"
#include "pipeline/culture/tile_culturist.h"
#include "pipeline/features/feature_field.h"
#include "pipeline/surface/elevation_surface.h"
#include "pipeline/texture/tile_texturer.h"
#include "pipeline/visual/runway_markings.h"

namespace fvss::pipeline {

struct TileVisuals {
  const TileTexturer* texturer = nullptr;    // null: no textures
  const TileCulturist* culturist = nullptr;  // null: no culture
  // The default aircraft's file as optimised when fvss-db was compiled (its level-of-detail
  // error bounds are half a second of work); empty: optimise it during the build.
  std::span<const std::uint8_t> default_aircraft_fvm;
  // Airfields and water (null: none): painted into the textures (feature_paint.h), and culture
  // keeps off them and their transition bands.
  const FeatureField* features = nullptr;
  // Their runways' marked surfaces (runway_markings.h): written by write_runway_decal, each an
  // instance of the finest tile holding its first end. Null: none.
  const std::vector<RunwayDecal>* runway_decals = nullptr;
};

inline constexpr const char* kDefaultAircraftModel = "models/kitty_hawk_500.fvm";

// `posts`: the tile's own posts with a one-post margin (the grid its mesh was made from).
// Culture stands on the tile's mesh (formats::TileHeightField, exact on what is drawn).
Status add_tile_visuals(formats::Tile& tile, const HeightGrid& posts, int finest_level, const TileVisuals& visuals);

// Writes every shared culture model and the default aircraft under `database_dir`/models/
// (whole files or none). Deterministic: the same build writes the same bytes.
Status write_shared_models(const std::string& database_dir, const TileVisuals& visuals);

// A runway's decal model under `database_dir` (its path in the decal), whole or not at all.
Status write_runway_decal(const std::string& database_dir, const RunwayDecal& decal);

// The options of the visual step as the manifest records them.
std::string describe_visuals(const TileVisuals& visuals, const std::string& imagery, const CultureOptions& culture);

}  // namespace fvss::pipeline
