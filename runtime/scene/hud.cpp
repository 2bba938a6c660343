#include "runtime/scene/hud.h"

#include <osg/BlendFunc>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <iterator>
#include <string>

#include "runtime/scene/attitude_indicator.h"
#include "runtime/scene/cockpit_frame.h"
#include "runtime/scene/dials.h"

namespace fvss::scene {
namespace {

const osg::Vec4 kReadout(0.55f, 1.0f, 0.55f, 1), kSystem(0.85f, 0.90f, 1.0f, 1), kAlert(1.0f, 0.25f, 0.15f, 1);
const osg::Vec4 kPanel(0.02f, 0.04f, 0.06f, 0.55f);
constexpr float kMonoAdvance = 0.6f;  // DejaVu Sans Mono: every glyph advances 0.6 em

// A translucent box behind a block of text lines whose first base line is at y_top.
void block_panel(Canvas& c, float x, float y_top, float size, float line, std::size_t lines, std::size_t chars,
                 bool right_aligned) {
  const float width = kMonoAdvance * size * static_cast<float>(chars), pad = size * 0.4f;
  const float x0 = right_aligned ? x - width : x;
  c.fill_rect(x0 - pad, y_top - line * static_cast<float>(lines - 1) - size * 0.35f - pad, x0 + width + pad,
              y_top + size * 0.8f + pad, kPanel);
}

std::size_t longest(const std::string* lines, std::size_t n) {
  std::size_t m = 0;
  for (std::size_t i = 0; i < n; ++i) m = std::max(m, lines[i].size());
  return m;
}

std::string format(const char* fmt, auto... args) {
  char buffer[160];
  std::snprintf(buffer, sizeof buffer, fmt, args...);
  return buffer;
}

void add_to(osg::Camera& camera, osg::Node* node, int bin) {
  node->getOrCreateStateSet()->setRenderBinDetails(bin, "RenderBin");
  camera.addChild(node);
}

}  // namespace

Hud::Hud() : camera_(new osg::Camera), labels_(hud_font(true)), words_(hud_font(false)) {
  camera_->setName("fvss hud");
  camera_->setReferenceFrame(osg::Transform::ABSOLUTE_RF);
  camera_->setViewMatrix(osg::Matrix::identity());
  camera_->setClearMask(GL_DEPTH_BUFFER_BIT);
  camera_->setRenderOrder(osg::Camera::POST_RENDER);
  camera_->setAllowEventFocus(false);
  camera_->setComputeNearFarMode(osg::CullSettings::DO_NOT_COMPUTE_NEAR_FAR);
  osg::StateSet* state = camera_->getOrCreateStateSet();
  state->setMode(GL_LIGHTING, osg::StateAttribute::OFF | osg::StateAttribute::OVERRIDE);
  state->setMode(GL_FOG, osg::StateAttribute::OFF | osg::StateAttribute::OVERRIDE);
  state->setMode(GL_DEPTH_TEST, osg::StateAttribute::OFF | osg::StateAttribute::OVERRIDE);
  state->setMode(GL_CULL_FACE, osg::StateAttribute::OFF | osg::StateAttribute::OVERRIDE);
  state->setAttributeAndModes(new osg::BlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA));
  add_to(*camera_, frame_.node(), 1);
  add_to(*camera_, instruments_.node(), 2);
  add_to(*camera_, labels_.node(), 3);
  add_to(*camera_, words_.node(), 4);
}

void Hud::update(int width, int height, const FlightInformation& f, const SystemInformation& s, bool cockpit,
                 const std::string& message) {
  camera_->setProjectionMatrixAsOrtho2D(0, width, 0, height);
  camera_->setViewport(0, 0, width, height);
  frame_.clear();
  instruments_.clear();
  labels_.clear();
  words_.clear();
  const float w = static_cast<float>(width), h = static_cast<float>(height);
  float panel = 0.21f * h;
  if (cockpit) {
    panel = draw_cockpit_frame(frame_, w, h);
  } else {
    frame_.fill_rect(0, 0, w, panel, osg::Vec4(0.0f, 0.0f, 0.0f, 0.35f));
  }
  instruments(width, panel, f, cockpit);
  text_blocks(width, height, f, s);
  if (!message.empty()) {
    // Mid-screen: below the readout blocks at the top corners (they reach about 0.4 h down),
    // clear of the instrument panel.
    const float size = h * 0.04f, half = 0.29f * size * static_cast<float>(message.size()) + size, y = h * 0.5f;
    frame_.fill_rect(w / 2 - half, y - size, w / 2 + half, y + size, kPanel);
    words_.add(osg::Vec2(w / 2, y), message, size, kAlert, osgText::Text::CENTER_CENTER);
  }
  frame_.commit();
  instruments_.commit();
  labels_.commit();
  words_.commit();
}

