// The attitude indicator: sky and ground divided by the horizon, which rolls with the aircraft's
// bank and moves with its pitch, a pitch ladder every 5 degrees (labelled every 10), a roll
// scale with its pointer, and the fixed aircraft symbol. Drawn into a Canvas in window pixels.
#pragma once

#include <osg/Vec2>

#include "runtime/scene/hud_canvas.h"

namespace fvss::scene {

struct AttitudeIndicatorLayout {
  osg::Vec2 centre;
  float radius = 100;
  float degrees_visible = 25;  // pitch from the centre to the edge of the dial
};

// pitch and roll in radians (roll positive right wing down, as the flight model's Euler angles).
void draw_attitude_indicator(Canvas& canvas, TextPool& text, const AttitudeIndicatorLayout& layout, double pitch,
                             double roll);

// The disc clipped to the part below the line through `point` with direction `along` (the
// horizon; "below" is to the right of `along`), as a convex polygon; empty when no part is.
std::vector<osg::Vec2> disc_below_line(const osg::Vec2& centre, float radius, const osg::Vec2& point,
                                       const osg::Vec2& along, int segments = 64);

}  // namespace fvss::scene
