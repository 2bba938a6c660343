#include "runtime/fdm/trim_control_law.h"

#include <Eigen/Cholesky>
#include <cmath>
#include <limits>
#include <string>

#include "runtime/fdm/initial_state.h"
#include "runtime/fdm/rotation.h"

namespace fvss::fdm {
namespace {

using Vector3 = Eigen::Vector3d;
using Vector6 = Eigen::Matrix<double, 6, 1>;
enum Unknown { kPitch, kThrottle, kStick };

struct Problem {
  FlightModel& model;
  const ControlLawTrimTarget& target;
  Eigen::Vector3d v_ned;
};

InitialState state_of(const Problem& p, const Vector3& z) {
  InitialState s;
  s.position = p.target.position;
  s.attitude = EulerAngles{p.target.heading, z[kPitch], 0.0};
  const Eigen::Matrix3d c_ned_body = dcm_from_quaternion(quaternion_from_euler(s.attitude));
  s.v_body = c_ned_body.transpose() * p.v_ned;
  if (p.model.earth() == EarthModel::kWgs84) s.omega_body = ned_fixed_body_rates(p.target.position, p.v_ned, c_ned_body);
  return s;
}

daveml::ControlLawInputs law_of(const Vector3& z) {
  daveml::ControlLawInputs law;
  law.trim_throttle = z[kThrottle];
  law.trim_long = z[kStick];
  return law;
}

// d(v_ned)/dt along the trajectory, by a central difference of the kinematics over +-h seconds
// (exact to O(h^2) of a smooth motion: ~1e-9 m/s^2 at h = 0.01 s), and the angular accelerations.
Vector6 residual(Problem& p, const Vector3& z) {
  const StateVector x = state_vector_of(state_of(p, z), p.model.earth());
  StepInputs in;
  in.control_law = law_of(z);
  in.wind_ned = p.target.wind_ned;
  in.gear_extension.assign(p.model.leg_count(), 1.0);
  in.terrain_height.assign(p.model.leg_count(), std::nan(""));  // in the air
  StateVector dx;
  p.model.derivatives(0.0, x, in, dx, nullptr);
  constexpr double h = 0.01;
  Loads ahead, behind;
  p.model.kinematics(h, x + h * dx, ahead);
  p.model.kinematics(-h, x - h * dx, behind);
  Vector6 r;
  r << (ahead.v_ned - behind.v_ned) / (2 * h), dx.segment<3>(state_index::kOmega);
  return r;
}

}  // namespace

Result<ControlLawTrim> trim_control_law(FlightModel& model, const ControlLawTrimTarget& t) {
  if (!model.has_control_law()) return Error{"the control-law trim needs a vehicle with a DAVE-ML control law"};
  for (double v : {t.position.latitude, t.position.longitude, t.position.altitude, t.heading, t.airspeed, t.flight_path_angle})
    if (!std::isfinite(v)) return Error{"trim target holds a non-finite number"};
  if (!(t.airspeed > 1)) return Error{"trim airspeed must be positive"};
  const double cg = std::cos(t.flight_path_angle);
  if (!t.wind_ned.allFinite()) return Error{"trim wind holds a non-finite number"};
  Problem p{model, t,
            t.airspeed * Vector3(cg * std::cos(t.heading), cg * std::sin(t.heading), -std::sin(t.flight_path_angle)) + t.wind_ned};

  Vector3 z(0.05 + t.flight_path_angle, 0.2, 0.1);
  Vector6 r = residual(p, z);
  int iteration = 0;
  double last_size = std::numeric_limits<double>::infinity();
  for (; iteration < 50; ++iteration) {
    Eigen::Matrix<double, 6, 3> jacobian;
    for (int j = 0; j < 3; ++j) {
      constexpr double step = 1e-6;
      Vector3 plus = z, minus = z;
      plus[j] += step;
      minus[j] -= step;
      jacobian.col(j) = (residual(p, plus) - residual(p, minus)) / (2 * step);
    }
    const Eigen::Matrix3d normal = jacobian.transpose() * jacobian;
    Vector3 dz = -normal.ldlt().solve(jacobian.transpose() * r);
    if (!dz.allFinite()) return Error{"trim failed: the trimmed throttle and stick have no authority here"};
    const double limit = 0.1;  // rad or control fraction per iteration
    if (dz.cwiseAbs().maxCoeff() > limit) dz *= limit / dz.cwiseAbs().maxCoeff();
    z += dz;
    r = residual(p, z);
    // 1e-10 rad of pitch, 1e-10 of a control's travel: below, the finite differences on the rotating
    // Earth only trade rounding. Rounding may also hold the steps a little above that (measured:
    // 1e-10 to 3e-9 for the F-16 of case 11, depending on how the geometry rounds), so a step under
    // 1e-8 that is not at least half the last one is taken as that floor: converging Gauss-Newton
    // shrinks its steps at least that fast, so otherwise it would take all 50 iterations for nothing.
    const double size = dz.cwiseAbs().maxCoeff();
    if (size < 1e-10 || (size < 1e-8 && size > 0.5 * last_size)) break;
    last_size = size;
  }
  // Longitudinal accelerations (along track and vertical) and pitch acceleration must vanish.
  const Eigen::Matrix3d c_ned_body = dcm_from_quaternion(quaternion_from_euler({t.heading, z[kPitch], 0.0}));
  const Vector3 along = p.v_ned.normalized();
  const double longitudinal = std::hypot(r.head<3>().dot(along), r[2]) + std::abs(r[4]);
  if (!(longitudinal < 1e-6))
    return Error{"trim did not converge (longitudinal residual " + std::to_string(longitudinal) + ")"};
  if (z[kThrottle] < 0 || z[kThrottle] > 1)
    return Error{"trim needs a throttle of " + std::to_string(z[kThrottle]) + ", outside 0..1"};

  ControlLawTrim out;
  out.state = state_of(p, z);
  // The pilot's throttle lever at the trimmed throttle (Simulation::fill_inputs: a lever below a
  // law's trimmed throttle re-trims it), so that the state flies the trim as it stands.
  if (model.law_trims_throttle()) out.state.controls.throttle = z[kThrottle];
  out.law = law_of(z);
  out.pitch = z[kPitch];
  const Vector3 v_air = c_ned_body.transpose() * (p.v_ned - t.wind_ned);
  out.alpha = std::atan2(v_air.z(), v_air.x());
  const double rho = model.air(t.position.altitude).density_kg_m3, rho0 = model.air(0.0).density_kg_m3;
  out.equivalent_airspeed = t.airspeed * std::sqrt(rho / rho0);
  out.residual = r;
  out.iterations = iteration;
  return out;
}

}  // namespace fvss::fdm
