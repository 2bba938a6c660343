#include "runtime/paging/view.h"

#include <cassert>
#include <cmath>

namespace fvss::paging {

double ViewCamera::pixels_per_unit_slope() const {
  return viewport_height_px / (2.0 * std::tan(vertical_fov_rad / 2.0));
}

namespace {

// The plane through `point` whose inside is the side `inward` points to.
Plane plane_through(const Vec3& point, const Vec3& inward) {
  const Vec3 n = inward.normalized();
  return {n, -n.dot(point)};
}

}  // namespace

Frustum view_frustum(const ViewCamera& camera) {
  const Vec3 f = camera.forward.normalized();
  const Vec3 u = camera.up.normalized();
  const Vec3 r = f.cross(u);
  const double tan_v = std::tan(camera.vertical_fov_rad / 2.0);
  const double tan_h = tan_v * camera.aspect;
  const Vec3& eye = camera.position_m;
  // Side planes pass through the eye; their inward normals lean towards the line of sight.
  return Frustum{{
      plane_through(eye + f * camera.near_m, f),
      plane_through(eye + f * camera.far_m, f * -1.0),
      plane_through(eye, r * -1.0 + f * tan_h),  // right edge: inside is to the left
      plane_through(eye, r + f * tan_h),         // left edge
      plane_through(eye, u * -1.0 + f * tan_v),  // top edge
      plane_through(eye, u + f * tan_v),         // bottom edge
  }};
}

Frustum box_around(const Vec3& centre_m, double radius_m) {
  const Vec3 ex{1, 0, 0}, ey{0, 1, 0}, ez{0, 0, 1};
  return Frustum{{
      plane_through(centre_m - ex * radius_m, ex), plane_through(centre_m + ex * radius_m, ex * -1.0),
      plane_through(centre_m - ey * radius_m, ey), plane_through(centre_m + ey * radius_m, ey * -1.0),
      plane_through(centre_m - ez * radius_m, ez), plane_through(centre_m + ez * radius_m, ez * -1.0),
  }};
}

ViewCamera look_along(const Vec3& position_m, const Vec3& forward, const Vec3& up_hint,
                      double vertical_fov_rad, double aspect, double viewport_height_px) {
  const Vec3 f = forward.normalized();
  const Vec3 side = f.cross(up_hint);
  assert(side.length() > 1e-9 && "forward must not be parallel to up");
  ViewCamera camera;
  camera.position_m = position_m;
  camera.forward = f;
  camera.up = side.normalized().cross(f);
  camera.vertical_fov_rad = vertical_fov_rad;
  camera.aspect = aspect;
  camera.viewport_height_px = viewport_height_px;
  return camera;
}

}  // namespace fvss::paging
