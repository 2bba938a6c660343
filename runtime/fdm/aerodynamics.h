// Aerodynamic forces and moments of equations (1), (2): coefficients built up from stability
// and control derivatives, lift from the CL(alpha) table (so the wing stalls) and drag that
// grows with lift. Lift and drag act in the stability axes (drag against the air velocity, lift
// normal to it in the body x-z plane), side force along body y.
//
// The alpha-dot terms need the acceleration, which needs the forces: the caller solves that
// loop exactly (the alpha-dot lift enters the normal acceleration linearly), so this function
// returns the force and moment without them plus their sensitivities. The alpha-dot term is an
// unsteady lift lag and is not carried into the induced drag.
#pragma once

#include <Eigen/Core>
#include <cstddef>

#include "runtime/fdm/controls.h"
#include "runtime/fdm/vehicle.h"

namespace fvss::fdm {

struct AeroInput {
  Eigen::Vector3d v_air_body = Eigen::Vector3d::Zero();      // m/s, body velocity relative to the air
  Eigen::Vector3d omega_air_body = Eigen::Vector3d::Zero();  // rad/s, body rates relative to the air
  double density = 0;                                        // kg/m^3
  SurfaceDeflections surfaces;
  double gear_extension = 0;  // mean over the retractable legs, 0..1 (1 for fixed gear)
};

struct AeroOutput {
  double airspeed = 0, alpha = 0, beta = 0, dynamic_pressure = 0;
  double cl = 0, cd = 0, cy = 0, c_roll = 0, cm = 0, cn = 0;  // without the alpha-dot terms
  Eigen::Vector3d force_body = Eigen::Vector3d::Zero();       // N
  Eigen::Vector3d moment_body = Eigen::Vector3d::Zero();      // N m about the aero reference point
  Eigen::Vector3d lift_direction_body = Eigen::Vector3d::Zero();
  double lift_per_alpha_dot = 0;   // N of lift per rad/s of alpha-dot
  double pitch_per_alpha_dot = 0;  // N m of pitching moment per rad/s of alpha-dot
};

// Table cursors: one per table, owned by the caller (a FlightModel), so lookups are O(1).
struct AeroCursors {
  std::size_t lift = 0, drag = 0, pitch = 0;
};

AeroOutput aerodynamic_loads(const Aerodynamics& a, const AeroInput& in, AeroCursors& cursors);

}  // namespace fvss::fdm
