#include "runtime/fdm/propulsion.h"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace fvss::fdm {

namespace {
constexpr double kSeaLevelDensity = 1.225;  // kg/m^3, US76
// A dead engine's compression and breakaway friction at low speed, as a fraction of the rated
// torque: without it the speed-proportional friction only decays the speed exponentially and a
// shut-down engine on the ground would turn for minutes. Compression work comes back on the
// expansion stroke once the engine turns freely, so the drag fades out by kDeadEngineFade
// (~290 rpm) and a propeller windmilling in flight is not affected.
constexpr double kDeadEngineDrag = 0.05;
constexpr double kDeadEngineDragSpeed = 1.0;  // rad/s: full drag above it (continuous at 0)
constexpr double kDeadEngineFade = 30.0;      // rad/s: no drag above it
}  // namespace

double gagg_ferrar(double sigma) { return std::max(0.0, (sigma - 0.117) / 0.883); }

PropulsionOutput propulsion(const Powerplant& p, const PropulsionInput& in, PropellerCursors& cur) {
  const Engine& e = p.engine;
  const Propeller& prop = p.propeller;
  PropulsionOutput out;
  const double omega = std::max(in.engine_speed, 0.0);
  const double inverse_rated = 1.0 / e.rated_speed;

  // Torques rather than powers, so they stay finite at standstill.
  const double torque_scale = e.max_power * inverse_rated;
  const double throttle = std::clamp(in.throttle, 0.0, 1.0);
  const double charge = in.ignition ? e.idle_fraction + (1.0 - e.idle_fraction) * throttle : 0.0;
  const double indicated = torque_scale * (1.0 + e.friction_fraction) * charge * gagg_ferrar(in.density * (1.0 / kSeaLevelDensity));
  double friction = torque_scale * e.friction_fraction * omega * inverse_rated;
  if (!in.ignition && omega < kDeadEngineFade)
    friction += torque_scale * kDeadEngineDrag * std::min(omega / kDeadEngineDragSpeed, 1.0) * (1.0 - omega / kDeadEngineFade);
  out.engine_torque = indicated - friction;
  out.engine_power = out.engine_torque * omega;

  constexpr double kInverseTwoPi = 0.5 / std::numbers::pi;
  const double n = omega * kInverseTwoPi;  // rev/s
  if (n > 1e-3) {
    const double d = prop.diameter;
    out.advance_ratio = in.axial_airspeed / (n * d);
    const double ct = prop.thrust_coefficient(out.advance_ratio, cur.thrust);
    const double cp = prop.power_coefficient(out.advance_ratio, cur.power);
    const double d2 = d * d;
    const double rho_n2_d4 = in.density * n * n * d2 * d2;
    out.thrust = ct * rho_n2_d4;
    out.propeller_torque = cp * rho_n2_d4 * d * kInverseTwoPi;
  }
  out.engine_acceleration = (out.engine_torque - out.propeller_torque) / e.inertia;
  // A stopped engine does not turn backwards.
  if (omega <= 0 && out.engine_acceleration < 0) out.engine_acceleration = 0;
  return out;
}

double equilibrium_engine_speed(const Powerplant& p, double throttle, bool ignition, double density,
                                double axial_airspeed) {
  PropellerCursors cursors;
  auto net = [&](double omega) {
    PropulsionInput in{throttle, ignition, omega, density, axial_airspeed};
    const PropulsionOutput out = propulsion(p, in, cursors);
    return out.engine_torque - out.propeller_torque;
  };
  double lo = 1e-3, hi = 2.0 * p.engine.rated_speed;
  if (net(lo) <= 0) return 0.0;
  if (net(hi) > 0) return hi;
  for (int i = 0; i < 60; ++i) {
    const double mid = 0.5 * (lo + hi);
    (net(mid) > 0 ? lo : hi) = mid;
  }
  return 0.5 * (lo + hi);
}

}  // namespace fvss::fdm
