#include "runtime/scene/offscreen_render.h"

#include <osg/Camera>
#include <osg/GraphicsContext>
#include <osgViewer/Viewer>

#include <cstdlib>

namespace fvss::scene {
namespace {

// Reads the colour buffer once the frame is drawn, on the draw thread that owns the context.
class ReadPixels : public osg::Camera::DrawCallback {
 public:
  explicit ReadPixels(osg::Image* image) : image_(image) {}
  void operator()(osg::RenderInfo& info) const override {
    const osg::Viewport* vp = info.getCurrentCamera()->getViewport();
    image_->readPixels(static_cast<int>(vp->x()), static_cast<int>(vp->y()),
                       static_cast<int>(vp->width()), static_cast<int>(vp->height()), GL_RGBA,
                       GL_UNSIGNED_BYTE);
  }

 private:
  osg::ref_ptr<osg::Image> image_;
};

osg::ref_ptr<osg::GraphicsContext> create_context(int width, int height, bool pbuffer) {
  osg::ref_ptr<osg::GraphicsContext::Traits> traits = new osg::GraphicsContext::Traits;
  traits->width = width;
  traits->height = height;
  traits->pbuffer = pbuffer;
  traits->windowDecoration = false;
  traits->doubleBuffer = !pbuffer;
  traits->red = traits->green = traits->blue = traits->alpha = 8;
  traits->depth = 24;
  traits->readDISPLAY();
  traits->setUndefinedScreenDetailsToDefaultScreen();
  return osg::GraphicsContext::createGraphicsContext(traits.get());
}

}  // namespace

Result<osg::ref_ptr<osg::Image>> render_offscreen(osg::Node& scene, const OffscreenView& view) {
  if (!std::getenv("DISPLAY")) return Error{"no X display (DISPLAY is unset); run under Xvfb"};
  // An undecorated window first: Mesa's software rasteriser raises a (harmless but loud) X
  // BadMatch when the viewer swaps a pbuffer. The pbuffer remains for servers without windows.
  osg::ref_ptr<osg::GraphicsContext> gc = create_context(view.width_px, view.height_px, false);
  if (!gc) gc = create_context(view.width_px, view.height_px, true);
  if (!gc) return Error{"could not create an OpenGL context on display " + std::string(std::getenv("DISPLAY"))};

  osg::ref_ptr<osg::Image> image = new osg::Image;
  osgViewer::Viewer viewer;
  viewer.setThreadingModel(osgViewer::Viewer::SingleThreaded);
  viewer.setSceneData(&scene);
  osg::Camera* camera = viewer.getCamera();
  camera->setGraphicsContext(gc.get());
  camera->setViewport(0, 0, view.width_px, view.height_px);
  camera->setClearColor(view.clear_color);
  camera->setComputeNearFarMode(osg::CullSettings::DO_NOT_COMPUTE_NEAR_FAR);
  camera->setProjectionMatrix(view.projection);
  camera->setViewMatrix(view.view);
  const GLenum buffer = gc->getTraits()->doubleBuffer ? GL_BACK : GL_FRONT;
  camera->setDrawBuffer(buffer);
  camera->setReadBuffer(buffer);
  camera->setFinalDrawCallback(new ReadPixels(image.get()));
  viewer.realize();
  if (!viewer.isRealized()) return Error{"the OpenGL context could not be realized"};
  viewer.frame();
  if (!image->data()) return Error{"the rendered frame could not be read back"};
  return image;
}

}  // namespace fvss::scene
