#include "runtime/fdm/trim.h"

#include <Eigen/LU>
#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

#include "runtime/fdm/actuators.h"
#include "runtime/fdm/atmosphere.h"
#include "runtime/fdm/rotation.h"

namespace fvss::fdm {
namespace {

using Vector7 = Eigen::Matrix<double, 7, 1>;
using Matrix7 = Eigen::Matrix<double, 7, 7>;

enum Unknown { kAlpha, kLateral, kElevator, kAileron, kRudder, kThrottle, kEngine };

struct Problem {
  FlightModel& model;
  const TrimTarget& target;
  bool turn;  // the lateral unknown is roll (beta = 0) instead of beta (roll = 0)
  StepInputs inputs;
};

StateVector state_of(const Problem& p, const Vector7& z) {
  const double beta = p.turn ? 0.0 : z[kLateral];
  const double roll = p.turn ? z[kLateral] : 0.0;
  return steady_state(p.target, z[kAlpha], beta, roll, z[kEngine]);
}

Vector7 residual(Problem& p, const Vector7& z) {
  p.inputs.surfaces = {z[kElevator], z[kAileron], z[kRudder], p.target.flaps};
  p.inputs.throttle = z[kThrottle];
  const StateVector x = state_of(p, z);
  StateVector dx;
  Loads loads;
  loads.wheels.resize(p.model.leg_count());
  p.model.derivatives(0.0, x, p.inputs, dx, &loads);
  // Body-axis accelerations: C_body_ned dv/dt - omega x v_body.
  const Eigen::Matrix3d c_body_ned = loads.c_ned_body.transpose();
  const Eigen::Vector3d v_body = c_body_ned * velocity(x);
  const Eigen::Vector3d a_body = c_body_ned * dx.segment<3>(state_index::kVelocity) - omega(x).cross(v_body);
  Vector7 r;
  r << a_body, dx.segment<3>(state_index::kOmega), dx[state_index::kEngineSpeed];
  return r;
}

// Residuals weighted so one tolerance fits all: m/s^2, rad/s^2 (x10: a small angular
// acceleration matters as much as a larger linear one), engine rad/s^2 (/100: it is stiff).
double weighted_norm(const Vector7& r) {
  Vector7 w;
  w << 1, 1, 1, 10, 10, 10, 0.01;
  return r.cwiseProduct(w).norm();
}

Status check_limits(const TrimResult& t, const ControlSurfaces& s, const Table1D& lift) {
  auto beyond = [](double value, double limit) { return std::abs(value) > limit * (1 + 1e-9); };
  if (t.surfaces.elevator < 0 && beyond(t.surfaces.elevator, s.elevator_up))
    return Error{"trim needs more up elevator than the vehicle has (too slow or too far aft CG?)"};
  if (t.surfaces.elevator > 0 && beyond(t.surfaces.elevator, s.elevator_down))
    return Error{"trim needs more down elevator than the vehicle has (too fast?)"};
  if (beyond(t.surfaces.aileron, s.aileron)) return Error{"trim needs more aileron than the vehicle has"};
  if (beyond(t.surfaces.rudder, s.rudder)) return Error{"trim needs more rudder than the vehicle has"};
  if (t.controls.throttle > 1 + 1e-9) return Error{"trim needs more than full throttle (too fast or too steep a climb)"};
  if (t.controls.throttle < -1e-9) return Error{"trim needs negative thrust (too steep a descent)"};
  if (!lift.empty()) {
    std::size_t peak = 0;
    for (std::size_t i = 1; i < lift.y.size(); ++i)
      if (lift.y[i] > lift.y[peak]) peak = i;
    if (t.alpha > lift.x[peak]) return Error{"trim needs an angle of attack beyond the stall (too slow)"};
  }
  return Ok{};
}

// Why Newton could not go on from z: the bound it ran into, if any.
Error diagnose(const Vector7& z, const Table1D& lift, const std::string& otherwise) {
  if (!lift.empty()) {
    std::size_t peak = 0;
    for (std::size_t i = 1; i < lift.y.size(); ++i)
      if (lift.y[i] > lift.y[peak]) peak = i;
    if (z[kAlpha] > lift.x[peak]) return Error{"trim needs an angle of attack beyond the stall (too slow)"};
  }
  if (z[kThrottle] >= 1.0) return Error{"trim needs more than full throttle (too fast or too steep a climb)"};
  if (z[kThrottle] <= 0.0) return Error{"trim needs negative thrust (too steep a descent)"};
  return Error{otherwise};
}

}  // namespace

double pitch_for_flight_path(double alpha, double beta, double roll, double gamma) {
  const double a = std::cos(alpha) * std::cos(beta);
  const double b = std::sin(roll) * std::sin(beta) + std::cos(roll) * std::sin(alpha) * std::cos(beta);
  const double sg = std::sin(gamma);
  return std::atan2(a * b + sg * std::sqrt(std::max(a * a - sg * sg + b * b, 0.0)), a * a - sg * sg);
}

StateVector steady_state(const TrimTarget& t, double alpha, double beta, double roll, double engine_speed) {
  const double pitch = pitch_for_flight_path(alpha, beta, roll, t.flight_path_angle);
  const Eigen::Quaterniond q = quaternion_from_euler({t.heading, pitch, roll});
  const Eigen::Vector3d v_body =
      t.airspeed * Eigen::Vector3d(std::cos(alpha) * std::cos(beta), std::sin(beta), std::sin(alpha) * std::cos(beta));
  StateVector x = StateVector::Zero();
  position(x) << 0.0, 0.0, -t.altitude;
  velocity(x) = q * v_body;
  set_attitude(x, q);
  omega(x) = t.turn_rate * Eigen::Vector3d(-std::sin(pitch), std::sin(roll) * std::cos(pitch),
                                           std::cos(roll) * std::cos(pitch));
  x[state_index::kEngineSpeed] = engine_speed;
  return x;
}

Result<TrimResult> trim(FlightModel& model, const TrimTarget& target) {
  const Vehicle& v = model.vehicle();
  if (model.earth() != EarthModel::kFlat) return Error{"trim runs on the flat Earth model"};
  if (!v.powerplant) return Error{"trim needs a vehicle with a powerplant"};
  if (!v.aero.present) return Error{"trim needs a vehicle with aerodynamics"};
  for (double value : {target.airspeed, target.altitude, target.heading, target.flight_path_angle, target.turn_rate, target.flaps})
    if (!std::isfinite(value)) return Error{"trim target holds a non-finite number"};
  if (!(target.airspeed > 1)) return Error{"trim airspeed must be positive"};

  // Beyond the lift the wing can give (even with the flaps set) no trim exists: say so directly.
  const Table1D& lift = v.aero.lift.alpha;
  if (!lift.empty()) {
    const double cl_max = *std::max_element(lift.y.begin(), lift.y.end()) + v.aero.lift.flaps * target.flaps;
    const double q = 0.5 * standard_atmosphere(target.altitude).density_kg_m3 * target.airspeed * target.airspeed;
    const double cl_needed = v.mass.mass * kStandardGravity * std::cos(target.flight_path_angle) / (q * v.aero.reference.wing_area);
    if (cl_needed > cl_max)
      return Error{"trim needs a lift coefficient of " + std::to_string(cl_needed) + ", beyond the wing's " +
                   std::to_string(cl_max) + " (too slow: below the stall speed)"};
  }

  Problem p{model, target, target.turn_rate != 0, StepInputs{}};
  p.inputs.gear_extension.assign(v.gear.size(), 1.0);
  for (std::size_t i = 0; i < v.gear.size(); ++i)
    if (v.gear[i].retractable && !target.gear_down) p.inputs.gear_extension[i] = 0.0;
  p.inputs.terrain_height.assign(v.gear.size(), std::numeric_limits<double>::quiet_NaN());

  Vector7 z;
  z << 0.05, 0.0, 0.0, 0.0, 0.0, 0.5, 0.9 * v.powerplant->engine.rated_speed;
  Vector7 step_size;
  step_size << 1e-7, 1e-7, 1e-7, 1e-7, 1e-7, 1e-7, 1e-5;
  Vector7 max_step;
  max_step << 0.05, 0.05, 0.05, 0.05, 0.05, 0.2, 30.0;

  Vector7 r = residual(p, z);
  int iteration = 0;
  for (; iteration < 60 && weighted_norm(r) > 1e-10; ++iteration) {
    Matrix7 jacobian;
    for (int j = 0; j < 7; ++j) {
      Vector7 plus = z, minus = z;
      plus[j] += step_size[j];
      minus[j] -= step_size[j];
      jacobian.col(j) = (residual(p, plus) - residual(p, minus)) / (2 * step_size[j]);
    }
    Eigen::FullPivLU<Matrix7> lu(jacobian);
    if (!lu.isInvertible()) return diagnose(z, v.aero.lift.alpha, "trim failed: the controls have no authority here");
    Vector7 dz = -lu.solve(r);
    dz[kEngine] = std::max(dz[kEngine], 1.0 - z[kEngine]);  // the engine must keep turning
    const double scale = (dz.cwiseAbs().cwiseQuotient(max_step)).maxCoeff();
    if (scale > 1) dz /= scale;
    // Backtracking: take the Newton step, or shorter ones while the residual grows.
    double length = 1.0;
    Vector7 candidate = z + dz, r_candidate = residual(p, candidate);
    while (weighted_norm(r_candidate) > weighted_norm(r) && length > 1e-3) {
      length *= 0.5;
      candidate = z + length * dz;
      r_candidate = residual(p, candidate);
    }
    z = candidate;
    r = r_candidate;
  }
  if (!(weighted_norm(r) <= 1e-8))
    return diagnose(z, v.aero.lift.alpha, "trim did not converge (residual " + std::to_string(weighted_norm(r)) + ")");

  TrimResult t;
  t.alpha = z[kAlpha];
  t.beta = p.turn ? 0.0 : z[kLateral];
  t.roll = p.turn ? z[kLateral] : 0.0;
  t.pitch = pitch_for_flight_path(t.alpha, t.beta, t.roll, target.flight_path_angle);
  t.surfaces = {z[kElevator], z[kAileron], z[kRudder], target.flaps};
  set_controls_from(t.surfaces, v.surfaces, t.controls);
  t.controls.throttle = z[kThrottle];
  t.controls.gear_down = target.gear_down;
  t.engine_speed = z[kEngine];
  t.residual = r;
  t.iterations = iteration;
  t.state = state_of(p, z);
  p.inputs.surfaces = t.surfaces;
  p.inputs.throttle = t.controls.throttle;
  t.inputs = p.inputs;
  if (auto s = check_limits(t, v.surfaces, v.aero.lift.alpha); !s) return s.take_error();
  return t;
}

}  // namespace fvss::fdm
