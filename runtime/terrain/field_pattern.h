// The terrain's detail texture: a seamless patchwork of farm fields, generated once at start-up
// (deterministic, no file), that the terrain shader lays over the baked tile texture where the
// ground is farmland. The baked texture carries the land cover at the tile's texel size (30 m
// and coarser); the pattern carries what a texel that size cannot: field strips tens of metres
// wide in blocks bounded by roads and tree rows, as the Liao plain looks from the air.
//
// Texels are crop albedos; the shader scales them by the baked texel's brightness (its hillshade
// and large-scale variation) and blends them over the baked colour by how much it is farmland.
#pragma once

#include <osg/Image>
#include <osg/ref_ptr>

namespace fvss::terrain {

// Metres of ground one repetition of the pattern covers; tile sides are not multiples of it,
// so the shader offsets each tile by its origin modulo this period.
inline constexpr double kFieldPatternPeriodM = 4096;

// texels_per_side x texels_per_side RGB8, tiling seamlessly in both directions.
osg::ref_ptr<osg::Image> make_field_pattern(int texels_per_side, unsigned seed);

}  // namespace fvss::terrain
