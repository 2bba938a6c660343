// What level selection knows of a view: a pinhole camera placed in double precision in the
// database frame. The viewer fills it from its OpenSceneGraph camera, a headless run from the
// simulated aircraft; both then select the same tiles.
#pragma once

#include "runtime/paging/geometry.h"

namespace fvss::paging {

struct ViewCamera {
  Vec3 position_m;            // the eye, database frame
  Vec3 forward{0, 1, 0};      // unit line of sight
  Vec3 up{0, 0, 1};           // unit, orthogonal to forward
  double vertical_fov_rad = 1.0;
  double aspect = 16.0 / 9.0;  // viewport width / height
  double viewport_height_px = 720;
  double near_m = 1;
  double far_m = 100000;

  // A tile whose geometric error is e metres at distance d projects to e * pixels_per_unit_slope() / d
  // pixels (small-angle projection onto the viewport's vertical axis).
  double pixels_per_unit_slope() const;
};

// The six planes of the camera's view volume.
Frustum view_frustum(const ViewCamera& camera);

// An axis-aligned cube of half-side radius_m around a point: "around the aircraft", every
// direction, for background prefetch.
Frustum box_around(const Vec3& centre_m, double radius_m);

// A camera at position_m looking along forward_m with up_hint roughly up (it is re-orthogonalised).
// Precondition: forward is not parallel to up_hint.
ViewCamera look_along(const Vec3& position_m, const Vec3& forward, const Vec3& up_hint,
                      double vertical_fov_rad, double aspect, double viewport_height_px);

}  // namespace fvss::paging
