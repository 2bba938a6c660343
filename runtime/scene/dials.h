// Round cockpit instruments drawn into a Canvas in window pixels: airspeed, altimeter, vertical
// speed, heading and engine speed, in the units the flight information uses (km/h, m, m/s,
// degrees, rpm). Each is a face with its scale and labels and one or two needles.
#pragma once

#include <osg/Vec2>

#include <string>

#include "runtime/scene/hud_canvas.h"

namespace fvss::scene {

struct DialLayout {
  osg::Vec2 centre;
  float radius = 80;
};

void draw_airspeed_indicator(Canvas& c, TextPool& t, const DialLayout& l, double airspeed_km_h);
void draw_altimeter(Canvas& c, TextPool& t, const DialLayout& l, double altitude_m);
void draw_vertical_speed_indicator(Canvas& c, TextPool& t, const DialLayout& l, double vertical_speed_m_s);
void draw_heading_indicator(Canvas& c, TextPool& t, const DialLayout& l, double heading_deg);
void draw_tachometer(Canvas& c, TextPool& t, const DialLayout& l, double rpm);

}  // namespace fvss::scene
