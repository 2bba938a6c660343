#include "tests/app/image_regions.h"

#include <osgDB/ReadFile>

#include <cmath>

namespace fvss::test {
namespace {

// The pixel at column x, row y counted from the top.
osg::Vec3 pixel(const osg::Image& image, int x, int y) {
  const unsigned char* p = image.data(x, image.t() - 1 - y);  // OpenSceneGraph images start at the bottom
  return osg::Vec3(p[0], p[1], p[2]) / 255.0f;
}

template <class F>
void for_each_pixel(const osg::Image& image, const Region& r, F f) {
  const int x0 = static_cast<int>(r.x0 * image.s()), x1 = static_cast<int>(r.x1 * image.s());
  const int y0 = static_cast<int>(r.y0 * image.t()), y1 = static_cast<int>(r.y1 * image.t());
  for (int y = y0; y < y1; ++y)
    for (int x = x0; x < x1; ++x) f(pixel(image, x, y));
}

}  // namespace

osg::ref_ptr<osg::Image> read_png(const std::string& path) { return osgDB::readRefImageFile(path); }

RegionStats region_stats(const osg::Image& image, const Region& r) {
  RegionStats s;
  double sum_l = 0, sum_l2 = 0;
  for_each_pixel(image, r, [&](const osg::Vec3& c) {
    s.mean += c;
    const double l = 0.2126 * c.x() + 0.7152 * c.y() + 0.0722 * c.z();
    sum_l += l;
    sum_l2 += l * l;
    ++s.pixels;
  });
  if (s.pixels == 0) return s;
  s.mean /= static_cast<float>(s.pixels);
  const double mean_l = sum_l / s.pixels;
  s.luminance_sd = std::sqrt(std::max(0.0, sum_l2 / s.pixels - mean_l * mean_l));
  return s;
}

double fine_detail(const osg::Image& image, const Region& r) {
  const int x0 = static_cast<int>(r.x0 * image.s()), x1 = static_cast<int>(r.x1 * image.s()) - 1;
  const int y0 = static_cast<int>(r.y0 * image.t()), y1 = static_cast<int>(r.y1 * image.t()) - 1;
  double sum = 0;
  int n = 0;
  for (int y = y0; y < y1; ++y)
    for (int x = x0; x < x1; ++x) {
      const osg::Vec3 c = pixel(image, x, y), right = c - pixel(image, x + 1, y), below = c - pixel(image, x, y + 1);
      sum += (std::abs(right.x()) + std::abs(right.y()) + std::abs(right.z()) + std::abs(below.x()) +
              std::abs(below.y()) + std::abs(below.z())) / 6;
      ++n;
    }
  return n ? sum / n : 0;
}

int count_pixels(const osg::Image& image, const Region& r, const std::function<bool(const osg::Vec3&)>& test) {
  int n = 0;
  for_each_pixel(image, r, [&](const osg::Vec3& c) { n += test(c); });
  return n;
}

std::function<bool(const osg::Vec3&)> near_color(const osg::Vec3& color, float tolerance) {
  return [color, tolerance](const osg::Vec3& c) {
    return std::abs(c.x() - color.x()) <= tolerance && std::abs(c.y() - color.y()) <= tolerance &&
           std::abs(c.z() - color.z()) <= tolerance;
  };
}

}  // namespace fvss::test
