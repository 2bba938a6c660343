#include "runtime/scene/camera_views.h"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace fvss::scene {
namespace {

constexpr double kPi = std::numbers::pi;

double wrap(double a) { return std::remainder(a, 2 * kPi); }

osg::Vec3d horizontal(double heading) { return osg::Vec3d(std::sin(heading), std::cos(heading), 0); }

CameraPose looking_at(const osg::Vec3d& eye, const osg::Vec3d& target, double fov, double near_m) {
  CameraPose p;
  p.eye = eye;
  p.forward = target - eye;
  if (p.forward.normalize() == 0) p.forward = osg::Vec3d(0, 1, 0);
  osg::Vec3d right = p.forward ^ osg::Vec3d(0, 0, 1);
  if (right.normalize() < 1e-6) right = osg::Vec3d(1, 0, 0);
  p.up = right ^ p.forward;
  p.vertical_fov = fov;
  p.near_m = near_m;
  return p;
}

}  // namespace

osg::Matrixd view_matrix(const CameraPose& p) { return osg::Matrixd::lookAt(p.eye, p.eye + p.forward, p.up); }

CameraPose pose_from_view(const osg::Matrixd& view) {
  osg::Vec3d eye, centre, up;
  view.getLookAt(eye, centre, up, 1.0);
  CameraPose p;
  p.eye = eye;
  p.forward = centre - eye;
  p.forward.normalize();
  p.up = up;
  p.up.normalize();
  return p;
}

double grid_heading(const osg::Quat& body_to_db) {
  const osg::Vec3d x = body_to_db * osg::Vec3d(1, 0, 0);
  return std::atan2(x.x(), x.y());
}

CameraPose ChaseCamera::update(const AircraftPlacement& a, double dt, double fov) {
  const double target = grid_heading(a.body_to_db);
  if (!initialised_) {
    heading_ = target;
    initialised_ = true;
  }
  heading_ = wrap(heading_ + wrap(target - heading_) * (1 - std::exp(-std::max(dt, 0.0) / 0.8)));
  const osg::Vec3d eye = a.position - horizontal(heading_) * distance_m_ + osg::Vec3d(0, 0, height_m_);
  // Aim a little above the aircraft so it sits below the middle of the picture, as in Fig. 7.
  return looking_at(eye, a.position + osg::Vec3d(0, 0, height_m_ * 0.45), fov, 1.0);
}

CameraPose cockpit_camera(const AircraftPlacement& a, const osg::Vec3d& eye_body, double fov) {
  constexpr double kLookDown = 6.0 * kPi / 180;
  const osg::Vec3d forward_body(std::cos(kLookDown), 0, std::sin(kLookDown));  // z down: below the axis
  const osg::Vec3d up_body(std::sin(kLookDown), 0, -std::cos(kLookDown));
  CameraPose p;
  p.eye = a.position + a.body_to_db * eye_body;
  p.forward = a.body_to_db * forward_body;
  p.up = a.body_to_db * up_body;
  p.vertical_fov = fov;
  p.near_m = 0.5;
  return p;
}

CameraPose tower_camera(const osg::Vec3d& tower_eye, const AircraftPlacement& a, double widest_fov) {
  constexpr double kAircraftSize_m = 10, kFraction = 0.125;
  const double distance = (a.position - tower_eye).length();
  const double fov = std::clamp(2 * std::atan(kAircraftSize_m / (2 * kFraction * std::max(distance, 1.0))),
                                0.5 * kPi / 180, widest_fov);
  return looking_at(tower_eye, a.position, fov, 2.0);
}

void FreeCamera::place(const CameraPose& p) {
  eye_ = p.eye;
  heading_ = std::atan2(p.forward.x(), p.forward.y());
  pitch_ = std::asin(std::clamp(p.forward.z(), -1.0, 1.0));
}

void FreeCamera::look(double yaw, double pitch) {
  heading_ = wrap(heading_ + yaw);
  pitch_ = std::clamp(pitch_ + pitch, -1.5, 1.5);
}

void FreeCamera::move(double forward, double right, double up) {
  const osg::Vec3d f(std::sin(heading_) * std::cos(pitch_), std::cos(heading_) * std::cos(pitch_), std::sin(pitch_));
  const osg::Vec3d r(std::cos(heading_), -std::sin(heading_), 0);
  eye_ += f * forward + r * right + osg::Vec3d(0, 0, up);
}

CameraPose FreeCamera::pose(double fov) const {
  const osg::Vec3d f(std::sin(heading_) * std::cos(pitch_), std::cos(heading_) * std::cos(pitch_), std::sin(pitch_));
  return looking_at(eye_, eye_ + f, fov, 1.0);
}

}  // namespace fvss::scene
