// Statistics of rectangles of a screenshot, to assert what a picture shows: sky, terrain,
// instruments. Rectangles are fractions of the width and height, measured from the TOP-left
// corner as a person looks at the picture.
#pragma once

#include <osg/Image>
#include <osg/Vec3>

#include <functional>
#include <string>

namespace fvss::test {

struct Region {
  double x0, y0, x1, y1;  // fractions; y from the top
};

struct RegionStats {
  osg::Vec3 mean;        // RGB in 0..1
  double luminance_sd = 0;
  int pixels = 0;
};

osg::ref_ptr<osg::Image> read_png(const std::string& path);
RegionStats region_stats(const osg::Image& image, const Region& region);
// Mean absolute colour difference (0..1, averaged over R, G, B) between each pixel of the region
// and its right and lower neighbours: detail at the scale of pixels (field edges, roads, town
// blocks) that smooth gradients of haze, tint and hillshade do not have.
double fine_detail(const osg::Image& image, const Region& region);
// Pixels of the region whose RGB (0..1) satisfies `test`.
int count_pixels(const osg::Image& image, const Region& region, const std::function<bool(const osg::Vec3&)>& test);
// Within `tolerance` of `color` in every channel.
std::function<bool(const osg::Vec3&)> near_color(const osg::Vec3& color, float tolerance);

}  // namespace fvss::test
