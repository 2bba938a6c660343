// Renders a scene graph once into an image, without a visible window: the basis of the
// screenshot and image tests. Needs an X display (OpenSceneGraph creates its pbuffer through
// GLX); under CI that display is Xvfb with Mesa's llvmpipe.
#pragma once

#include <osg/Image>
#include <osg/Matrixd>
#include <osg/Node>
#include <osg/Vec4>
#include <osg/ref_ptr>

#include "formats/result.h"

namespace fvss::scene {

struct OffscreenView {
  int width_px = 640;
  int height_px = 480;
  osg::Vec4 clear_color{0.f, 0.f, 0.f, 1.f};
  osg::Matrixd view;        // world to eye
  osg::Matrixd projection;  // eye to clip
};

// An RGBA, 8 bits a channel image, rows bottom to top as OpenGL reads them.
Result<osg::ref_ptr<osg::Image>> render_offscreen(osg::Node& scene, const OffscreenView& view);

}  // namespace fvss::scene
