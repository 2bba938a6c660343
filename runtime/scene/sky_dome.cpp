#include "runtime/scene/sky_dome.h"

#include <osg/Depth>
#include <osg/Geometry>

#include <algorithm>
#include <cmath>
#include <numbers>

namespace fvss::scene {
namespace {

constexpr int kSegments = 72;   // around the horizon
constexpr int kRings = 28;      // from below the horizon to the zenith
constexpr float kLowest = -0.35f;  // rad: the dome dips below the horizon (20 deg)
constexpr float kSunRadius = 0.014f;  // rad: larger than the real 0.0047 so it reads on screen

osg::Vec4 sky_color(const SkyColors& c, const osg::Vec3& dir, const osg::Vec3& sun) {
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
  for (int r = 0; r <= kRings; ++r) {
    // Rings bunch up near the horizon, where the colour changes fastest; ring 1 is the horizon.
    const float elevation = r == 0 ? kLowest : std::numbers::pi_v<float> / 2 * std::pow((r - 1) / float(kRings - 1), 1.6f);
    for (int s = 0; s <= kSegments; ++s) {
      const float azimuth = 2 * std::numbers::pi_v<float> * s / kSegments;
      const osg::Vec3 dir(std::cos(elevation) * std::sin(azimuth), std::cos(elevation) * std::cos(azimuth),
                          std::sin(elevation));
      vertices->push_back(dir * radius);
      rgba->push_back(sky_color(colors, dir, sun));
    }
  }
  osg::ref_ptr<osg::DrawElementsUShort> triangles = new osg::DrawElementsUShort(GL_TRIANGLES);
  for (int r = 0; r < kRings; ++r)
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
