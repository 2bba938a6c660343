#include "runtime/flight/pilot_controls.h"

#include <algorithm>

namespace fvss::flight {
namespace {

double surface(double value) { return std::clamp(value, -1.0, 1.0); }

}  // namespace

PilotControls PilotControls::trimmed_at(const fdm::Controls& controls) {
  PilotControls p;
  p.hands_off = controls;
  return p;
}

fdm::Controls PilotControls::commanded() const {
  fdm::Controls c = hands_off;
  c.elevator = surface(hands_off.elevator + stick.elevator);
  c.aileron = surface(hands_off.aileron + stick.aileron);
  c.rudder = surface(hands_off.rudder + stick.rudder);
  c.steering = c.rudder;
  return c;
}

void PilotControls::trim_to_current() {
  hands_off = commanded();
  stick = StickInput{};
}

void PilotControls::trim_elevator(double step) { hands_off.elevator = surface(hands_off.elevator + step); }
void PilotControls::trim_aileron(double step) { hands_off.aileron = surface(hands_off.aileron + step); }
void PilotControls::trim_rudder(double step) { hands_off.rudder = surface(hands_off.rudder + step); }

}  // namespace fvss::flight
