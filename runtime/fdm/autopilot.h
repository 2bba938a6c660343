// The autopilot: altitude hold, heading hold, airspeed hold, and waypoint following over a
// route of local north/east/altitude waypoints, flying a route hands-off. Each held axis
// overrides the pilot's control on that axis only:
//   altitude -> climb rate -> flight-path angle -> pitch (PI + pitch-rate damping) -> elevator
//   heading (or, on a route, ground track with a cross-track correction) -> roll -> aileron,
//   rudder against sideslip and excess yaw rate; airspeed -> throttle (PI).
// On a route the next leg starts a turn radius' lead before the waypoint (R tan(turn / 2),
// R = V^2 / (g tan max_roll)), so the aircraft rolls onto an arc tangent to both legs.
// Gains come with the vehicle (vehicle.h) and are scheduled with dynamic pressure.
// A take-off (take_off) flies from rest on a runway to the route: the roll (brakes off, full
// throttle, nose wheel and rudder on the centreline, wings level), the rotation at the rotation
// speed (the stick back to a set elevator until the wheels leave), then the climb-out on the
// runway heading at the climb speed (gear raised), and the route once clear of the ground,
// climbed to at the climb speed. In every climb the pitch axis protects the airspeed: the commanded climb rate
// falls to zero as the speed falls 15 % below its target.
#pragma once

#include <Eigen/Core>
#include <vector>

#include "runtime/fdm/controls.h"
#include "runtime/fdm/rotation.h"
#include "runtime/fdm/vehicle.h"

namespace fvss::fdm {

struct Waypoint {
  double north = 0, east = 0;  // m, local frame
  double altitude = 0;         // m MSL
  double airspeed = 0;         // m/s true from this waypoint on; 0 keeps the current target
};

// What the autopilot senses (a subset of the Simulation's outputs).
struct AutopilotSensors {
  Eigen::Vector3d position_ned = Eigen::Vector3d::Zero();
  double altitude = 0, vertical_speed = 0;  // m, m/s up
  EulerAngles euler;
  Eigen::Vector3d omega_body = Eigen::Vector3d::Zero();
  Eigen::Vector3d v_ned = Eigen::Vector3d::Zero();
  double airspeed = 0, alpha = 0, beta = 0, dynamic_pressure = 0;
  double gravity = 9.80665;
  bool on_ground = false;     // some wheel bears load
  double height_agl = 1e9;    // m above the terrain under the centre of mass (1e9: unknown)
};

struct TakeoffPlan {
  double north = 0, east = 0;   // m: a point of the runway's centreline (its threshold)
  double heading = 0;           // rad: the runway's direction in the local frame
  double rotation_speed = 0;    // m/s true: the stick comes back here
  double climb_speed = 0;       // m/s true, the climb-out's
  double rotation_elevator = 0.35;
  double clear_height_m = 150;  // above the terrain, where the route takes over
};

enum class TakeoffPhase { kNone, kRoll, kRotate, kClimb };

struct AutopilotStatus {
  bool altitude_hold = false, heading_hold = false, airspeed_hold = false, route = false;
  double target_altitude = 0, target_heading = 0, target_airspeed = 0;  // m, rad (course on a route), m/s
  int waypoint = -1;           // index of the waypoint flown to, -1 without a route
  bool route_complete = false;
  double cross_track_error = 0;       // m, right of the leg positive
  double distance_to_waypoint = 0;    // m, horizontal
  TakeoffPhase takeoff = TakeoffPhase::kNone;
};

class Autopilot {
 public:
  Autopilot() = default;
  explicit Autopilot(const AutopilotGains& gains) : gains_(gains) {}

  void hold_altitude(double altitude);
  void hold_heading(double heading);
  void hold_airspeed(double airspeed);
  // Engages all three axes along the route (altitude and airspeed from its waypoints). An
  // empty route disengages the route mode.
  void follow_route(const std::vector<Waypoint>& route);
  // From rest on the runway to `route` (see the top). Throttle, brakes, steering, elevator,
  // aileron and rudder are the autopilot's until the climb-out, then the held axes as usual.
  void take_off(const TakeoffPlan& plan, const std::vector<Waypoint>& route);
  void release_altitude();
  void release_heading();
  void release_airspeed();
  void disengage();
  bool engaged() const {
    return status_.altitude_hold || status_.heading_hold || status_.airspeed_hold || status_.takeoff != TakeoffPhase::kNone;
  }

  // Writes the held axes into `controls`; the others are left as the pilot set them.
  void update(const AutopilotSensors& s, double dt, Controls& controls);
  const AutopilotStatus& status() const { return status_; }
  const std::vector<Waypoint>& route() const { return route_; }

 private:
  void advance_route(const AutopilotSensors& s);
  double turn_lead(const AutopilotSensors& s) const;
  double pitch_axis(const AutopilotSensors& s, double dt, double gain_schedule);
  void lateral_axes(const AutopilotSensors& s, double dt, double gain_schedule, Controls& c);
  double throttle_axis(const AutopilotSensors& s, double dt, double current);
  void ground_run(const AutopilotSensors& s, Controls& c);
  void advance_takeoff(const AutopilotSensors& s);

  AutopilotGains gains_;
  AutopilotStatus status_;
  std::vector<Waypoint> route_;
  TakeoffPlan takeoff_;
  std::vector<Waypoint> after_takeoff_;
  bool climbing_to_route_ = false;  // after a take-off, at the climb speed until the route's altitude
  bool gear_up_ = false;            // raised in the climb-out; the pilot's lever again once disengaged
  Eigen::Vector2d leg_start_ = Eigen::Vector2d::Zero();
  bool leg_start_set_ = false;
  double climb_integral_ = 0, pitch_integral_ = 0, roll_integral_ = 0, throttle_integral_ = 0;
  bool throttle_initialised_ = false;
  double alpha_filtered_ = 0;
  bool alpha_initialised_ = false;
};

}  // namespace fvss::fdm
