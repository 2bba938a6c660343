// A piston engine driving a fixed-pitch propeller.
// Engine: indicated power proportional to throttle (above an idle floor), to crankshaft speed
// (constant torque, the shape of a normally aspirated engine's full-throttle curve) and to the
// Gagg-Ferrar density factor (sigma - 0.117) / 0.883; friction power grows with speed squared;
// with the ignition off compression adds a drag at low speed, so a dead engine stops.
// Propeller: thrust CT(J) rho n^2 D^4 and power CP(J) rho n^3 D^5 at advance ratio J = V/(n D).
// The crankshaft speed is a state: I dOmega/dt = Q_engine - Q_propeller.
#pragma once

#include <Eigen/Core>
#include <cstddef>

#include "runtime/fdm/vehicle.h"

namespace fvss::fdm {

struct PropulsionInput {
  double throttle = 0;      // 0..1
  bool ignition = true;
  double engine_speed = 0;  // rad/s
  double density = 0;       // kg/m^3
  double axial_airspeed = 0;  // m/s, air velocity into the propeller disc along its axis
};

struct PropulsionOutput {
  double thrust = 0;           // N along the propeller axis
  double engine_torque = 0;    // N m delivered to the shaft (the airframe feels its reaction)
  double propeller_torque = 0; // N m absorbed by the propeller
  double engine_power = 0;     // W shaft power
  double advance_ratio = 0;
  double engine_acceleration = 0;  // rad/s^2
};

struct PropellerCursors {
  std::size_t thrust = 0, power = 0;
};

PropulsionOutput propulsion(const Powerplant& p, const PropulsionInput& in, PropellerCursors& cursors);

// The crankshaft speed at which engine and propeller torques balance (rad/s), by bisection
// up to twice the rated speed; 0 when the engine cannot turn the propeller at all.
double equilibrium_engine_speed(const Powerplant& p, double throttle, bool ignition, double density,
                                double axial_airspeed);

// Gagg-Ferrar: fraction of sea-level power available at density ratio sigma.
double gagg_ferrar(double sigma);

}  // namespace fvss::fdm
