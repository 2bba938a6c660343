// Trim of a DAVE-ML vehicle with a control law, on the rotating WGS-84 Earth (or the flat one), as NASA's F-16
// check cases define it (NASA/TM-2015-218675, case 11; F16_README: "trim ... using elevator,
// throttle, and pitch attitude"): wings level, straight, unaccelerated flight at a position,
// heading, true airspeed and flight-path angle, with the vehicle not rotating relative to the
// local NED frame. The unknowns are the pitch attitude and the control law's trimmed throttle
// and stick (trimmedPilotControl_throttle/_long), with the pilot's controls centred and the
// augmentation and autopilot off. The residual is the rate of change of the Earth-relative
// velocity in NED axes and the body angular accelerations (6 numbers, SI), minimised in the
// least-squares sense by Gauss-Newton: with the roll held at zero the Earth's rotation leaves a
// tiny side acceleration that three longitudinal unknowns cannot remove, and says how small.
#pragma once

#include <Eigen/Core>

#include "formats/result.h"
#include "runtime/fdm/flight_model.h"
#include "runtime/fdm/initial_state.h"

namespace fvss::fdm {

struct ControlLawTrimTarget {
  Geodetic position;             // latitude, longitude (rad), altitude (m)
  double heading = 0;            // rad true
  double airspeed = 0;           // m/s true (still air: also the ground speed)
  double flight_path_angle = 0;  // rad
  Eigen::Vector3d wind_ned = Eigen::Vector3d::Zero();  // m/s, steady: the airspeed is relative to it
};

struct ControlLawTrim {
  InitialState state;            // ready for Simulation::reset
  daveml::ControlLawInputs law;  // trimmed positions set, augmentation and autopilot off
  double pitch = 0, alpha = 0;   // rad
  double equivalent_airspeed = 0;  // m/s, at the trim (the autopilot's airspeed reference)
  Eigen::Matrix<double, 6, 1> residual = Eigen::Matrix<double, 6, 1>::Zero();  // m/s^2, rad/s^2
  int iterations = 0;
};

// `model` is a model of a vehicle with a DAVE-ML control law, on either Earth: on the flat one
// the NED frame is inertial, so the trimmed body rates are zero.
Result<ControlLawTrim> trim_control_law(FlightModel& model, const ControlLawTrimTarget& target);

}  // namespace fvss::fdm
