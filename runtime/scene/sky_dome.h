// The sky dome: a hemisphere of vertex colours (horizon to zenith, brighter towards the sun) and
// the sun's disc, around the eye, drawn before everything else without depth so any geometry
// covers it. Its horizon ring has exactly the fog colour: fogged terrain meets the sky without
// a seam. Frame: database axes (x east, y north, z up); the caller keeps it centred on the eye.
#pragma once

#include <osg/MatrixTransform>
#include <osg/ref_ptr>

#include "runtime/scene/sky_colors.h"

namespace fvss::scene {

// `sun_direction` is a unit vector towards the sun, database axes; `radius_m` must lie inside
// the camera's far plane.
osg::ref_ptr<osg::MatrixTransform> make_sky_dome(const SkyColors& colors, const osg::Vec3& sun_direction,
                                                 float radius_m);

}  // namespace fvss::scene