void Hud::instruments(int width, float panel, const FlightInformation& f, bool cockpit) {
  const float w = static_cast<float>(width);
  const float radius = std::min(panel * (cockpit ? 0.40f : 0.40f), w / 15.0f);
  const float spacing = radius * 2.5f, y = panel * 0.5f;
  auto centre = [&](int i) { return osg::Vec2(w / 2 + (i - 2.5f) * spacing, y); };
  draw_airspeed_indicator(instruments_, labels_, {centre(0), radius}, f.equivalent_airspeed_km_h);
  draw_attitude_indicator(instruments_, labels_, {centre(1), radius, 25}, f.pitch, f.roll);
  draw_altimeter(instruments_, labels_, {centre(2), radius}, f.altitude_msl_m);
  draw_heading_indicator(instruments_, labels_, {centre(3), radius}, f.heading_deg);
  draw_vertical_speed_indicator(instruments_, labels_, {centre(4), radius}, f.vertical_speed_m_s);
  draw_tachometer(instruments_, labels_, {centre(5), radius}, f.rpm);
}

void Hud::text_blocks(int width, int height, const FlightInformation& f, const SystemInformation& s) {
  const float h = static_cast<float>(height), size = std::max(11.0f, h * 0.022f), line = size * 1.35f;
  const std::string agl = f.height_agl_m ? format("%6.0f m", *f.height_agl_m) : std::string("     -- m");
  const std::string gear = f.gear > 0.99 ? "DOWN" : f.gear < 0.01 ? "UP" : "MOVING";
  const std::string flight[] = {
      format("IAS %5.0f km/h  TAS %5.0f km/h", f.equivalent_airspeed_km_h, f.true_airspeed_km_h),
      format("ALT %6.0f m MSL  AGL %s", f.altitude_msl_m, agl.c_str()),
      format("V/S %+6.1f m/s   HDG %05.1f", f.vertical_speed_m_s, f.heading_deg),
      format("PITCH %+5.1f  ROLL %+6.1f deg", f.pitch * 57.29578, f.roll * 57.29578),
      format("ALPHA %+5.1f  BETA %+5.1f deg", f.alpha_deg, f.beta_deg),
      format("MACH %5.3f    Q %6.2f kPa", f.mach, f.dynamic_pressure_pa / 1000.0),
      f.thrust_n ? format("THR %4.0f %%    THRUST %5.1f kN", f.throttle * 100, *f.thrust_n / 1000.0)
                 : format("THR %4.0f %%    RPM %5.0f", f.throttle * 100, f.rpm),
      format("FLAPS %3.0f %%  GEAR %s%s", f.flaps * 100, gear.c_str(), f.brakes ? "  BRAKES" : ""),
      // Trims in percent of travel, the pilot's sense: elevator + nose up, aileron + right.
      format("TRIM  E %+4.0f  A %+4.0f  R %+4.0f %%", f.elevator_trim * 100, f.aileron_trim * 100, f.rudder_trim * 100),
      format("AP %s%s", f.autopilot.c_str(),
             !f.stability_augmentation ? "" : *f.stability_augmentation ? "  SAS ON" : "  SAS OFF"),
  };
  float y = h - line * 1.2f;
  block_panel(frame_, size, y, size, line, std::size(flight), longest(flight, std::size(flight)), false);
  for (const std::string& text : flight) {
    labels_.add(osg::Vec2(size, y), text, size, kReadout);
    y -= line;
  }
  const float x = static_cast<float>(width) - size;
  const std::string system[] = {
      format("FRAME %5.1f ms", s.frame_ms),
      format("TILES %4zu resident %3zu loading %4zu queued", s.tiles_resident, s.tiles_loading, s.tiles_queued),
      format("TERRAIN %6.1f MiB  RSS %6.1f MiB", s.resident_mib, s.rss_mib),
      format("VIEW %s   T+%7.1f s", s.view.c_str(), f.time_s),
  };
  y = h - line * 1.2f;
  block_panel(frame_, x, y, size, line, std::size(system), longest(system, std::size(system)), true);
  for (const std::string& text : system) {
    labels_.add(osg::Vec2(x, y), text, size, kSystem, osgText::Text::RIGHT_BASE_LINE);
    y -= line;
  }
}

}  // namespace fvss::scene
