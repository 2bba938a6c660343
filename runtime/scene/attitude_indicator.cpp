#include "runtime/scene/attitude_indicator.h"

#include <cmath>
#include <cstdio>
#include <numbers>

namespace fvss::scene {
namespace {

constexpr float kDeg = std::numbers::pi_v<float> / 180;
const osg::Vec4 kSky(0.16f, 0.45f, 0.80f, 1), kGround(0.48f, 0.30f, 0.13f, 1), kWhite(0.97f, 0.97f, 0.95f, 1);
const osg::Vec4 kBezel(0.07f, 0.07f, 0.08f, 1), kSymbol(1.0f, 0.62f, 0.05f, 1);

osg::Vec2 rotate(const osg::Vec2& v, float a) {
  return osg::Vec2(v.x() * std::cos(a) - v.y() * std::sin(a), v.x() * std::sin(a) + v.y() * std::cos(a));
}

// Side of p relative to the directed line (point, along): negative is to the right (below).
float side(const osg::Vec2& p, const osg::Vec2& point, const osg::Vec2& along) {
  const osg::Vec2 d = p - point;
  return along.x() * d.y() - along.y() * d.x();
}

void ladder(Canvas& canvas, TextPool& text, const AttitudeIndicatorLayout& l, float pitch_deg, float roll) {
  const float px_per_deg = l.radius / l.degrees_visible;
  for (int a = -90; a <= 90; a += 5) {
    if (a == 0) continue;
    const float offset = (a - pitch_deg) * px_per_deg;  // along the ladder's up axis from the centre
    if (std::abs(offset) > l.radius * 0.62f) continue;
    const float half = (a % 10 == 0 ? 0.30f : 0.15f) * l.radius;
    const osg::Vec2 left = l.centre + rotate(osg::Vec2(-half, offset), roll);
    const osg::Vec2 right = l.centre + rotate(osg::Vec2(half, offset), roll);
    canvas.line(left, right, 2.0f, kWhite);
    if (a % 10 != 0) continue;
    char label[8];
    std::snprintf(label, sizeof label, "%d", std::abs(a));
    const float size = l.radius * 0.13f;
    text.add(l.centre + rotate(osg::Vec2(-half - size * 0.9f, offset), roll), label, size, kWhite,
             osgText::Text::CENTER_CENTER, roll);
    text.add(l.centre + rotate(osg::Vec2(half + size * 0.9f, offset), roll), label, size, kWhite,
             osgText::Text::CENTER_CENTER, roll);
  }
}

void roll_scale(Canvas& canvas, const AttitudeIndicatorLayout& l, float roll) {
  for (int a : {-60, -45, -30, -20, -10, 0, 10, 20, 30, 45, 60}) {
    const float len = (a % 30 == 0 ? 0.13f : 0.07f) * l.radius;
    const osg::Vec2 dir = rotate(osg::Vec2(0, 1), a * kDeg);
    canvas.line(l.centre + dir * (l.radius * 0.97f), l.centre + dir * (l.radius * 0.97f - len), 2.5f, kWhite);
  }
  // The pointer turns with the sky: it points at the bank angle on the fixed scale.
  const osg::Vec2 tip = l.centre + rotate(osg::Vec2(0, l.radius * 0.80f), roll);
  const osg::Vec2 b1 = l.centre + rotate(osg::Vec2(-l.radius * 0.06f, l.radius * 0.70f), roll);
  const osg::Vec2 b2 = l.centre + rotate(osg::Vec2(l.radius * 0.06f, l.radius * 0.70f), roll);
  canvas.fill_convex({tip, b1, b2}, kSymbol);
}

void aircraft_symbol(Canvas& canvas, const AttitudeIndicatorLayout& l) {
  const float r = l.radius;
  const osg::Vec2 c = l.centre;
  canvas.line(c + osg::Vec2(-0.55f * r, 0), c + osg::Vec2(-0.22f * r, 0), 5, kSymbol);
  canvas.line(c + osg::Vec2(0.22f * r, 0), c + osg::Vec2(0.55f * r, 0), 5, kSymbol);
  canvas.line(c + osg::Vec2(-0.22f * r, 0), c + osg::Vec2(-0.11f * r, -0.09f * r), 5, kSymbol);
  canvas.line(c + osg::Vec2(0.22f * r, 0), c + osg::Vec2(0.11f * r, -0.09f * r), 5, kSymbol);
  canvas.line(c + osg::Vec2(-0.11f * r, -0.09f * r), c + osg::Vec2(0, 0), 5, kSymbol);
  canvas.line(c + osg::Vec2(0.11f * r, -0.09f * r), c + osg::Vec2(0, 0), 5, kSymbol);
  canvas.fill_disc(c, 0.03f * r, kSymbol, 16);
}

}  // namespace

std::vector<osg::Vec2> disc_below_line(const osg::Vec2& centre, float radius, const osg::Vec2& point,
                                       const osg::Vec2& along, int segments) {
  std::vector<osg::Vec2> out;
  for (int i = 0; i < segments; ++i) {
    const float a0 = 2 * std::numbers::pi_v<float> * i / segments;
    const float a1 = 2 * std::numbers::pi_v<float> * (i + 1) / segments;
    const osg::Vec2 p0 = centre + osg::Vec2(std::cos(a0), std::sin(a0)) * radius;
    const osg::Vec2 p1 = centre + osg::Vec2(std::cos(a1), std::sin(a1)) * radius;
    const float s0 = side(p0, point, along), s1 = side(p1, point, along);
    if (s0 <= 0) out.push_back(p0);
    if ((s0 <= 0) != (s1 <= 0)) out.push_back(p0 + (p1 - p0) * (s0 / (s0 - s1)));  // the horizon crosses the edge
  }
  return out;
}

void draw_attitude_indicator(Canvas& canvas, TextPool& text, const AttitudeIndicatorLayout& l, double pitch,
                             double roll_rad) {
  // On the dial the world turns the other way: a right bank turns the horizon anticlockwise.
  const float roll = static_cast<float>(roll_rad);
  const float pitch_deg = static_cast<float>(pitch) / kDeg;
  const float px_per_deg = l.radius / l.degrees_visible;
  canvas.fill_disc(l.centre, l.radius * 1.08f, kBezel, 64);
  canvas.fill_disc(l.centre, l.radius, kSky, 64);
  const osg::Vec2 along = rotate(osg::Vec2(1, 0), roll);
  const osg::Vec2 horizon_point = l.centre + rotate(osg::Vec2(0, -pitch_deg * px_per_deg), roll);
  const std::vector<osg::Vec2> ground = disc_below_line(l.centre, l.radius, horizon_point, along);
  if (ground.size() >= 3) canvas.fill_convex(ground, kGround);
  // The horizon line, where it lies inside the dial.
  const osg::Vec2 d = horizon_point - l.centre;
  const float dist = std::abs(d.x() * along.y() - d.y() * along.x());
  if (dist < l.radius) {
    const float half = std::sqrt(l.radius * l.radius - dist * dist);
    const float t = d * along;
    canvas.line(l.centre + along * (t - half), l.centre + along * (t + half), 2.5f, kWhite);
  }
  ladder(canvas, text, l, pitch_deg, roll);
  roll_scale(canvas, l, roll);
  aircraft_symbol(canvas, l);
}

}  // namespace fvss::scene
