// Fixtures for the visual sections and the model file: small fixed values whose bytes are the
// golden files of their format versions, and random valid values for round trips and fuzz seeds.
#pragma once

#include <random>

#include "formats/culture_section.h"
#include "formats/model.h"
#include "formats/texture_section.h"

namespace fvss::test {

// An 8 x 8 BC1 texture (4 levels: 8, 4, 2, 1) with hand-picked blocks.
formats::TileTexture golden_texture();
// Two models, three instances.
formats::TileCulture golden_culture();
// Two nodes (a body and a propeller part), two levels of detail, one texture, two meshes.
formats::Model golden_model();

formats::TileTexture random_texture(std::mt19937& rng);
formats::TileCulture random_culture(std::mt19937& rng);
formats::Model random_model(std::mt19937& rng);

}  // namespace fvss::test
