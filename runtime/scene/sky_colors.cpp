#include "runtime/scene/sky_colors.h"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace fvss::scene {
namespace {

constexpr double kDeg = std::numbers::pi / 180.0;

double smoothstep(double e0, double e1, double x) {
  const double t = std::clamp((x - e0) / (e1 - e0), 0.0, 1.0);
  return t * t * (3 - 2 * t);
}

osg::Vec3 mix(const osg::Vec3& a, const osg::Vec3& b, double t) {
  return a * static_cast<float>(1 - t) + b * static_cast<float>(t);
}

// Sky palettes by time of day.
const osg::Vec3 kZenithDay(0.20f, 0.38f, 0.72f), kHorizonDay(0.66f, 0.76f, 0.88f);
const osg::Vec3 kZenithDusk(0.17f, 0.23f, 0.42f), kHorizonDusk(0.86f, 0.60f, 0.42f);
const osg::Vec3 kZenithNight(0.010f, 0.015f, 0.040f), kHorizonNight(0.030f, 0.040f, 0.070f);
const osg::Vec3 kHaze(0.74f, 0.76f, 0.79f);

}  // namespace

SkyColors sky_colors(double elevation, double visibility_m) {
  const double el = elevation / kDeg;
  SkyColors c;
  if (el >= 0) {
    const double t = smoothstep(0, 14, el);
    c.zenith = mix(kZenithDusk, kZenithDay, t);
    c.horizon = mix(kHorizonDusk, kHorizonDay, t);
  } else {
    const double t = smoothstep(-14, 0, el);
    c.zenith = mix(kZenithNight, kZenithDusk, t);
    c.horizon = mix(kHorizonNight, kHorizonDusk, t);
  }
  // Haze whitens the horizon: below about 60 km of visibility the aerosol's grey takes over,
  // scaled by daylight so a hazy night stays dark.
  const double haze = smoothstep(60000, 5000, visibility_m);
  const double daylight = smoothstep(-8, 8, el);
  c.horizon = mix(c.horizon, kHaze * static_cast<float>(0.15 + 0.85 * daylight), 0.7 * haze);
  c.zenith = mix(c.zenith, c.horizon, 0.35 * haze);
  c.sun_glow = mix(osg::Vec3(0.45f, 0.25f, 0.10f), osg::Vec3(0.30f, 0.28f, 0.22f), smoothstep(0, 20, el)) *
               static_cast<float>(smoothstep(-6, 2, el));
  const double sun = smoothstep(-1, 10, el);
  c.sun_diffuse = mix(osg::Vec3(1.0f, 0.62f, 0.36f), osg::Vec3(1.0f, 0.97f, 0.92f), smoothstep(0, 25, el)) *
                  static_cast<float>(0.95 * sun);
  c.ambient = mix(osg::Vec3(0.05f, 0.06f, 0.09f), osg::Vec3(0.36f, 0.38f, 0.42f), smoothstep(-10, 15, el));
  c.cloud = c.sun_diffuse * 0.75f + c.ambient * 0.9f;
  return c;
}

double fog_density_exp2(double visibility_m) { return std::sqrt(std::log(20.0)) / visibility_m; }

}  // namespace fvss::scene
