// The four views of the flight, as camera poses in the database frame (double precision):
//   chase    behind and above the aircraft along its (smoothed) heading, horizon level (Fig. 7)
//   cockpit  from the pilot's eye, turning with the aircraft (Fig. 8)
//   tower    a fixed eye on the ground tracking the aircraft, zooming with distance
//   free     an eye the user flies around with the mouse
#pragma once

#include <osg/Matrixd>
#include <osg/Quat>
#include <osg/Vec3d>

namespace fvss::scene {

struct AircraftPlacement {
  osg::Vec3d position;  // reference point, database frame
  osg::Quat body_to_db; // body axes (x forward, y right, z down) into database axes
};

struct CameraPose {
  osg::Vec3d eye;
  osg::Vec3d forward{0, 1, 0};  // unit
  osg::Vec3d up{0, 0, 1};       // unit, orthogonal to forward
  double vertical_fov = 0.785;  // rad
  double near_m = 1;
};

osg::Matrixd view_matrix(const CameraPose& pose);
// A view matrix back to a pose (eye, forward, up); the field of view is left at its default.
CameraPose pose_from_view(const osg::Matrixd& view);

// Heading of the body x axis in the database frame, rad clockwise from +y (grid north).
double grid_heading(const osg::Quat& body_to_db);

class ChaseCamera {
 public:
  ChaseCamera(double distance_m, double height_m) : distance_m_(distance_m), height_m_(height_m) {}
  // Follows the heading with a lag (time constant 0.8 s) so turns are seen from a little outside.
  CameraPose update(const AircraftPlacement& aircraft, double dt, double vertical_fov);
  void reset() { initialised_ = false; }

 private:
  double distance_m_, height_m_;
  double heading_ = 0;
  bool initialised_ = false;
};

// `eye_body`: the pilot's eye from the reference point, body axes. Looks 6 degrees below the
// body axis, over the glare shield, as a seated pilot does.
CameraPose cockpit_camera(const AircraftPlacement& aircraft, const osg::Vec3d& eye_body, double vertical_fov);

// The field of view narrows with distance so the aircraft keeps about 1/8 of the screen's
// height, never wider than `widest_fov`.
CameraPose tower_camera(const osg::Vec3d& tower_eye, const AircraftPlacement& aircraft, double widest_fov);

class FreeCamera {
 public:
  void place(const CameraPose& pose);
  void look(double yaw_delta, double pitch_delta);      // rad, right and up positive
  void move(double forward_m, double right_m, double up_m);
  CameraPose pose(double vertical_fov) const;

 private:
  osg::Vec3d eye_;
  double heading_ = 0, pitch_ = 0;  // rad, grid heading, up positive
};

}  // namespace fvss::scene
