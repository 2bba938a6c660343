// Airfields and water painted into a tile's baked colours before they are compressed: runways
// dark asphalt, taxiways a lighter asphalt, aprons concrete, lakes and rivers water, each texel
// blended by the share of it a feature covers (4 x 4 samples a texel), the feature of highest
// precedence (feature_field.h) showing where they overlap. At the finest textures' 30 m texels
// a 45 m runway is a texel and a half: this gives the airfield its shape from the air; runway
// markings need texels of decimetres and are a model laid on the runway (runway_markings.h).
#pragma once

#include "pipeline/features/feature_field.h"
#include "pipeline/texture/rgba_image.h"
#include "pipeline/texture/terrain_texture.h"

namespace fvss::pipeline {

void paint_features(RgbaImage& image, const TileFootprint& tile, const FeatureField& features);

}  // namespace fvss::pipeline
