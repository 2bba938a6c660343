#include "runtime/scene/screen_capture.h"

#include <osgDB/WriteFile>

#include <system_error>

#include "formats/file_write.h"

namespace fvss::scene {

osg::ref_ptr<osg::Image> ScreenCapture::take() {
  osg::ref_ptr<osg::Image> image = image_;
  image_ = nullptr;
  return image;
}

void ScreenCapture::operator()(osg::RenderInfo& info) const {
  if (!armed_.exchange(false)) return;
  const osg::Viewport* vp = info.getCurrentCamera()->getViewport();
  osg::ref_ptr<osg::Image> image = new osg::Image;
  image->readPixels(static_cast<int>(vp->x()), static_cast<int>(vp->y()), static_cast<int>(vp->width()),
                    static_cast<int>(vp->height()), GL_RGB, GL_UNSIGNED_BYTE);
  image_ = image;
}

Status write_png(const osg::Image& image, const std::filesystem::path& path) {
  std::error_code ec;
  if (path.has_parent_path()) std::filesystem::create_directories(path.parent_path(), ec);
  const std::filesystem::path partial = formats::partial_path(path);  // the .png kept: osgDB picks by it
  if (!osgDB::writeImageFile(image, partial.string())) {
    std::filesystem::remove(partial, ec);
    return Error{"cannot write " + path.string() + " (PNG writer of OpenSceneGraph unavailable or the folder not writable)"};
  }
  std::filesystem::rename(partial, path, ec);
  if (ec) return Error{"cannot write " + path.string() + ": " + ec.message()};
  return Ok{};
}

}  // namespace fvss::scene
