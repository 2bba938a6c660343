#include "runtime/scene/environment.h"

#include <osg/Fog>
#include <osg/LightModel>

#include <algorithm>
#include <cmath>

#include "runtime/scene/sky_dome.h"

namespace fvss::scene {

Environment::Environment(const EnvironmentSettings& s)
    : settings_(s), colors_(sky_colors(s.sun.elevation, s.visibility_m)), root_(new osg::Group) {
  root_->setName("fvss environment");
  // A true azimuth becomes a grid one by subtracting the convergence (geo_frame.h).
  const double azimuth = s.sun.azimuth - s.grid_convergence;
  sun_direction_ = osg::Vec3(static_cast<float>(std::cos(s.sun.elevation) * std::sin(azimuth)),
                             static_cast<float>(std::cos(s.sun.elevation) * std::cos(azimuth)),
                             static_cast<float>(std::sin(s.sun.elevation)));
  haze_ = Haze::from_visibility(s.visibility_m, s.ground_m);
  fog_ = new osg::Fog;
  fog_->setMode(osg::Fog::EXP);
  fog_->setColor(osg::Vec4(colors_.horizon, 1.0f));
  fog_->setFogCoordinateSource(osg::Fog::FRAGMENT_DEPTH);
  fog_->setDataVariance(osg::Object::DYNAMIC);
  haze_uniform_ = new osg::Uniform(kHazeUniform, osg::Vec4());
  set_eye_height(s.ground_m);

  sky_ = make_sky_dome(colors_, sun_direction_, static_cast<float>(s.sky_radius_m));
  root_->addChild(sky_);

  if (s.cloud_base_msl_m && s.cloud_coverage > 0) {
    cloud_settings_.base_msl_m = *s.cloud_base_msl_m;
    cloud_settings_.coverage = s.cloud_coverage;
    cloud_settings_.radius_m = std::min(s.sky_radius_m * 0.95, s.visibility_m * 1.3 + cloud_settings_.period_m);
    cloud_settings_.color = colors_.cloud;
    clouds_ = make_cloud_layer(cloud_settings_);
    osg::ref_ptr<osg::Fog> deck_fog = new osg::Fog;
    deck_fog->setMode(osg::Fog::EXP2);
    deck_fog->setDensity(static_cast<float>(fog_density_exp2(s.visibility_m)));
    deck_fog->setColor(osg::Vec4(colors_.horizon, 1.0f));
    clouds_->getOrCreateStateSet()->setAttributeAndModes(deck_fog, osg::StateAttribute::ON);
    root_->addChild(clouds_);
  }

  osg::ref_ptr<osg::Light> light = new osg::Light(0);
  light->setPosition(osg::Vec4(sun_direction_, 0.0f));  // directional, world axes
  light->setDiffuse(osg::Vec4(colors_.sun_diffuse, 1.0f));
  light->setAmbient(osg::Vec4(0, 0, 0, 1));
  light->setSpecular(osg::Vec4(colors_.sun_diffuse, 1.0f));
  sun_light_ = new osg::LightSource;
  sun_light_->setLight(light);
  sun_light_->setReferenceFrame(osg::LightSource::RELATIVE_RF);
  sun_light_->setCullingActive(false);
  root_->addChild(sun_light_);
}

void Environment::apply(osg::StateSet& state, osg::Camera& camera) const {
  const osg::Vec4 fog_color(colors_.horizon, 1.0f);
  state.setAttributeAndModes(fog_, osg::StateAttribute::ON);
  state.addUniform(haze_uniform_);
  osg::ref_ptr<osg::LightModel> model = new osg::LightModel;
  model->setAmbientIntensity(osg::Vec4(colors_.ambient, 1.0f));
  state.setAttributeAndModes(model, osg::StateAttribute::ON);
  sun_light_->setStateSetModes(state, osg::StateAttribute::ON);
  state.setMode(GL_LIGHTING, osg::StateAttribute::ON);
  camera.setClearColor(fog_color);
}

void Environment::set_eye_height(double eye_m) {
  fog_->setDensity(static_cast<float>(haze_.mean_extinction_per_m(eye_m, std::min(eye_m, haze_.ground_m))));
  haze_uniform_->set(osg::Vec4(static_cast<float>(haze_.beta_ground_per_m), static_cast<float>(haze_.ground_m),
                               static_cast<float>(haze_.scale_height_m), static_cast<float>(eye_m)));
}

void Environment::follow(const osg::Vec3d& eye) {
  set_eye_height(eye.z());
  sky_->setMatrix(osg::Matrixd::translate(eye));
  if (clouds_) follow_eye(*clouds_, cloud_settings_, eye);
}

}  // namespace fvss::scene
