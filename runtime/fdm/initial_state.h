// An explicit initial state, and from it the integrated state vector:
// on the flat Earth NED from the origin; on WGS-84 in ECI, which coincides with ECEF at t = 0.
// Shared by the Simulation's reset and the trims that search over initial states.
#pragma once

#include <Eigen/Core>

#include "runtime/fdm/controls.h"
#include "runtime/fdm/earth.h"
#include "runtime/fdm/rotation.h"
#include "runtime/fdm/state.h"

namespace fvss::fdm {

// A full state for check cases and tools (runtime/fdm_io reads it from JSON): everything
// explicit, nothing trimmed.
struct InitialState {
  Geodetic position;  // latitude/longitude used on WGS-84; on the flat Earth see north/east
  double north = 0, east = 0;
  EulerAngles attitude;                                   // relative to local NED
  Eigen::Vector3d v_body = Eigen::Vector3d::Zero();       // m/s, Earth-relative, body axes
  Eigen::Vector3d omega_body = Eigen::Vector3d::Zero();   // rad/s, w.r.t. the inertial frame
  double engine_rpm = 0;
  Controls controls;
};

// `s.north`/`s.east` are used on the flat Earth, `s.position` on WGS-84; engine_rpm is ignored
// (the caller sets the engine state).
StateVector state_vector_of(const InitialState& s, EarthModel earth);

// The body rates, with respect to inertial space, of a vehicle that does not rotate relative to
// the local North-East-Down frame it flies through: the Earth's rotation plus the transport
// rate of the frame (v_ned over the meridian and prime-vertical radii). rad/s, body axes.
Eigen::Vector3d ned_fixed_body_rates(const Geodetic& p, const Eigen::Vector3d& v_ned, const Eigen::Matrix3d& c_ned_body);

}  // namespace fvss::fdm
