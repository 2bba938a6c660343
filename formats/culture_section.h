// A tile's culture (buildings, trees), carried as the tile's extra section "CULT" (byte
// layout: formats/VISUAL-FORMATS.md): instances of shared model files. The section holds only
// references and transforms; each model file lives once under the database's models/ folder
// and any number of tiles refer to it (external references), so its geometry is loaded once.
#pragma once

#include <array>
#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include "formats/result.h"
#include "formats/tile.h"
#include "formats/tile_check.h"

namespace fvss::formats {

inline constexpr std::uint32_t kSectionCulture = fourcc("CULT");
inline constexpr std::uint16_t kCultureSectionVersion = 1;
inline constexpr std::size_t kMaxCultureModels = 256;
inline constexpr std::size_t kMaxCultureInstances = std::size_t{1} << 20;

enum class CultureKind : std::uint8_t { kBuilding = 0, kTree = 1 };

struct CultureModelRef {
  std::string path;  // relative to the database directory, under models/ ("models/house_a.fvm")
  CultureKind kind = CultureKind::kBuilding;
  float visibility_range_m = 0;  // instances farther from the eye than this are not drawn

  bool operator==(const CultureModelRef&) const = default;
};

struct CultureInstance {
  std::uint16_t model = 0;  // index into TileCulture::models
  // Tile-local position of the model's origin: x east and y north of the tile's south-west
  // corner, z the height above mean sea level (metres).
  std::array<float, 3> position_m{};
  float heading_rad = 0;  // about z (up), counter-clockwise seen from above; 0: model +x east
  std::array<float, 3> scale{1, 1, 1};  // along the model's own x, y, z

  bool operator==(const CultureInstance&) const = default;
};

struct TileCulture {
  std::vector<CultureModelRef> models;
  std::vector<CultureInstance> instances;

  bool operator==(const TileCulture&) const = default;
};

// Ok when 1..kMaxCultureModels models with safe paths under models/ and a positive finite range,
// at most kMaxCultureInstances instances, each naming a model, finite, with positive scales.
Status check_tile_culture(const TileCulture& culture);

// Precondition: check_tile_culture(culture) is Ok (asserted). Same culture, same bytes.
TileSection encode_culture_section(const TileCulture& culture);

// Bounds-checked against hostile bytes: sizes are checked before allocation, one error line.
Result<TileCulture> decode_culture_section(std::span<const std::uint8_t> bytes);

// The instance count a CULT section's header states (0 when the header is not a valid one),
// for memory budgets, without decoding.
std::size_t culture_section_instance_count(std::span<const std::uint8_t> bytes);

}  // namespace fvss::formats
