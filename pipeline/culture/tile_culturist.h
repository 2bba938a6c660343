// The culture step of the database build: what the build calls once per finest-level tile
// (from any worker thread) to get the tile's CULT section, from a vector file when one is given
// and by the procedural rules otherwise, and the shared model files every section refers to,
// which the build writes once under the database's models/ folder.
//
// Culture is placed in the finest level's tiles only: they are the ones loaded near the eye,
// and the instances' own visibility ranges (a few km) are below a finest tile's reach.
#pragma once

#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "formats/manifest.h"
#include "formats/model.h"
#include "formats/result.h"
#include "formats/tile.h"
#include "pipeline/culture/culture_placement.h"
#include "pipeline/culture/vector_culture.h"

namespace fvss::pipeline {

// Procedural culture reads slopes from the finest posts and visits 30 m building cells over the
// whole tile: with posts coarser than this (ETOPO5's 9 km tiles span 2300 km) it places nothing,
// and only a vector file gives such a database culture.
inline constexpr double kMaxProceduralPostSpacing_m = 100;

struct CultureOptions {
  CultureRules rules;
  std::string city;          // "Name,LAT,LON" (degrees, WGS 84), empty: no city
  std::string vector_path;   // empty: procedural
  std::string vector_crs;    // empty: the file's own
};

class TileCulturist {
 public:
  static Result<std::unique_ptr<TileCulturist>> create(const CultureOptions& options, const formats::Frame& frame,
                                                       const FrameExtent& data);

  // nullopt when the tile holds no culture.
  std::optional<formats::TileSection> culture_section(const HeightGrid& heights, const TileFootprint& tile,
                                                      const GroundHeight& ground) const;
  std::optional<formats::TileCulture> culture(const HeightGrid& heights, const TileFootprint& tile,
                                              const GroundHeight& ground) const;

  const CultureRules& rules() const { return rules_; }
  std::size_t vector_features() const { return vector_ ? vector_->features.size() : 0; }

 private:
  TileCulturist() = default;
  CultureRules rules_;
  std::optional<VectorCulture> vector_;
};

// "Name,LAT,LON" in the frame; fails with one line on a malformed text.
Result<CityCentre> parse_city(const std::string& text, const formats::Frame& frame);

// Every shared culture model, optimised, with its path under the database ("models/house.fvm").
Result<std::vector<std::pair<std::string, formats::Model>>> shared_culture_models();

}  // namespace fvss::pipeline
