#include "runtime/scene/cockpit_frame.h"

#include <cmath>
#include <vector>

namespace fvss::scene {
namespace {
const osg::Vec4 kPanel(0.15f, 0.155f, 0.165f, 1), kShield(0.045f, 0.045f, 0.05f, 1), kFrame(0.10f, 0.10f, 0.11f, 1);
const osg::Vec4 kFrameEdge(0.22f, 0.22f, 0.24f, 1);
}  // namespace

float draw_cockpit_frame(Canvas& c, float w, float h) {
  const float panel = 0.34f * h, bulge = 0.05f * h;
  // The glare shield's top edge rises towards the middle (a parabola), above the panel face.
  constexpr int kSteps = 32;
  std::vector<osg::Vec2> shield{{0, 0}, {w, 0}};
  for (int i = kSteps; i >= 0; --i) {
    const float x = w * i / kSteps, t = 2 * x / w - 1;
    shield.emplace_back(x, panel + bulge * (1 - t * t));
  }
  c.fill_convex(shield, kShield);
  std::vector<osg::Vec2> face{{0, 0}, {w, 0}};
  for (int i = kSteps; i >= 0; --i) {
    const float x = w * i / kSteps, t = 2 * x / w - 1;
    face.emplace_back(x, panel - 0.03f * h + bulge * 0.6f * (1 - t * t));
  }
  c.fill_convex(face, kPanel);
  // Canopy: the windscreen's pillars lean in towards the top bow.
  const float pillar = 0.035f * w;
  c.fill_convex({{0, panel}, {pillar, panel}, {0.13f * w + pillar, h}, {0.13f * w, h}}, kFrame);
  c.fill_convex({{w - pillar, panel}, {w, panel}, {w - 0.13f * w, h}, {w - 0.13f * w - pillar, h}}, kFrame);
  c.fill_rect(0, h - 0.045f * h, w, h, kFrame);
  c.line({0.13f * w + pillar, h - 0.045f * h}, {w - 0.13f * w - pillar, h - 0.045f * h}, 2, kFrameEdge);
  c.line({pillar, panel + 0.02f * h}, {0.13f * w + pillar, h - 0.045f * h}, 2, kFrameEdge);
  c.line({w - pillar, panel + 0.02f * h}, {w - 0.13f * w - pillar, h - 0.045f * h}, 2, kFrameEdge);
  return panel - 0.03f * h;
}

}  // namespace fvss::scene
