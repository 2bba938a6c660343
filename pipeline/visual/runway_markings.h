// Runway surfaces with their painted markings, as a model laid on each runway (a decal a few
// centimetres above the conformed terrain, whose texture is 30 m a texel at the finest level:
// too coarse for a stripe). The markings follow ICAO Annex 14, Volume I, chapter 5, for a
// precision instrument runway, scaled to the runway's width where the Annex gives a 45 m one:
//  - threshold: 6 m in, stripes 30 m long and 1.8 m wide, 12 across a 45 m width (6 a side of
//    a central gap), 1.8 m apart;
//  - designator: 12 m beyond the threshold stripes, digits 9 m long, from the feature's name
//    ("... 06/24": the first at the profile's first end) or else the true heading;
//  - centreline: 30 m stripes with 20 m gaps, 0.9 m wide, between the designators;
//  - aiming point: 400 m in, two stripes 60 m long and 10 m wide, inner edges 18 m apart;
//  - touchdown zone: pairs at 150, 300, 600, 750 and 900 m (3, 3, 2, 2, 1 stripes a side,
//    22.5 m long, 1.8 m wide, 1.5 m apart, inner edges 18 m apart), on runways of 2,400 m or more;
//  - side stripes: 0.9 m along both edges.
// The texture is the runway's asphalt with the markings, 128 texels across and 4096 along
// (0.35 m by 0.78 m on ZYTX's 45 x 3,200 m). The strip follows the runway's rule (its profile)
// in 50 m steps, 8 cm above it.
#pragma once

#include <array>
#include <optional>
#include <string>
#include <vector>

#include "formats/culture_section.h"
#include "formats/model.h"
#include "pipeline/features/feature_field.h"

namespace fvss::pipeline {

struct RunwayDecal {
  std::string path;  // under the database, "models/runway_0.fvm"
  // The strip and its material; its texture's pixels (2 MiB) are painted by decal_model when
  // the file is written, so a hundred runways do not hold 200 MiB through the build.
  formats::Model model;
  double length_m = 0, width_m = 0;  // along and across the marked surface
  std::array<int, 2> designators{};  // the first end's, then the far end's
  formats::FramePoint origin;  // the model's origin in the frame: the first end's centre
  double origin_z_m = 0;       // the rule there
  double heading_rad = 0;      // of the model's +x (along the runway), counter-clockwise from east
};

// One decal per runway of the field, in its order (the same in every call).
std::vector<RunwayDecal> runway_decals(const FeatureField& features);
// The decal's model with its markings painted: what its file holds.
formats::Model decal_model(const RunwayDecal& decal);

// The culture reference and instance of a decal for the tile whose south-west corner is given.
formats::CultureModelRef decal_reference(const RunwayDecal& decal);
formats::CultureInstance decal_instance(const RunwayDecal& decal, double tile_origin_x_m, double tile_origin_y_m,
                                        std::uint16_t model_index);

}  // namespace fvss::pipeline
