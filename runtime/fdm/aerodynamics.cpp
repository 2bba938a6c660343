#include "runtime/fdm/fast_math.h"
#include "runtime/fdm/aerodynamics.h"

#include <algorithm>
#include <cmath>

namespace fvss::fdm {

AeroOutput aerodynamic_loads(const Aerodynamics& a, const AeroInput& in, AeroCursors& cur) {
  AeroOutput out;
  const Eigen::Vector3d& v = in.v_air_body;
  const double uw2 = v.x() * v.x() + v.z() * v.z();
  const double speed2 = uw2 + v.y() * v.y();
  const double speed = std::sqrt(speed2);
  out.airspeed = speed;
  out.dynamic_pressure = 0.5 * in.density * speed2;
  // Angles from the components: at V = 0 atan2 gives 0 and the guarded speeds keep every
  // quotient finite; the forces vanish with the dynamic pressure anyway.
  const double uw = std::sqrt(uw2);
  out.alpha = fast_atan2(v.z(), v.x());
  out.beta = fast_atan2(v.y(), uw);
  if (!a.present) return out;

  const double cos_a = uw > 0 ? v.x() / uw : 1.0, sin_a = uw > 0 ? v.z() / uw : 0.0;
  const double v_nd = std::max(speed, a.min_airspeed);

  const ReferenceGeometry& g = a.reference;
  const double p_hat = in.omega_air_body.x() * g.span / (2 * v_nd);
  const double q_hat = in.omega_air_body.y() * g.chord / (2 * v_nd);
  const double r_hat = in.omega_air_body.z() * g.span / (2 * v_nd);
  const SurfaceDeflections& s = in.surfaces;

  const LiftCoefficients& l = a.lift;
  const double cl_alpha = l.alpha.empty() ? 0.0 : l.alpha(out.alpha, cur.lift);
  out.cl = cl_alpha + l.q * q_hat + l.elevator * s.elevator + l.flaps * s.flaps;

  const DragCoefficients& d = a.drag;
  out.cd = d.cd0 + d.induced * out.cl * out.cl + d.flaps * s.flaps + d.gear * in.gear_extension;
  if (!d.alpha.empty()) out.cd += d.alpha(out.alpha, cur.drag);

  auto lateral = [&](const LateralCoefficients& c) {
    return c.beta * out.beta + c.p * p_hat + c.r * r_hat + c.aileron * s.aileron + c.rudder * s.rudder;
  };
  out.cy = lateral(a.side);
  out.c_roll = lateral(a.roll);
  out.cn = lateral(a.yaw);
  const PitchCoefficients& m = a.pitch;
  const double cm_alpha = m.alpha_table.empty() ? m.cm0 + m.alpha * out.alpha : m.alpha_table(out.alpha, cur.pitch);
  out.cm = cm_alpha + m.q * q_hat + m.elevator * s.elevator + m.flaps * s.flaps;

  const double qs = out.dynamic_pressure * g.wing_area;
  out.lift_direction_body = {sin_a, 0.0, -cos_a};
  const Eigen::Vector3d drag_direction = speed > 0 ? Eigen::Vector3d(-v / speed) : Eigen::Vector3d::Zero();
  out.force_body = qs * (out.cd * drag_direction + out.cl * out.lift_direction_body +
                         Eigen::Vector3d(0.0, out.cy, 0.0));
  out.moment_body = {qs * g.span * out.c_roll, qs * g.chord * out.cm, qs * g.span * out.cn};
  out.lift_per_alpha_dot = qs * l.alpha_dot * g.chord / (2 * v_nd);
  out.pitch_per_alpha_dot = qs * g.chord * m.alpha_dot * g.chord / (2 * v_nd);
  return out;
}

}  // namespace fvss::fdm
