// The paging camera of an OpenSceneGraph view: the eye and axes from the view matrix (double,
// so the eye keeps its precision far from the origin), the field of view, aspect and clip
// distances from a symmetric perspective projection.
#pragma once

#include <osg/Matrixd>

#include "formats/result.h"
#include "runtime/paging/view.h"

namespace fvss::terrain {

// Fails when `projection` is not a perspective projection. When OpenSceneGraph computes near
// and far itself, the projection's far is last frame's scene depth, not the visibility: set
// far_m of the result to the application's own view distance.
Result<paging::ViewCamera> view_camera(const osg::Matrixd& view, const osg::Matrixd& projection,
                                       double viewport_height_px);

}  // namespace fvss::terrain
