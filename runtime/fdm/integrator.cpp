#include "runtime/fdm/integrator.h"

#include <cmath>
#include <numbers>

namespace fvss::fdm {

const char* integrator_name(Integrator i) {
  switch (i) {
    case Integrator::kRk4: return "rk4";
    case Integrator::kHeun: return "heun";
    case Integrator::kEuler: return "euler";
  }
  return "?";
}

namespace {

void finish_step(StateVector& x) {
  attitude(x).normalize();
  double& engine = x[state_index::kEngineSpeed];
  if (engine < 0) engine = 0;
  double& angle = x[state_index::kPropellerAngle];
  angle = std::fmod(angle, 2 * std::numbers::pi);
  if (angle < 0) angle += 2 * std::numbers::pi;
}

}  // namespace

void integrate_step(Integrator method, FlightModel& model, const StepInputs& in, double t, double dt,
                    StateVector& x) {
  StateVector k1;
  model.derivatives(t, x, in, k1, nullptr);
  integrate_step(method, model, in, t, dt, k1, x);
}

void integrate_step(Integrator method, FlightModel& model, const StepInputs& in, double t, double dt,
                    const StateVector& k1, StateVector& x) {
  StateVector k2, k3, k4;
  switch (method) {
    case Integrator::kEuler:
      x += dt * k1;
      break;
    case Integrator::kHeun:
      model.derivatives(t + dt, x + dt * k1, in, k2, nullptr);
      x += 0.5 * dt * (k1 + k2);
      break;
    case Integrator::kRk4:
      model.derivatives(t + 0.5 * dt, x + 0.5 * dt * k1, in, k2, nullptr);
      model.derivatives(t + 0.5 * dt, x + 0.5 * dt * k2, in, k3, nullptr);
      model.derivatives(t + dt, x + dt * k3, in, k4, nullptr);
      x += (dt / 6.0) * (k1 + 2.0 * k2 + 2.0 * k3 + k4);
      break;
  }
  finish_step(x);
}

}  // namespace fvss::fdm
