// What the pilot flies, as a trimmed aircraft has it: each control surface rests at its trim
// (elevator, aileron, rudder: where it stays with the hands off) and the stick and pedals move it
// from there; throttle, flaps, gear and brakes are set where the pilot leaves them. So a stick
// that springs back returns the surface to its trim, not to zero, and an aircraft trimmed for
// level flight stays level with nobody touching anything. All values in the pilot's sense and
// normalised as fdm::Controls (elevator +1 full stick back, aileron +1 full right, rudder +1 full
// right pedal).
#pragma once

#include "runtime/fdm/controls.h"

namespace fvss::flight {

// How fast a held trim control (key, hat) moves a trim: a tenth of the travel a second, full
// travel in ten seconds, slow as a trim wheel is.
inline constexpr double kTrimRatePerSecond = 0.1;

// Stick and pedal deflection from the trim.
struct StickInput {
  double elevator = 0;
  double aileron = 0;
  double rudder = 0;
};

struct PilotControls {
  // Hands off: the surfaces at their trim, and the throttle, flaps, gear and brakes as set.
  fdm::Controls hands_off;
  StickInput stick;

  // Trimmed at `controls` (the trim's solution, or where the autopilot left the surfaces), hands
  // off the stick.
  static PilotControls trimmed_at(const fdm::Controls& controls);

  // Trim plus stick, each surface within -1..1; the nose wheel follows the rudder.
  fdm::Controls commanded() const;
  // "Trim to current": what the surfaces are commanded to now becomes their trim, the stick
  // centred, so the aircraft holds what the pilot was holding.
  void trim_to_current();
  // Moves a trim by `step` (normalised), keeping it within -1..1.
  void trim_elevator(double step);
  void trim_aileron(double step);
  void trim_rudder(double step);
};

}  // namespace fvss::flight
