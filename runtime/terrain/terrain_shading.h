// How the terrain's surface is shaded (GLSL 1.20 on the compatibility profile, so it reads
// OpenGL's light, light model and fog colour as the fixed-function rest of the scene sets them):
// the tile's baked texture (or its vertex tint when it has none), the field pattern's crops
// where the ground is farmland (green over blue in the baked colour: not water, rock, snow or
// town grey), as bright as the baked texel (its hillshade stays),
// the sun's diffuse light and the ambient per vertex, and the haze of runtime/scene/haze.h per
// fragment (optical depth along the line of sight from the eye's height to the fragment's).
//
// One shared StateSet for every tile's surface (state sorting draws them in one state); each
// tile's node carries its own uniforms (shade_tile). Culture under a tile keeps fixed function.
#pragma once

#include <osg/MatrixTransform>
#include <osg/StateSet>
#include <osg/Uniform>
#include <osg/ref_ptr>

#include "formats/tile.h"

namespace fvss::terrain {

// The program, the field pattern on texture unit 1 and the samplers. The haze uniform
// (scene::kHazeUniform) comes from the scene's root (scene::Environment).
osg::ref_ptr<osg::StateSet> make_surface_state();

// Puts a node from build_tile_node under `surface` with its own uniforms: where its south-west
// corner lies in the field pattern, and whether it draws its texture (attach_tile_visuals) or
// its vertex tint.
void shade_tile(osg::MatrixTransform& tile_node, const formats::TileHeader& tile, bool textured, osg::StateSet* surface);

}  // namespace fvss::terrain
