#include "runtime/fdm/gear.h"

#include <algorithm>
#include <cmath>

namespace fvss::fdm {
namespace {
// Beyond its stroke a leg meets its stop: ten times stiffer (and the Simulation reports a crash).
constexpr double kBottomStiffnessFactor = 10.0;

double saturate(double x) { return std::clamp(x, -1.0, 1.0); }
}  // namespace

double point_height(const Eigen::Vector3d& r_body, const BodyKinematics& k, double terrain_height) {
  return k.altitude - k.c_ned_body.row(2).dot(r_body) - terrain_height;
}

WheelLoad wheel_load(const GearLeg& leg, const Eigen::Vector3d& r, const BodyKinematics& k,
                     double terrain_height, double brake, double steering) {
  WheelLoad out;
  const double depth = -point_height(r, k, terrain_height);
  if (!(depth > 0)) return out;
  out.compression = depth;
  const Eigen::Vector3d v_point_ned = k.c_ned_body * (k.v_body + k.omega_body.cross(r));
  double normal = leg.spring * depth + leg.damping * v_point_ned.z();
  if (depth > leg.stroke) normal += kBottomStiffnessFactor * leg.spring * (depth - leg.stroke);
  normal = std::max(normal, 0.0);
  out.normal_force = normal;

  Eigen::Vector3d force_ned(0.0, 0.0, -normal);
  const double cs = std::cos(steering), sn = std::sin(steering);
  Eigen::Vector3d rolling = k.c_ned_body * Eigen::Vector3d(cs, sn, 0.0);
  rolling.z() = 0;
  const double horizontal = rolling.norm();
  if (horizontal > 1e-3) {  // a wheel pointing at the ground has no rolling direction
    rolling /= horizontal;
    const Eigen::Vector3d side(-rolling.y(), rolling.x(), 0.0);
    const double mu_roll = leg.rolling_friction + leg.brake_friction * std::clamp(brake, 0.0, 1.0);
    force_ned -= mu_roll * normal * saturate(v_point_ned.dot(rolling) / kFrictionSlipSpeed) * rolling;
    force_ned -= leg.side_friction * normal * saturate(v_point_ned.dot(side) / kFrictionSlipSpeed) * side;
  }
  out.force_body = k.c_ned_body.transpose() * force_ned;
  out.moment_body = r.cross(out.force_body);
  return out;
}

}  // namespace fvss::fdm
