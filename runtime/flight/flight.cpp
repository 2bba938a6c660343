#include "runtime/flight/flight.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>

#include "runtime/fdm/flight_model.h"
#include "runtime/fdm/trim.h"

namespace fvss::flight {
namespace {

bool finite(const fdm::Controls& c) {
  return std::isfinite(c.elevator) && std::isfinite(c.aileron) && std::isfinite(c.rudder) && std::isfinite(c.throttle) &&
         std::isfinite(c.flaps) && std::isfinite(c.brake_left) && std::isfinite(c.brake_right) && std::isfinite(c.steering);
}

double degrees_0_360(double rad) {
  const double d = std::fmod(rad * 180 / std::numbers::pi, 360.0);
  return d < 0 ? d + 360 : d;
}

}  // namespace

Result<std::unique_ptr<Flight>> Flight::create(const fdm::Vehicle& vehicle, FlightSetup setup,
                                               fdm::TerrainHeight terrain) {
  fdm::SimulationOptions options = setup.options;
  options.terrain = terrain;
  auto sim = fdm::Simulation::create(vehicle, options);
  if (!sim) return Error{"the flight model: " + sim.error()};
  std::unique_ptr<Flight> flight(new Flight(std::move(*sim), std::move(setup), std::move(terrain)));
  if (auto s = flight->reset(); !s) return s.take_error();
  return flight;
}

Status Flight::reset() {
  if (auto s = sim_->reset(setup_.initial); !s) return Error{"the initial state: " + s.error()};
  pilot_ = sim_->controls();  // the trim's controls: the pilot starts from a trimmed aircraft
  remainder_s_ = 0;
  reported_crash_ = false;
  sim_->autopilot().disengage();
  if (setup_.autopilot_at_start) set_autopilot(true);
  return Ok{};
}

void Flight::advance(double elapsed) {
  if (paused_ || !(elapsed > 0)) return;
  if (terrain_following_agl_m_ && terrain_ && autopilot_engaged() && !crashed()) follow_terrain();
  const double dt = sim_->step_size();
  remainder_s_ += std::min(elapsed, kMaxFrame_s);
  while (remainder_s_ >= dt * (1 - 1e-9)) {
    if (crashed()) {
      remainder_s_ = 0;
      break;
    }
    (void)sim_->set_controls(pilot_);
    sim_->step();
    remainder_s_ = std::max(remainder_s_ - dt, 0.0);
    if (on_step_ && !reported_crash_) {
      const fdm::Outputs& out = sim_->outputs();
      on_step_(out);
      reported_crash_ = out.crashed;
    }
  }
}

void Flight::follow_terrain() {
  const fdm::Outputs& o = sim_->outputs();
  std::optional<double> highest;
  for (double t = 0; t <= kTerrainLookahead_s; t += 1) {
    const double north = o.position_ned.x() + o.v_ned.x() * t, east = o.position_ned.y() + o.v_ned.y() * t;
    if (const auto h = terrain_(north, east)) highest = std::max(highest.value_or(*h), *h);
  }
  if (highest) sim_->autopilot().hold_altitude(*highest + *terrain_following_agl_m_);
}

void Flight::set_pilot_controls(const fdm::Controls& c) {
  if (finite(c)) pilot_ = c;
}

void Flight::set_autopilot(bool on) {
  fdm::Autopilot& ap = sim_->autopilot();
  if (!on) {
    if (ap.engaged()) pilot_ = release_trim();
    ap.disengage();
    return;
  }
  if (setup_.takeoff && sim_->outputs().on_ground) {
    ap.take_off(*setup_.takeoff, setup_.route);
    // The autopilot's hands on the levers: the pilot's brakes come off with it, so that they
    // are not still set when the pilot takes over or lands.
    pilot_.brake_left = pilot_.brake_right = 0;
    pilot_.throttle = 1;
    return;
  }
  if (!setup_.route.empty()) {
    ap.follow_route(setup_.route);
    return;
  }
  const fdm::Outputs& o = sim_->outputs();
  ap.hold_altitude(o.altitude);
  ap.hold_heading(o.euler.yaw);
  ap.hold_airspeed(o.airspeed);
}

// An autopilot's trim servo keeps the aircraft trimmed while it flies, so at disconnect the
// surfaces rest where they hold the flight it leaves. Its servos' instantaneous positions are
// not that: its integrators may not have settled, its yaw damper has no memory, and handed over
// as they are they start a phugoid (18 m and 1.7 degrees in 30 s after 30 s of altitude hold
// from the paper's trim). So the pilot gets the trim for the present airspeed, altitude, heading
// and climb angle, wings level, flaps and gear as they are (the flight model's own trim, flat
// Earth as at the start); where there is none (a stall, a control at its limit), the autopilot's
// surfaces as they are.
fdm::Controls Flight::release_trim() {
  const fdm::Outputs& o = sim_->outputs();
  fdm::Controls c = o.controls;
  if (!(o.airspeed > 1)) return c;
  const double climb = std::asin(std::clamp(o.vertical_speed / o.airspeed, -1.0, 1.0));
  const fdm::TrimTarget target{o.airspeed, o.altitude, o.euler.yaw, climb, 0.0, o.surfaces.flaps, c.gear_down};
  fdm::FlightModel flat(sim_->vehicle(), fdm::EarthModel::kFlat);
  const auto trimmed = fdm::trim(flat, target);
  if (!trimmed) return c;
  c.elevator = trimmed->controls.elevator;
  c.aileron = trimmed->controls.aileron;
  c.rudder = trimmed->controls.rudder;
  c.steering = c.rudder;
  c.throttle = trimmed->controls.throttle;
  return c;
}

bool Flight::autopilot_engaged() const { return sim_->autopilot().engaged(); }

std::string Flight::autopilot_summary() const {
  const fdm::AutopilotStatus& s = sim_->autopilot().status();
  if (!sim_->autopilot().engaged()) return "off";
  if (s.takeoff == fdm::TakeoffPhase::kRoll) return "TAKE-OFF roll";
  if (s.takeoff == fdm::TakeoffPhase::kRotate) return "TAKE-OFF rotate";
  if (s.takeoff == fdm::TakeoffPhase::kClimb) return "TAKE-OFF climb-out";
  char text[160];
  // Targets are shown as the pilot reads them: true heading, km/h.
  const double heading = degrees_0_360(s.target_heading + setup_.grid_convergence);
  if (s.route) {
    std::snprintf(text, sizeof text, "ROUTE wp %d/%zu%s  %.1f km  XTK %+.0f m", s.waypoint + 1, sim_->autopilot().route().size(),
                  s.route_complete ? " (done)" : "", s.distance_to_waypoint / 1000, s.cross_track_error);
  } else {
    std::snprintf(text, sizeof text, "ALT %.0f  HDG %03.0f  SPD %.0f", s.target_altitude, heading, s.target_airspeed * 3.6);
  }
  return text;
}

fdm::Pose Flight::pose() const { return sim_->pose_at(remainder_s_ / sim_->step_size()); }

}  // namespace fvss::flight
