// Screenshots of what the viewer's camera shows, HUD included: arm() before a frame, and the
// camera's final draw callback (after the scene and the post-render HUD) reads the colour
// buffer on the draw thread. write_png() goes through a temporary file and a rename, so a
// half-written screenshot never looks complete.
#pragma once

#include <osg/Camera>
#include <osg/Image>
#include <osg/ref_ptr>

#include <atomic>
#include <filesystem>

#include "formats/result.h"

namespace fvss::scene {

class ScreenCapture : public osg::Camera::DrawCallback {
 public:
  void arm() { armed_ = true; }
  // The image of the last armed frame (RGB, rows bottom to top), or null before one was drawn.
  osg::ref_ptr<osg::Image> take();
  void operator()(osg::RenderInfo& info) const override;

 private:
  mutable std::atomic<bool> armed_{false};
  mutable osg::ref_ptr<osg::Image> image_;
};

Status write_png(const osg::Image& image, const std::filesystem::path& path);

}  // namespace fvss::scene
