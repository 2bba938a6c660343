#include "runtime/fdm/autopilot.h"

#include <algorithm>
#include <cmath>

#include "runtime/fdm/fast_math.h"

namespace fvss::fdm {
namespace {
constexpr double kAlphaFilterTime = 2.0;  // s: the pitch command uses a smoothed alpha
// The ground run's centreline: steering per rad of heading error and per m of offset, the
// offset's correction at most 5 degrees of heading.
constexpr double kSteerPerHeading = 3.0;
constexpr double kHeadingPerOffset = 0.02;  // rad per m
constexpr double kMaxOffsetCorrection = 0.09;
// Airborne and this high above the runway, the climb-out's held axes take over from the rotation.
constexpr double kClimbOutHeight_m = 5;
// The climb is given up entirely this share of the target airspeed below it (pitch_axis).
constexpr double kSpeedProtectionShare = 0.15;
// After a take-off the route is climbed to at the climb speed, its own speed taken up this close
// to its altitude.
constexpr double kLevelOffBand_m = 100;
}  // namespace

void Autopilot::take_off(const TakeoffPlan& plan, const std::vector<Waypoint>& route) {
  disengage();
  climbing_to_route_ = false;
  takeoff_ = plan;
  after_takeoff_ = route;
  status_.takeoff = TakeoffPhase::kRoll;
}

// Full throttle, brakes off, the nose wheel and rudder on the centreline, wings level; the
// elevator neutral until the rotation speed, then back to the rotation's setting.
void Autopilot::ground_run(const AutopilotSensors& s, Controls& c) {
  const double ce = std::cos(takeoff_.heading), se = std::sin(takeoff_.heading);
  const double dn = s.position_ned.x() - takeoff_.north, de = s.position_ned.y() - takeoff_.east;
  const double offset = ce * de - se * dn;  // right of the centreline positive
  const double correction = std::clamp(-kHeadingPerOffset * offset, -kMaxOffsetCorrection, kMaxOffsetCorrection);
  const double error = wrap_pi(takeoff_.heading + correction - s.euler.yaw);
  c.throttle = 1;
  c.brake_left = c.brake_right = 0;
  c.steering = std::clamp(kSteerPerHeading * error, -1.0, 1.0);
  c.rudder = c.steering;
  c.aileron = std::clamp(-gains_.roll * s.euler.roll - gains_.roll_rate * s.omega_body.x(), -1.0, 1.0);
  c.elevator = status_.takeoff == TakeoffPhase::kRotate ? takeoff_.rotation_elevator : 0.0;
}

void Autopilot::advance_takeoff(const AutopilotSensors& s) {
  if (status_.takeoff == TakeoffPhase::kRoll && s.airspeed >= takeoff_.rotation_speed) status_.takeoff = TakeoffPhase::kRotate;
  if (status_.takeoff == TakeoffPhase::kRotate && !s.on_ground && s.height_agl > kClimbOutHeight_m) {
    status_.takeoff = TakeoffPhase::kClimb;
    gear_up_ = true;  // positive rate: gear up, until the autopilot lets go
    const double climb_to = after_takeoff_.empty() ? s.altitude + 300 : after_takeoff_.front().altitude;
    hold_altitude(climb_to);
    hold_heading(takeoff_.heading);
    hold_airspeed(takeoff_.climb_speed);
  }
  if (status_.takeoff == TakeoffPhase::kClimb && s.height_agl > takeoff_.clear_height_m) {
    status_.takeoff = TakeoffPhase::kNone;
    if (after_takeoff_.empty()) return;
    follow_route(after_takeoff_);
    climbing_to_route_ = true;  // at the climb speed until level (update)
    hold_airspeed(takeoff_.climb_speed);
  }
}

void Autopilot::hold_altitude(double altitude) {
  if (!status_.altitude_hold) climb_integral_ = pitch_integral_ = 0;
  status_.altitude_hold = true;
  status_.target_altitude = altitude;
}

void Autopilot::hold_heading(double heading) {
  if (!status_.heading_hold) roll_integral_ = 0;
  status_.heading_hold = true;
  status_.route = false;
  status_.target_heading = wrap_pi(heading);
}

void Autopilot::hold_airspeed(double airspeed) {
  if (!status_.airspeed_hold) throttle_initialised_ = false;
  status_.airspeed_hold = true;
  status_.target_airspeed = airspeed;
}

void Autopilot::follow_route(const std::vector<Waypoint>& route) {
  route_ = route;
  status_.route = !route_.empty();
  status_.route_complete = false;
  status_.waypoint = route_.empty() ? -1 : 0;
  leg_start_set_ = false;
  if (!status_.route) return;
  hold_altitude(route_.front().altitude);
  if (!status_.heading_hold) roll_integral_ = 0;
  status_.heading_hold = true;
  if (route_.front().airspeed > 0) hold_airspeed(route_.front().airspeed);
}

void Autopilot::release_altitude() { status_.altitude_hold = false; }
void Autopilot::release_heading() { status_.heading_hold = status_.route = false; }
void Autopilot::release_airspeed() { status_.airspeed_hold = false; }
void Autopilot::disengage() {
  status_ = AutopilotStatus{};
  route_.clear();
  climbing_to_route_ = false;
  gear_up_ = false;
}

double Autopilot::turn_lead(const AutopilotSensors& s) const {
  const int next = status_.waypoint + 1;
  if (next >= static_cast<int>(route_.size())) return 0;
  const Waypoint& a = route_[status_.waypoint];
  const Waypoint& b = route_[next];
  const Eigen::Vector2d in = Eigen::Vector2d(a.north, a.east) - leg_start_;
  const Eigen::Vector2d out(b.north - a.north, b.east - a.east);
  if (in.norm() < 1 || out.norm() < 1) return 0;
  const double turn = std::abs(wrap_pi(fast_atan2(out.y(), out.x()) - fast_atan2(in.y(), in.x())));
  const double radius = s.airspeed * s.airspeed / (s.gravity * std::tan(std::max(gains_.max_roll, 0.05)));
  // Beyond ~150 deg the lead grows past any sensible distance: fly over the waypoint instead.
  return turn < 2.6 ? radius * std::tan(turn / 2) : 0.0;
}

void Autopilot::advance_route(const AutopilotSensors& s) {
  const Eigen::Vector2d here(s.position_ned.x(), s.position_ned.y());
  if (!leg_start_set_) {
    leg_start_ = here;
    leg_start_set_ = true;
  }
  for (;;) {
    const Waypoint& w = route_[status_.waypoint];
    const Eigen::Vector2d target(w.north, w.east);
    const Eigen::Vector2d leg = target - leg_start_;
    const double along = leg.norm() > 1 ? (here - leg_start_).dot(leg.normalized()) : leg.norm();
    status_.distance_to_waypoint = (target - here).norm();
    const double lead = std::max(gains_.waypoint_radius, turn_lead(s));
    const bool reached = status_.distance_to_waypoint < lead || along >= leg.norm();
    if (!reached || status_.route_complete) break;
    if (status_.waypoint + 1 >= static_cast<int>(route_.size())) {
      status_.route_complete = true;  // keeps the last leg's course and altitude
      break;
    }
    leg_start_ = target;
    ++status_.waypoint;
    const Waypoint& next = route_[status_.waypoint];
    status_.target_altitude = next.altitude;
    if (next.airspeed > 0) hold_airspeed(next.airspeed);
  }
  const Waypoint& w = route_[status_.waypoint];
  Eigen::Vector2d leg = Eigen::Vector2d(w.north, w.east) - leg_start_;
  if (leg.norm() < 1) leg = Eigen::Vector2d(std::cos(s.euler.yaw), std::sin(s.euler.yaw));
  const Eigen::Vector2d d = leg.normalized();
  const Eigen::Vector2d off = here - leg_start_;
  status_.cross_track_error = d.x() * off.y() - d.y() * off.x();
  const double leg_course = fast_atan2(d.y(), d.x());
  status_.target_heading = wrap_pi(leg_course - fast_atan2(status_.cross_track_error, gains_.route_lookahead));
}

double Autopilot::pitch_axis(const AutopilotSensors& s, double dt, double k) {
  const AutopilotGains& g = gains_;
  double climb_cmd = std::clamp(g.altitude_to_climb * (status_.target_altitude - s.altitude),
                                -g.max_climb_rate, g.max_climb_rate);
  // Speed protection: the climb is given up as the airspeed falls below its target (the
  // engine's power, not the elevator, decides how fast the aircraft can climb); without it a
  // long climb at full throttle bleeds the speed to the stall.
  if (status_.airspeed_hold && climb_cmd > 0 && status_.target_airspeed > 0) {
    const double margin = kSpeedProtectionShare * status_.target_airspeed;
    climb_cmd *= std::clamp((s.airspeed - (status_.target_airspeed - margin)) / margin, 0.0, 1.0);
  }
  const double v = std::max(s.airspeed, 1.0);
  climb_integral_ = std::clamp(climb_integral_ + (climb_cmd - s.vertical_speed) * dt, -10.0, 10.0);
  const double gamma_cmd = std::asin(std::clamp(climb_cmd / v, -0.3, 0.3));
  const double pitch_cmd = std::clamp(gamma_cmd + alpha_filtered_ + g.climb_to_pitch_integral * climb_integral_, -0.3, 0.35);
  const double error = pitch_cmd - s.euler.pitch;
  pitch_integral_ = std::clamp(pitch_integral_ + error * dt, -1.0 / std::max(g.pitch_integral, 1e-9),
                               1.0 / std::max(g.pitch_integral, 1e-9));
  return k * (g.pitch * error + g.pitch_integral * pitch_integral_ - g.pitch_rate * s.omega_body.y());
}

void Autopilot::lateral_axes(const AutopilotSensors& s, double dt, double k, Controls& c) {
  const AutopilotGains& g = gains_;
  const double ground_speed = std::sqrt(s.v_ned.x() * s.v_ned.x() + s.v_ned.y() * s.v_ned.y());
  // On a route the target is a ground track: crab into the wind instead of drifting.
  const double track = status_.route && ground_speed > 1 ? fast_atan2(s.v_ned.y(), s.v_ned.x()) : s.euler.yaw;
  const double error = wrap_pi(status_.target_heading - track);
  const double roll_cmd = std::clamp(g.heading_to_roll * error, -g.max_roll, g.max_roll);
  const double roll_error = roll_cmd - s.euler.roll;
  const double limit = 0.3 / std::max(g.roll_integral, 1e-9);  // at most 30% of the aileron
  // Integrates only near the commanded bank: a roll-in would otherwise wind it up and overshoot.
  if (std::abs(roll_error) < 0.05) roll_integral_ = std::clamp(roll_integral_ + roll_error * dt, -limit, limit);
  c.aileron = k * (g.roll * roll_error + g.roll_integral * roll_integral_ - g.roll_rate * s.omega_body.x());
  const double v = std::max(s.airspeed, 1.0);
  const double turn_yaw_rate = s.gravity * std::sin(s.euler.roll) * std::cos(s.euler.pitch) / v;
  c.rudder = k * (g.sideslip * s.beta - g.yaw_rate * (s.omega_body.z() - turn_yaw_rate));
}

double Autopilot::throttle_axis(const AutopilotSensors& s, double dt, double current) {
  const AutopilotGains& g = gains_;
  const double error = status_.target_airspeed - s.airspeed;
  if (!throttle_initialised_) {  // bumpless: start from the throttle the pilot had set
    throttle_integral_ = current;
    throttle_initialised_ = true;
  }
  throttle_integral_ = std::clamp(throttle_integral_ + g.airspeed_integral * error * dt, 0.0, 1.0);
  return std::clamp(throttle_integral_ + g.airspeed * error, 0.0, 1.0);
}

void Autopilot::update(const AutopilotSensors& s, double dt, Controls& c) {
  if (!alpha_initialised_) {
    alpha_filtered_ = s.alpha;
    alpha_initialised_ = true;
  }
  alpha_filtered_ += (s.alpha - alpha_filtered_) * std::min(dt / kAlphaFilterTime, 1.0);
  if (!engaged()) return;
  if (status_.takeoff != TakeoffPhase::kNone) advance_takeoff(s);
  if (gear_up_) c.gear_down = false;
  if (status_.takeoff == TakeoffPhase::kRoll || status_.takeoff == TakeoffPhase::kRotate) {
    ground_run(s, c);
    return;
  }
  if (status_.route) advance_route(s);
  if (climbing_to_route_ && std::abs(status_.target_altitude - s.altitude) < kLevelOffBand_m) {
    climbing_to_route_ = false;
    const double cruise = route_.empty() ? 0.0 : route_[static_cast<std::size_t>(std::max(status_.waypoint, 0))].airspeed;
    if (cruise > 0) hold_airspeed(cruise);
    else if (!route_.empty() && route_.front().airspeed > 0) hold_airspeed(route_.front().airspeed);
  }
  const double k = std::clamp(gains_.reference_dynamic_pressure / std::max(s.dynamic_pressure, 1.0), 0.25, 4.0);
  if (status_.altitude_hold) c.elevator = std::clamp(pitch_axis(s, dt, k), -1.0, 1.0);
  if (status_.heading_hold) {
    lateral_axes(s, dt, k, c);
    c.aileron = std::clamp(c.aileron, -1.0, 1.0);
    c.rudder = std::clamp(c.rudder, -1.0, 1.0);
  }
  if (status_.airspeed_hold) c.throttle = throttle_axis(s, dt, c.throttle);
}

}  // namespace fvss::fdm
