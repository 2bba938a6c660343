// From an explicit initial state (simulation.h's InitialState) to the integrated state vector:
// on the flat Earth NED from the origin; on WGS-84 in ECI, which coincides with ECEF at t = 0.
// Shared by the Simulation's reset and the trims that search over initial states.
#pragma once

#include <Eigen/Core>

#include "runtime/fdm/earth.h"
#include "runtime/fdm/simulation.h"
#include "runtime/fdm/state.h"

namespace fvss::fdm {

// `s.north`/`s.east` are used on the flat Earth, `s.position` on WGS-84; engine_rpm is ignored
// (the caller sets the engine state).
StateVector state_vector_of(const InitialState& s, EarthModel earth);

// The body rates, with respect to inertial space, of a vehicle that does not rotate relative to
// the local North-East-Down frame it flies through: the Earth's rotation plus the transport
// rate of the frame (v_ned over the meridian and prime-vertical radii). rad/s, body axes.
Eigen::Vector3d ned_fixed_body_rates(const Geodetic& p, const Eigen::Vector3d& v_ned, const Eigen::Matrix3d& c_ned_body);

}  // namespace fvss::fdm
