// A cloud layer: a flat deck at the cloud base, textured with tileable procedural noise whose
// threshold makes the covered fraction of the texture equal the coverage asked for. It is seen
// from above and below, fogged with the rest, and moved with the eye in whole texture periods
// so the clouds stay put in the world while the deck always reaches the horizon.
#pragma once

#include <osg/Image>
#include <osg/MatrixTransform>
#include <osg/ref_ptr>

#include <cstdint>

namespace fvss::scene {

struct CloudLayerSettings {
  double base_msl_m = 3000;
  double coverage = 0.4;       // 0..1
  double radius_m = 40000;     // of the deck around the eye (beyond the visibility)
  double period_m = 9000;      // the texture's repeat distance
  osg::Vec3 color{1, 1, 1};    // lit colour of the cloud (sky_colors.h)
  std::uint32_t seed = 7;
};

// RGBA8, `size` x `size` (a power of two), tileable; alpha 0 clear sky, 255 cloud.
osg::ref_ptr<osg::Image> make_cloud_image(int size, double coverage, std::uint32_t seed);

osg::ref_ptr<osg::MatrixTransform> make_cloud_layer(const CloudLayerSettings& settings);
// Centres the deck under/over the eye, snapped to the texture's period.
void follow_eye(osg::MatrixTransform& layer, const CloudLayerSettings& settings, const osg::Vec3d& eye);

}  // namespace fvss::scene
