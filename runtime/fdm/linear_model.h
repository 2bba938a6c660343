// The flight model linearised about a trim, and its modes of motion.
// States of the linear model (flat Earth, body axes):
//   u, v, w (m/s), p, q, r (rad/s), phi, theta, psi (rad), north, east, altitude (m),
//   engine speed (rad/s)
// A is the Jacobian of their rates at the trim, by central differences through the full
// nonlinear model (so it holds every term the simulation has: thrust, gyroscopics, Ixz).
// Modes are classified by their eigenvectors: longitudinal when the motion is mostly in
// u, w, q, theta (scaled by V and c/2V), lateral otherwise; the short period is the fastest
// longitudinal oscillation, the phugoid the slowest.
#pragma once

#include <Eigen/Core>
#include <complex>
#include <vector>

#include "formats/result.h"
#include "runtime/fdm/flight_model.h"
#include "runtime/fdm/trim.h"

namespace fvss::fdm {

inline constexpr int kLinearStates = 13;
using LinearMatrix = Eigen::Matrix<double, kLinearStates, kLinearStates>;

LinearMatrix linearize(FlightModel& flat_model, const TrimResult& trim);

struct Mode {
  std::complex<double> eigenvalue;
  double natural_frequency = 0;  // rad/s
  double damping_ratio = 0;
  double period = 0;             // s, of the damped oscillation (0 if not oscillatory)
};
Mode mode_of(std::complex<double> eigenvalue);

struct FlightModes {
  Mode short_period, phugoid, dutch_roll;
  std::vector<std::complex<double>> eigenvalues;  // all of them
};
Result<FlightModes> flight_modes(const LinearMatrix& a, const TrimResult& trim, double chord, double span);

// Continuous-time eigenvalues of a sum of damped exponentials sampled every dt (Prony's
// method: least-squares linear prediction of the given order, roots of its polynomial).
// Used to measure modes from a simulated time history, independently of linearize().
std::vector<std::complex<double>> fit_exponentials(const std::vector<double>& samples, double dt, int order);

}  // namespace fvss::fdm
