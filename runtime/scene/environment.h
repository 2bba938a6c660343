// The weather and the time of day as the scene shows them: the sky dome, the sun's light from
// its position at the region's latitude/longitude and the configured instant, fog with the
// configured visibility (exponential-squared, reaching the 5 % contrast threshold at the
// visibility; its colour is the sky's horizon and the clear colour), and an optional cloud layer.
//
// Use: add node() under the scene root, call apply() once on the root's state and the main
// camera, and follow() from the update traversal with the eye position.
#pragma once

#include <osg/Camera>
#include <osg/Group>
#include <osg/LightSource>
#include <osg/MatrixTransform>
#include <osg/ref_ptr>

#include <optional>

#include <osg/Fog>
#include <osg/Uniform>

#include "runtime/scene/cloud_layer.h"
#include "runtime/scene/haze.h"
#include "runtime/scene/sky_colors.h"
#include "runtime/scene/solar_position.h"

namespace fvss::scene {

struct EnvironmentSettings {
  SolarPosition sun;               // azimuth from true north
  double grid_convergence = 0;     // rad, true north to the database frame's +y (formats/geo_frame.h)
  double visibility_m = 30000;
  double ground_m = 0;             // where the visibility holds: the region's low ground
  std::optional<double> cloud_base_msl_m;
  double cloud_coverage = 0.4;
  double sky_radius_m = 50000;     // inside the far plane
};

class Environment {
 public:
  explicit Environment(const EnvironmentSettings& settings);

  osg::Group* node() const { return root_.get(); }
  // Fog, the haze uniform and the sun's light on the scene's state, the horizon as the
  // camera's clear colour.
  void apply(osg::StateSet& scene_state, osg::Camera& camera) const;
  // Sky and clouds around the eye; the fog and haze for its height.
  void follow(const osg::Vec3d& eye);

  const SkyColors& colors() const { return colors_; }
  osg::Vec3 sun_direction() const { return sun_direction_; }  // unit, database axes
  const Haze& haze() const { return haze_; }
  double fog_density() const { return fog_->getDensity(); }  // per m, for the eye's last height

 private:
  void set_eye_height(double eye_m);

  EnvironmentSettings settings_;
  SkyColors colors_;
  osg::Vec3 sun_direction_;
  Haze haze_;
  osg::ref_ptr<osg::Fog> fog_;
  osg::ref_ptr<osg::Uniform> haze_uniform_;
  osg::ref_ptr<osg::Group> root_;
  osg::ref_ptr<osg::MatrixTransform> sky_;
  osg::ref_ptr<osg::MatrixTransform> clouds_;
  CloudLayerSettings cloud_settings_;
  osg::ref_ptr<osg::LightSource> sun_light_;
};

}  // namespace fvss::scene
