#include "runtime/terrain/osg_view.h"

#include <cmath>

namespace fvss::terrain {

Result<paging::ViewCamera> view_camera(const osg::Matrixd& view, const osg::Matrixd& projection,
                                       double viewport_height_px) {
  double fovy_deg = 0, aspect = 0, near_m = 0, far_m = 0;
  if (!projection.getPerspective(fovy_deg, aspect, near_m, far_m) || !(fovy_deg > 0) || !(aspect > 0))
    return Error{"the camera's projection is not a perspective projection"};
  const osg::Matrixd eye_to_world = osg::Matrixd::inverse(view);
  const osg::Vec3d eye = eye_to_world.getTrans();
  // In eye space the camera looks down -z with +y up.
  const osg::Vec3d forward = osg::Matrixd::transform3x3(osg::Vec3d(0, 0, -1), eye_to_world);
  const osg::Vec3d up = osg::Matrixd::transform3x3(osg::Vec3d(0, 1, 0), eye_to_world);
  paging::ViewCamera camera;
  camera.position_m = {eye.x(), eye.y(), eye.z()};
  camera.forward = paging::Vec3{forward.x(), forward.y(), forward.z()}.normalized();
  camera.up = paging::Vec3{up.x(), up.y(), up.z()}.normalized();
  camera.vertical_fov_rad = fovy_deg * M_PI / 180.0;
  camera.aspect = aspect;
  camera.viewport_height_px = viewport_height_px;
  camera.near_m = near_m;
  camera.far_m = far_m;
  return camera;
}

}  // namespace fvss::terrain
