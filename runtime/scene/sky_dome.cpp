#include "runtime/scene/sky_dome.h"

#include <osg/Depth>
#include <osg/Geometry>

#include <algorithm>
#include <cmath>
#include <numbers>

namespace fvss::scene {
namespace {

constexpr int kSegments = 72;   // around the horizon
constexpr int kRings = 28;      // from the horizon to the zenith
constexpr int kBelowRings = 6;  // from the nadir up to the horizon
constexpr float kSunRadius = 0.014f;  // rad: larger than the real 0.0047 so it reads on screen

// Below the horizon the dome is what the ground looks like through haze: the fog colour on the
// horizon ring, darkening and tinting towards soil and crops as the view looks down (a quarter
// of the way at 5 degrees, 75 % from 20 degrees on). Only a hole in the terrain (the database's
// edge, or where no source reached) shows it: distant ground, not sky.
osg::Vec3 ground_haze(const SkyColors& c, float down) {
  const osg::Vec3 ground(c.horizon.x() * 0.50f, c.horizon.y() * 0.55f, c.horizon.z() * 0.36f);
  const float w = 0.75f * std::min(down * 2.9f, 1.0f);
  return c.horizon * (1 - w) + ground * w;
}

osg::Vec4 sky_color(const SkyColors& c, const osg::Vec3& dir, const osg::Vec3& sun) {
  if (dir.z() < 0) {
    const osg::Vec3 g = ground_haze(c, -dir.z());
    return osg::Vec4(g, 1.0f);
  }
  const float up = std::max(dir.z(), 0.0f);
  // Saturation increases quickly above the horizon, as in a real sky (an exponent below 1).
  const float t = std::pow(up, 0.45f);
  osg::Vec3 color = c.horizon * (1 - t) + c.zenith * t;
  const float toward_sun = std::max(dir * sun, 0.0f);
  const float fade_in = std::min(up / 0.05f, 1.0f);  // zero on the horizon ring: it stays fog-coloured
  color += c.sun_glow * (std::pow(toward_sun, 6.0f) * 0.8f + std::pow(toward_sun, 64.0f) * 1.5f) * fade_in;
  return osg::Vec4(std::min(color.x(), 1.0f), std::min(color.y(), 1.0f), std::min(color.z(), 1.0f), 1.0f);
}

osg::ref_ptr<osg::Geometry> dome(const SkyColors& colors, const osg::Vec3& sun, float radius) {
  osg::ref_ptr<osg::Vec3Array> vertices = new osg::Vec3Array;
  osg::ref_ptr<osg::Vec4Array> rgba = new osg::Vec4Array;
  const int rings = kBelowRings + kRings;
  for (int r = 0; r <= rings; ++r) {
    // Rings bunch up near the horizon, where the colour changes fastest; ring kBelowRings is the
    // horizon, ring 0 the nadir.
    const float from_horizon = r < kBelowRings ? -std::pow((kBelowRings - r) / float(kBelowRings), 1.6f)
                                               : std::pow((r - kBelowRings) / float(kRings), 1.6f);
    const float elevation = std::numbers::pi_v<float> / 2 * from_horizon;
    for (int s = 0; s <= kSegments; ++s) {
      const float azimuth = 2 * std::numbers::pi_v<float> * s / kSegments;
      const osg::Vec3 dir(std::cos(elevation) * std::sin(azimuth), std::cos(elevation) * std::cos(azimuth),
                          std::sin(elevation));
      vertices->push_back(dir * radius);
      rgba->push_back(sky_color(colors, dir, sun));
    }
  }
  osg::ref_ptr<osg::DrawElementsUShort> triangles = new osg::DrawElementsUShort(GL_TRIANGLES);
  for (int r = 0; r < rings; ++r)
    for (int s = 0; s < kSegments; ++s) {
      const int a = r * (kSegments + 1) + s, b = a + kSegments + 1;
      for (int i : {a, a + 1, b + 0, b + 0, a + 1, b + 1}) triangles->push_back(static_cast<unsigned short>(i));
    }
  osg::ref_ptr<osg::Geometry> g = new osg::Geometry;
  g->setVertexArray(vertices);
  g->setColorArray(rgba, osg::Array::BIND_PER_VERTEX);
  g->addPrimitiveSet(triangles);
  g->setUseVertexBufferObjects(true);
  return g;
}

osg::ref_ptr<osg::Geometry> sun_disc(const osg::Vec3& sun, float radius) {
  osg::Vec3 side = sun ^ osg::Vec3(0, 0, 1);
  if (side.length2() < 1e-6f) side = osg::Vec3(1, 0, 0);
  side.normalize();
  const osg::Vec3 up = side ^ sun;
  const osg::Vec3 centre = sun * (radius * 0.98f);
  const float r = radius * kSunRadius;
  osg::ref_ptr<osg::Vec3Array> vertices = new osg::Vec3Array;
  vertices->push_back(centre);
  for (int i = 0; i <= 32; ++i) {
    const float a = 2 * std::numbers::pi_v<float> * i / 32;
    vertices->push_back(centre + side * (r * std::cos(a)) + up * (r * std::sin(a)));
  }
  osg::ref_ptr<osg::Vec4Array> rgba = new osg::Vec4Array;
  rgba->push_back(osg::Vec4(1.0f, 0.98f, 0.90f, 1.0f));
  osg::ref_ptr<osg::Geometry> g = new osg::Geometry;
  g->setVertexArray(vertices);
  g->setColorArray(rgba, osg::Array::BIND_OVERALL);
  g->addPrimitiveSet(new osg::DrawArrays(GL_TRIANGLE_FAN, 0, static_cast<int>(vertices->size())));
  g->getOrCreateStateSet()->setRenderBinDetails(-9, "RenderBin");  // over the dome
  return g;
}

}  // namespace

osg::ref_ptr<osg::MatrixTransform> make_sky_dome(const SkyColors& colors, const osg::Vec3& sun_direction,
                                                 float radius_m) {
  osg::ref_ptr<osg::MatrixTransform> node = new osg::MatrixTransform;
  node->setName("fvss sky");
  node->addChild(dome(colors, sun_direction, radius_m));
  if (sun_direction.z() > -kSunRadius) node->addChild(sun_disc(sun_direction, radius_m));
  node->setCullingActive(false);
  osg::StateSet* state = node->getOrCreateStateSet();
  state->setMode(GL_LIGHTING, osg::StateAttribute::OFF | osg::StateAttribute::PROTECTED);
  state->setMode(GL_FOG, osg::StateAttribute::OFF | osg::StateAttribute::PROTECTED);
  state->setMode(GL_CULL_FACE, osg::StateAttribute::OFF);
  state->setMode(GL_DEPTH_TEST, osg::StateAttribute::OFF);
  state->setAttributeAndModes(new osg::Depth(osg::Depth::ALWAYS, 0, 1, false));
  state->setRenderBinDetails(-10, "RenderBin");
  return node;
}

}  // namespace fvss::scene
