// Fixed-step integration of the flight model. RK4 is the default; Heun (2nd order) and
// explicit Euler (1st order) are there to compare against (NASA's brick shows the difference).
// After each step the attitude quaternion is renormalised, the engine speed kept >= 0 and the
// propeller angle wrapped to [0, 2 pi).
#pragma once

#include "runtime/fdm/flight_model.h"
#include "runtime/fdm/state.h"

namespace fvss::fdm {

enum class Integrator { kRk4, kHeun, kEuler };

const char* integrator_name(Integrator i);

// Advances x from t to t + dt with the inputs held; k1 is dx/dt at (t, x), which the caller
// has evaluated already (the Simulation looks at its loads for events before stepping).
void integrate_step(Integrator method, FlightModel& model, const StepInputs& in, double t, double dt,
                    const StateVector& k1, StateVector& x);
// The same, evaluating k1 itself.
void integrate_step(Integrator method, FlightModel& model, const StepInputs& in, double t, double dt,
                    StateVector& x);

}  // namespace fvss::fdm
