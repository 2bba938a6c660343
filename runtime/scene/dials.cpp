#include "runtime/scene/dials.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <string>

namespace fvss::scene {
namespace {

constexpr float kDeg = std::numbers::pi_v<float> / 180;
const osg::Vec4 kFace(0.05f, 0.05f, 0.06f, 1), kBezel(0.16f, 0.16f, 0.17f, 1), kWhite(0.95f, 0.95f, 0.93f, 1);
const osg::Vec4 kGreen(0.15f, 0.75f, 0.25f, 1), kYellow(0.95f, 0.80f, 0.10f, 1), kRed(0.90f, 0.12f, 0.10f, 1);
const osg::Vec4 kArcWhite(0.85f, 0.85f, 0.85f, 1), kNeedle(0.98f, 0.98f, 0.96f, 1);

// A dial angle: clockwise from 12 o'clock, degrees; the screen direction it points to.
osg::Vec2 direction(float clockwise_deg) {
  return osg::Vec2(std::sin(clockwise_deg * kDeg), std::cos(clockwise_deg * kDeg));
}

struct Scale {
  double min = 0, max = 1;
  float start_deg = 0, sweep_deg = 300;
  float angle(double v) const {
    return start_deg + sweep_deg * static_cast<float>((std::clamp(v, min, max) - min) / (max - min));
  }
};

void face(Canvas& c, TextPool& t, const DialLayout& l, const char* title, const char* unit) {
  c.fill_disc(l.centre, l.radius * 1.10f, kBezel, 48);
  c.fill_disc(l.centre, l.radius, kFace, 48);
  // Title and unit below the hub, clear of the scale's labels and of the needle's rest positions.
  t.add(l.centre + osg::Vec2(0, -l.radius * 0.20f), title, l.radius * 0.12f, kWhite, osgText::Text::CENTER_CENTER);
  if (unit[0]) t.add(l.centre + osg::Vec2(0, -l.radius * 0.36f), unit, l.radius * 0.11f, kWhite, osgText::Text::CENTER_CENTER);
}

void arc(Canvas& c, const DialLayout& l, const Scale& s, double from, double to, const osg::Vec4& color) {
  const float a0 = s.angle(from), a1 = s.angle(to);
  const int n = std::max(2, static_cast<int>(std::abs(a1 - a0) / 4));
  for (int i = 0; i < n; ++i) {
    const osg::Vec2 d0 = direction(a0 + (a1 - a0) * i / n), d1 = direction(a0 + (a1 - a0) * (i + 1) / n);
    c.fill_convex({l.centre + d0 * (l.radius * 0.86f), l.centre + d0 * (l.radius * 0.96f),
                   l.centre + d1 * (l.radius * 0.96f), l.centre + d1 * (l.radius * 0.86f)}, color);
  }
}

// Ticks every `minor`, long ones and labels every `major`; a label is value / label_divisor.
void ticks(Canvas& c, TextPool& t, const DialLayout& l, const Scale& s, double minor, double major, double label_divisor) {
  const int count = static_cast<int>(std::lround((s.max - s.min) / minor));
  for (int i = 0; i <= count; ++i) {
    const double v = s.min + i * minor;
    if (s.sweep_deg >= 359.9f && i == count) break;  // a full circle: the last tick is the first
    const bool is_major = std::abs(std::remainder(v, major)) < minor * 0.01;
    const osg::Vec2 d = direction(s.angle(v));
    c.line(l.centre + d * (l.radius * (is_major ? 0.76f : 0.84f)), l.centre + d * (l.radius * 0.96f),
           is_major ? 2.5f : 1.5f, kWhite);
    if (!is_major) continue;
    char label[16];
    std::snprintf(label, sizeof label, "%g", std::abs(v) / label_divisor);
    t.add(l.centre + d * (l.radius * 0.60f), label, l.radius * 0.15f, kWhite, osgText::Text::CENTER_CENTER);
  }
}

void needle(Canvas& c, const DialLayout& l, float angle_deg, float length, float width, const osg::Vec4& color) {
  const osg::Vec2 d = direction(angle_deg), n(-d.y(), d.x());
  const osg::Vec2 tip = l.centre + d * (l.radius * length), tail = l.centre - d * (l.radius * 0.15f);
  c.fill_convex({tail + n * width, tail - n * width, tip - n * (width * 0.3f), tip + n * (width * 0.3f)}, color);
  c.fill_disc(l.centre, width * 1.4f, osg::Vec4(0.3f, 0.3f, 0.3f, 1), 16);
}

}  // namespace

void draw_airspeed_indicator(Canvas& c, TextPool& t, const DialLayout& l, double v) {
  // Arcs for the Kitty Hawk 500 (FLIGHT-DATA.md class figures): flaps 100-180, normal 115-300,
  // caution 300-380, never exceed 380 km/h.
  const Scale s{0, 400, 20, 320};
  face(c, t, l, "AIRSPEED", "km/h");
  arc(c, l, s, 100, 180, kArcWhite);
  arc(c, l, s, 115, 300, kGreen);
  arc(c, l, s, 300, 380, kYellow);
  arc(c, l, s, 378, 382, kRed);
  ticks(c, t, l, s, 10, 50, 1);
  needle(c, l, s.angle(v), 0.90f, l.radius * 0.05f, kNeedle);
}

void draw_altimeter(Canvas& c, TextPool& t, const DialLayout& l, double h) {
  const Scale s{0, 1000, 0, 360};
  face(c, t, l, "ALT", "x100 m");
  ticks(c, t, l, s, 20, 100, 100);
  char window[16];
  std::snprintf(window, sizeof window, "%5.0f", h);
  const osg::Vec2 w = l.centre + osg::Vec2(0, l.radius * 0.30f);
  c.fill_rect(w.x() - l.radius * 0.30f, w.y() - l.radius * 0.11f, w.x() + l.radius * 0.30f, w.y() + l.radius * 0.11f,
              osg::Vec4(0.0f, 0.0f, 0.0f, 1));
  t.add(w, window, l.radius * 0.17f, kWhite, osgText::Text::CENTER_CENTER);
  const double hundreds = std::fmod(std::fmod(h, 1000.0) + 1000.0, 1000.0);
  const double thousands = std::fmod(std::fmod(h, 10000.0) + 10000.0, 10000.0) / 10.0;
  needle(c, l, s.angle(thousands), 0.55f, l.radius * 0.07f, kNeedle);
  needle(c, l, s.angle(hundreds), 0.90f, l.radius * 0.045f, kNeedle);
}

void draw_vertical_speed_indicator(Canvas& c, TextPool& t, const DialLayout& l, double vs) {
  // Zero at 9 o'clock; climb clockwise (up), descent anticlockwise.
  const Scale s{-10, 10, 100, 340};
  face(c, t, l, "VERT SPEED", "m/s");
  ticks(c, t, l, s, 1, 2, 1);
  needle(c, l, s.angle(vs), 0.90f, l.radius * 0.05f, kNeedle);
}

void draw_heading_indicator(Canvas& c, TextPool& t, const DialLayout& l, double heading_deg) {
  c.fill_disc(l.centre, l.radius * 1.10f, kBezel, 48);
  c.fill_disc(l.centre, l.radius, kFace, 48);
  // The card turns: the heading flown sits under the lubber line at the top.
  for (int a = 0; a < 360; a += 5) {
    const osg::Vec2 d = direction(static_cast<float>(a - heading_deg));
    const bool major = a % 30 == 0;
    c.line(l.centre + d * (l.radius * (a % 10 == 0 ? 0.80f : 0.87f)), l.centre + d * (l.radius * 0.96f),
           a % 10 == 0 ? 2.0f : 1.2f, kWhite);
    if (!major) continue;
    const char* cardinal = a == 0 ? "N" : a == 90 ? "E" : a == 180 ? "S" : a == 270 ? "W" : nullptr;
    const std::string label = cardinal ? cardinal : std::to_string(a / 10);
    t.add(l.centre + d * (l.radius * 0.62f), label, l.radius * (a % 90 == 0 ? 0.20f : 0.15f),
          a % 90 == 0 ? kYellow : kWhite, osgText::Text::CENTER_CENTER, static_cast<float>(-(a - heading_deg) * kDeg));
  }
  const osg::Vec4 orange(1.0f, 0.62f, 0.05f, 1);
  c.fill_convex({l.centre + osg::Vec2(0, l.radius * 0.98f), l.centre + osg::Vec2(-l.radius * 0.07f, l.radius * 1.1f),
                 l.centre + osg::Vec2(l.radius * 0.07f, l.radius * 1.1f)}, orange);
  c.line(l.centre + osg::Vec2(0, -l.radius * 0.30f), l.centre + osg::Vec2(0, l.radius * 0.35f), 4, orange);
  c.line(l.centre + osg::Vec2(-l.radius * 0.28f, l.radius * 0.08f), l.centre + osg::Vec2(l.radius * 0.28f, l.radius * 0.08f), 4, orange);
  c.line(l.centre + osg::Vec2(-l.radius * 0.12f, -l.radius * 0.26f), l.centre + osg::Vec2(l.radius * 0.12f, -l.radius * 0.26f), 4, orange);
}

void draw_tachometer(Canvas& c, TextPool& t, const DialLayout& l, double rpm) {
  // LE-500 class engine (IO-540): rated 2575 rpm (data/aircraft/kitty_hawk_500.json).
  const Scale s{0, 3000, 225, 270};
  face(c, t, l, "RPM", "x100");
  arc(c, l, s, 2000, 2575, kGreen);
  arc(c, l, s, 2575, 2600, kRed);
  ticks(c, t, l, s, 100, 500, 100);
  needle(c, l, s.angle(rpm), 0.90f, l.radius * 0.05f, kNeedle);
}

}  // namespace fvss::scene
