// Landing gear as spring-dampers with friction, brakes and nose-wheel steering.
// Each wheel's contact point is tested against the terrain height under it (held for the
// step); the normal force k d + c d' acts along the local vertical and never pulls; friction
// acts in the wheel's rolling and sideways directions on the ground plane, viscous below a
// small slip speed (so a wheel at rest has no chatter) and Coulomb above it. A braked wheel
// that has stopped is held by its tyre instead (brake_hold: a spring on the contact patch's
// displacement along the rolling direction, kept by the caller between steps), so a braked
// aircraft with its engine running stands still rather than creeping through the viscous
// band; the rolling-direction friction never exceeds mu N either way. Everything is
// computed in body axes, the local vertical expressed there, so a wheel costs dot products.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "runtime/fdm/vehicle.h"

namespace fvss::fdm {

// Where the body is and how it moves, Earth-relative.
struct BodyKinematics {
  Eigen::Vector3d down_body = Eigen::Vector3d::UnitZ();   // the local vertical (down), body axes
  double altitude = 0;                                    // m MSL of the centre of mass
  Eigen::Vector3d v_body = Eigen::Vector3d::Zero();       // m/s, Earth-relative, body axes
  Eigen::Vector3d omega_body = Eigen::Vector3d::Zero();   // rad/s, relative to the Earth
};

// The kinematics of a body with attitude C_ned_body (down = its third row).
inline BodyKinematics body_kinematics(const Eigen::Matrix3d& c_ned_body, double altitude,
                                      const Eigen::Vector3d& v_body = Eigen::Vector3d::Zero(),
                                      const Eigen::Vector3d& omega_body = Eigen::Vector3d::Zero()) {
  return {c_ned_body.row(2).transpose(), altitude, v_body, omega_body};
}

struct WheelLoad {
  Eigen::Vector3d force_body = Eigen::Vector3d::Zero();   // N
  Eigen::Vector3d moment_body = Eigen::Vector3d::Zero();  // N m about the centre of mass
  double rolling_speed = 0;  // m/s of the contact point along the wheel's rolling direction
  double compression = 0;   // m, positive into the ground
  double normal_force = 0;  // N
};

// The slip speed below which friction is viscous, m/s.
inline constexpr double kFrictionSlipSpeed = 0.2;
// How far a fully braked tyre's contact patch moves before it slides (the longitudinal
// compliance of the tyre and the leg), m: the hold's spring is mu_brake N over it.
inline constexpr double kBrakeHoldTravel = 0.05;

// The brake hold's force along the rolling direction (N, opposing the displacement), the
// spring saturating at the brake's friction.
double brake_hold_force(const GearLeg& leg, double brake, double normal_force, double displacement);

// r_body: the contact point relative to the centre of mass. brake 0..1; steering is the
// wheel's rolling direction in body axes, (cos, sin) of its steering angle; hold_displacement
// the braked contact patch's travel since the wheel stopped (m, 0 when rolling).
WheelLoad wheel_load(const GearLeg& leg, const Eigen::Vector3d& r_body, const BodyKinematics& k,
                     double terrain_height, double brake, const Eigen::Vector2d& steering,
                     double hold_displacement = 0);

// Height of a point of the body above the terrain height given (negative: below ground).
inline double point_height(const Eigen::Vector3d& r_body, const BodyKinematics& k, double terrain_height) {
  return k.altitude - k.down_body.dot(r_body) - terrain_height;
}

}  // namespace fvss::fdm
