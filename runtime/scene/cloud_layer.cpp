#include "runtime/scene/cloud_layer.h"

#include <osg/BlendFunc>
#include <osg/Depth>
#include <osg/Geometry>
#include <osg/Texture2D>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <vector>

namespace fvss::scene {
namespace {

// A small, fixed generator so a seed gives the same sky on every machine.
std::uint32_t hash(std::uint32_t x) {
  x ^= x >> 16;
  x *= 0x7feb352dU;
  x ^= x >> 15;
  x *= 0x846ca68bU;
  x ^= x >> 16;
  return x;
}

// Value noise on a periodic lattice of `cells` per side, smoothly interpolated; in [0, 1).
double lattice_noise(double u, double v, int cells, std::uint32_t seed) {
  const double x = u * cells, y = v * cells;
  const int x0 = static_cast<int>(std::floor(x)), y0 = static_cast<int>(std::floor(y));
  const double fx = x - x0, fy = y - y0;
  const double sx = fx * fx * (3 - 2 * fx), sy = fy * fy * (3 - 2 * fy);
  auto at = [&](int i, int j) {
    const auto ii = static_cast<std::uint32_t>(((i % cells) + cells) % cells);
    const auto jj = static_cast<std::uint32_t>(((j % cells) + cells) % cells);
    return (hash(ii * 7919u + jj * 104729u + seed * 2654435761u) & 0xffffff) / double(0x1000000);
  };
  const double a = at(x0, y0) + (at(x0 + 1, y0) - at(x0, y0)) * sx;
  const double b = at(x0, y0 + 1) + (at(x0 + 1, y0 + 1) - at(x0, y0 + 1)) * sx;
  return a + (b - a) * sy;
}

double smoothstep(double e0, double e1, double x) {
  const double t = std::clamp((x - e0) / (e1 - e0), 0.0, 1.0);
  return t * t * (3 - 2 * t);
}

osg::ref_ptr<osg::Geometry> deck(const CloudLayerSettings& s) {
  constexpr int kRings = 24, kSegments = 64;
  osg::ref_ptr<osg::Vec3Array> vertices = new osg::Vec3Array;
  osg::ref_ptr<osg::Vec2Array> uv = new osg::Vec2Array;
  osg::ref_ptr<osg::Vec4Array> rgba = new osg::Vec4Array;
  rgba->push_back(osg::Vec4(s.color, 1.0f));
  for (int r = 0; r <= kRings; ++r) {
    const double radius = s.radius_m * std::pow(r / double(kRings), 1.5);  // finer near the eye
    for (int k = 0; k <= kSegments; ++k) {
      const double a = 2 * std::numbers::pi * k / kSegments;
      const osg::Vec3 p(static_cast<float>(radius * std::cos(a)), static_cast<float>(radius * std::sin(a)), 0);
      vertices->push_back(p);
      uv->push_back(osg::Vec2(static_cast<float>(p.x() / s.period_m), static_cast<float>(p.y() / s.period_m)));
    }
  }
  osg::ref_ptr<osg::DrawElementsUInt> triangles = new osg::DrawElementsUInt(GL_TRIANGLES);
  for (unsigned r = 0; r < kRings; ++r)
    for (unsigned k = 0; k < kSegments; ++k) {
      const unsigned a = r * (kSegments + 1) + k, b = a + kSegments + 1;
      for (unsigned i : {a, b, a + 1, a + 1, b, b + 1}) triangles->push_back(i);
    }
  osg::ref_ptr<osg::Geometry> g = new osg::Geometry;
  g->setVertexArray(vertices);
  g->setTexCoordArray(0, uv);
  g->setColorArray(rgba, osg::Array::BIND_OVERALL);
  g->addPrimitiveSet(triangles);
  g->setUseVertexBufferObjects(true);
  return g;
}

}  // namespace

osg::ref_ptr<osg::Image> make_cloud_image(int size, double coverage, std::uint32_t seed) {
  std::vector<double> value(static_cast<std::size_t>(size) * size);
  for (int j = 0; j < size; ++j)
    for (int i = 0; i < size; ++i) {
      double v = 0, amplitude = 0.5, total = 0;
      for (int octave = 0; octave < 6; ++octave) {
        v += amplitude * lattice_noise((i + 0.5) / size, (j + 0.5) / size, 4 << octave, seed + octave);
        total += amplitude;
        amplitude *= 0.5;
      }
      value[static_cast<std::size_t>(j) * size + i] = v / total;
    }
  // The threshold is the (1 - coverage) quantile: exactly `coverage` of the texels are cloud.
  std::vector<double> sorted = value;
  const auto q = static_cast<std::size_t>(std::clamp(1.0 - coverage, 0.0, 1.0) * (sorted.size() - 1));
  std::nth_element(sorted.begin(), sorted.begin() + static_cast<long>(q), sorted.end());
  const double threshold = coverage <= 0 ? 2.0 : sorted[q];
  osg::ref_ptr<osg::Image> image = new osg::Image;
  image->allocateImage(size, size, 1, GL_RGBA, GL_UNSIGNED_BYTE);
  for (std::size_t n = 0; n < value.size(); ++n) {
    const double alpha = smoothstep(threshold - 0.03, threshold + 0.05, value[n]);
    const double shade = 0.72 + 0.28 * smoothstep(threshold, threshold + 0.18, value[n]);  // thicker is brighter on top
    unsigned char* texel = image->data() + n * 4;
    texel[0] = texel[1] = static_cast<unsigned char>(std::lround(255 * shade));
    texel[2] = static_cast<unsigned char>(std::lround(255 * std::min(1.0, shade * 1.03)));
    texel[3] = static_cast<unsigned char>(std::lround(255 * alpha));
  }
  return image;
}

osg::ref_ptr<osg::MatrixTransform> make_cloud_layer(const CloudLayerSettings& s) {
  osg::ref_ptr<osg::Texture2D> texture = new osg::Texture2D(make_cloud_image(256, s.coverage, s.seed));
  texture->setWrap(osg::Texture::WRAP_S, osg::Texture::REPEAT);
  texture->setWrap(osg::Texture::WRAP_T, osg::Texture::REPEAT);
  texture->setFilter(osg::Texture::MIN_FILTER, osg::Texture::LINEAR_MIPMAP_LINEAR);
  texture->setFilter(osg::Texture::MAG_FILTER, osg::Texture::LINEAR);
  osg::ref_ptr<osg::MatrixTransform> node = new osg::MatrixTransform;
  node->setName("fvss clouds");
  node->addChild(deck(s));
  osg::StateSet* state = node->getOrCreateStateSet();
  state->setTextureAttributeAndModes(0, texture, osg::StateAttribute::ON);
  state->setMode(GL_LIGHTING, osg::StateAttribute::OFF);
  state->setMode(GL_CULL_FACE, osg::StateAttribute::OFF);
  state->setAttributeAndModes(new osg::BlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA));
  state->setAttributeAndModes(new osg::Depth(osg::Depth::LESS, 0, 1, false));
  state->setRenderingHint(osg::StateSet::TRANSPARENT_BIN);
  node->setCullingActive(false);
  return node;
}

void follow_eye(osg::MatrixTransform& layer, const CloudLayerSettings& s, const osg::Vec3d& eye) {
  const double x = std::floor(eye.x() / s.period_m) * s.period_m;
  const double y = std::floor(eye.y() / s.period_m) * s.period_m;
  layer.setMatrix(osg::Matrixd::translate(x, y, s.base_msl_m));
}

}  // namespace fvss::scene
