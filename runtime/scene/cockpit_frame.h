// What makes the cockpit view read as one: the instrument panel under its glare shield across
// the bottom of the screen, and the canopy's frame (pillars and the top bow) around the view.
#pragma once

#include "runtime/scene/hud_canvas.h"

namespace fvss::scene {

// Returns the panel's height in pixels at its lowest edge (where the instruments go).
float draw_cockpit_frame(Canvas& canvas, float width_px, float height_px);

}  // namespace fvss::scene
