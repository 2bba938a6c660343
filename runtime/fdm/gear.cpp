#include "runtime/fdm/gear.h"

#include <algorithm>
#include <cmath>

namespace fvss::fdm {
namespace {
// Beyond its stroke a leg meets its stop: ten times stiffer (and the Simulation reports a crash).
constexpr double kBottomStiffnessFactor = 10.0;

double saturate(double x) { return std::clamp(x, -1.0, 1.0); }
}  // namespace

double brake_hold_force(const GearLeg& leg, double brake, double normal_force, double displacement) {
  const double limit = leg.brake_friction * std::clamp(brake, 0.0, 1.0) * normal_force;
  return -limit * saturate(displacement / kBrakeHoldTravel);
}

WheelLoad wheel_load(const GearLeg& leg, const Eigen::Vector3d& r, const BodyKinematics& k,
                     double terrain_height, double brake, const Eigen::Vector2d& steering,
                     double hold_displacement) {
  WheelLoad out;
  const double depth = -point_height(r, k, terrain_height);
  if (!(depth > 0)) return out;
  out.compression = depth;
  const Eigen::Vector3d& down = k.down_body;
  const Eigen::Vector3d v_point = k.v_body + k.omega_body.cross(r);
  double normal = leg.spring * depth + leg.damping * down.dot(v_point);
  if (depth > leg.stroke) normal += kBottomStiffnessFactor * leg.spring * (depth - leg.stroke);
  normal = std::max(normal, 0.0);
  out.normal_force = normal;

  Eigen::Vector3d force = -normal * down;
  // The wheel's heading projected on the ground plane; side = down x rolling points right.
  const Eigen::Vector3d wheel(steering.x(), steering.y(), 0.0);
  Eigen::Vector3d rolling = wheel - wheel.dot(down) * down;
  const double horizontal = rolling.norm();
  if (horizontal > 1e-3) {  // a wheel pointing at the ground has no rolling direction
    rolling /= horizontal;
    const Eigen::Vector3d side = down.cross(rolling);
    const double mu_roll = leg.rolling_friction + leg.brake_friction * std::clamp(brake, 0.0, 1.0);
    out.rolling_speed = v_point.dot(rolling);
    const double along = -mu_roll * normal * saturate(out.rolling_speed / kFrictionSlipSpeed) +
                         brake_hold_force(leg, brake, normal, hold_displacement);
    force += std::clamp(along, -mu_roll * normal, mu_roll * normal) * rolling;
    force -= leg.side_friction * normal * saturate(v_point.dot(side) / kFrictionSlipSpeed) * side;
  }
  out.force_body = force;
  out.moment_body = r.cross(force);
  return out;
}

}  // namespace fvss::fdm
