// Trim: the steady flight the seed's experiment starts from. Solves, on the flat Earth in still
// air, for the unknowns that make every body acceleration and the engine's acceleration zero:
//   level / climb: alpha, beta, elevator, aileron, rudder, throttle, engine speed (wings level)
//   coordinated turn: alpha, roll, elevator, aileron, rudder, throttle, engine speed (beta = 0)
// Pitch follows from alpha, beta, roll and the flight-path angle (Stevens & Lewis, eq. 3.6-1x);
// in a turn the body rates are those of the steady turn rate. Newton's method on a
// finite-difference Jacobian, with the controls held within their limits.
#pragma once

#include <Eigen/Core>

#include "formats/result.h"
#include "runtime/fdm/controls.h"
#include "runtime/fdm/flight_model.h"
#include "runtime/fdm/state.h"

namespace fvss::fdm {

struct TrimTarget {
  double airspeed = 0;           // m/s true
  double altitude = 0;           // m MSL
  double heading = 0;            // rad
  double flight_path_angle = 0;  // rad, climb positive
  double turn_rate = 0;          // rad/s, right positive; non-zero makes a coordinated turn
  double flaps = 0;              // rad
  bool gear_down = false;
};

struct TrimResult {
  double alpha = 0, beta = 0, pitch = 0, roll = 0;  // rad
  SurfaceDeflections surfaces;
  Controls controls;     // the pilot controls that produce it (elevator, aileron, rudder, throttle)
  double engine_speed = 0;  // rad/s
  // Body accelerations u', v', w' (m/s^2), p', q', r' (rad/s^2) and the engine's (rad/s^2).
  Eigen::Matrix<double, 7, 1> residual = Eigen::Matrix<double, 7, 1>::Zero();
  int iterations = 0;
  StateVector state = StateVector::Zero();  // flat Earth, at north = east = 0
  StepInputs inputs;                         // the inputs held in the trimmed flight
};

// `model` must be a flat-Earth model of the vehicle. The error says what could not be met
// (a control at its limit, no convergence, a stalled wing).
Result<TrimResult> trim(FlightModel& model, const TrimTarget& target);

// Pitch of a flight-path angle gamma at alpha, beta, roll (the rate-of-climb constraint).
double pitch_for_flight_path(double alpha, double beta, double roll, double gamma);

// The state of a steady flight with these angles (used by trim and by the linearisation).
StateVector steady_state(const TrimTarget& target, double alpha, double beta, double roll, double engine_speed);

}  // namespace fvss::fdm
