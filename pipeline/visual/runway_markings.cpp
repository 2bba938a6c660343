#include "pipeline/visual/runway_markings.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <regex>

#include "formats/vertex_attributes.h"

namespace fvss::pipeline {
namespace {

constexpr std::uint32_t kTexelsAcross = 128, kTexelsAlong = 4096;
constexpr double kStripStep_m = 50;    // the strip follows the rule in steps of this
constexpr double kAboveRule_m = 0.08;  // above the conformed surface, which is within 1 cm of the rule
constexpr float kVisibilityRange_m = 30000;
constexpr std::array<std::uint8_t, 3> kAsphalt{58, 60, 63}, kPaint{236, 236, 230};

// The runway's axis: between its profile's ends, or along its longest side across its extent.
struct Axis {
  formats::FramePoint start;
  double ux = 1, uy = 0;  // along
  double length_m = 0, width_m = 0;
};

Axis axis_of(const Feature& f) {
  Axis a;
  const Ring& ring = f.polygon.front();
  if (f.profile.size() >= 2) {
    a.start = f.profile.front().at;
    const auto& end = f.profile.back().at;
    a.length_m = std::hypot(end.x_m - a.start.x_m, end.y_m - a.start.y_m);
    a.ux = (end.x_m - a.start.x_m) / a.length_m;
    a.uy = (end.y_m - a.start.y_m) / a.length_m;
  } else {
    double longest = 0;
    for (std::size_t i = 0, j = ring.size() - 1; i < ring.size(); j = i++) {
      const double dx = ring[i].x_m - ring[j].x_m, dy = ring[i].y_m - ring[j].y_m, l = std::hypot(dx, dy);
      if (l > longest) longest = l, a.ux = dx / l, a.uy = dy / l;
    }
    double lo = INFINITY, hi = -INFINITY;
    for (const auto& p : ring) {
      const double s = (p.x_m - ring[0].x_m) * a.ux + (p.y_m - ring[0].y_m) * a.uy;
      lo = std::min(lo, s), hi = std::max(hi, s);
    }
    double mid_across = 0;
    for (const auto& p : ring) mid_across += -(p.x_m - ring[0].x_m) * a.uy + (p.y_m - ring[0].y_m) * a.ux;
    mid_across /= static_cast<double>(ring.size());
    a.start = {ring[0].x_m + lo * a.ux - mid_across * a.uy, ring[0].y_m + lo * a.uy + mid_across * a.ux};
    a.length_m = hi - lo;
  }
  double half = 0;
  for (const auto& p : ring) half = std::max(half, std::abs(-(p.x_m - a.start.x_m) * a.uy + (p.y_m - a.start.y_m) * a.ux));
  a.width_m = 2 * half;
  return a;
}

// "06/24" in the name, or from the true heading of the axis (each end's landing direction).
std::array<int, 2> designators(const Feature& f, const Axis& a) {
  static const std::regex pattern(R"((\d{1,2})[LRC]?\s*/\s*(\d{1,2}))");
  std::smatch m;
  if (std::regex_search(f.name, m, pattern)) return {std::stoi(m[1]), std::stoi(m[2])};
  const double heading_deg = std::fmod(450 - std::atan2(a.uy, a.ux) * 180 / M_PI, 360);
  int first = static_cast<int>(std::lround(heading_deg / 10)) % 36;
  if (first == 0) first = 36;
  return {first, (first + 17) % 36 + 1};
}

class MarkingPainter {
 public:
  MarkingPainter(double length_m, double width_m)
      : length_(length_m), width_(width_m), image_(std::size_t{kTexelsAcross} * kTexelsAlong * 4) {
    for (std::size_t t = 0; t < image_.size(); t += 4) {
      std::copy(kAsphalt.begin(), kAsphalt.end(), image_.begin() + static_cast<std::ptrdiff_t>(t));
      image_[t + 3] = 255;
    }
  }
  // Paints x in [x0, x1] along, y in [y0, y1] across (left of the first end's direction
  // positive); `mirror`: as seen from the far end (x from it, y to its left).
  void fill(double x0, double x1, double y0, double y1, bool mirror) {
    if (mirror) {
      std::tie(x0, x1) = std::pair{length_ - x1, length_ - x0};
      std::tie(y0, y1) = std::pair{-y1, -y0};
    }
    const double along = length_ / kTexelsAlong, across = width_ / kTexelsAcross;
    const auto j0 = static_cast<std::int64_t>(std::ceil(x0 / along - 0.5)), j1 = static_cast<std::int64_t>(std::floor(x1 / along - 0.5));
    const auto i0 = static_cast<std::int64_t>(std::ceil((y0 + width_ / 2) / across - 0.5));
    const auto i1 = static_cast<std::int64_t>(std::floor((y1 + width_ / 2) / across - 0.5));
    for (std::int64_t j = std::max<std::int64_t>(j0, 0); j <= std::min<std::int64_t>(j1, kTexelsAlong - 1); ++j)
      for (std::int64_t i = std::max<std::int64_t>(i0, 0); i <= std::min<std::int64_t>(i1, kTexelsAcross - 1); ++i)
        std::copy(kPaint.begin(), kPaint.end(),
                  image_.begin() + static_cast<std::ptrdiff_t>(4 * (static_cast<std::size_t>(j) * kTexelsAcross + static_cast<std::size_t>(i))));
  }
  // A seven-segment digit, its left edge (as the pilot sees it) at `left_y`, its foot at x0.
  void digit(int d, double x0, double left_y, bool mirror) {
    constexpr double w = 3, h = 9, s = 0.9;
    static const char* kSegments[10] = {"abcdef", "bc", "abged", "abgcd", "fgbc", "afgcd", "afgedc", "abc", "abcdefg", "abcdfg"};
    // u to the pilot's right (-y), v along.
    auto box = [&](double u0, double u1, double v0, double v1) { fill(x0 + v0, x0 + v1, left_y - u1, left_y - u0, mirror); };
    for (const char* c = kSegments[d]; *c; ++c) switch (*c) {
        case 'a': box(0, w, h - s, h); break;
        case 'b': box(w - s, w, h / 2, h); break;
        case 'c': box(w - s, w, 0, h / 2); break;
        case 'd': box(0, w, 0, s); break;
        case 'e': box(0, s, 0, h / 2); break;
        case 'f': box(0, s, h / 2, h); break;
        case 'g': box(0, w, h / 2 - s / 2, h / 2 + s / 2); break;
      }
  }
  std::vector<std::uint8_t> take() { return std::move(image_); }

 private:
  double length_, width_;
  std::vector<std::uint8_t> image_;
};

// One end's markings, as seen landing from it (see the header for the figures).
void paint_end(MarkingPainter& p, double length, double width, int designator, bool mirror) {
  const double half = width / 2, scale = width / 45;
  const double stripe = 1.8 * scale;
  for (int k = 0; k < 6; ++k)  // threshold: 6 stripes a side from the edge inwards
    for (double side : {1.0, -1.0}) {
      const double outer = half - 1.5 * scale - k * 2 * stripe;
      p.fill(6, 36, side > 0 ? outer - stripe : -outer, side > 0 ? outer : -outer + stripe, mirror);
    }
  const double digits_at = 48;
  const int tens = designator / 10, units = designator % 10;
  p.digit(tens, digits_at, 0.75 + 3, mirror);  // the pair centred on the centreline, 1.5 m apart
  p.digit(units, digits_at, -0.75, mirror);
  for (double x = digits_at + 9 + 12; x + 30 <= length / 2; x += 50) p.fill(x, x + 30, -0.45, 0.45, mirror);
  if (length < 2400) return;
  for (double side : {1.0, -1.0}) {
    p.fill(400, 460, side > 0 ? 9 : -19, side > 0 ? 19 : -9, mirror);  // aiming point
    const std::array<std::pair<double, int>, 5> zones{{{150, 3}, {300, 3}, {600, 2}, {750, 2}, {900, 1}}};
    for (const auto& [at, count] : zones)
      for (int k = 0; k < count; ++k) {
        const double inner = 9 + k * 3.3;
        p.fill(at, at + 22.5, side > 0 ? inner : -inner - 1.8, side > 0 ? inner + 1.8 : -inner, mirror);
      }
  }
  p.fill(0, length / 2, half - 0.9, half, mirror);  // side stripes, this end's half
  p.fill(0, length / 2, -half, -half + 0.9, mirror);
}

std::uint16_t quantise(double value, double offset, double step) {
  return static_cast<std::uint16_t>(std::clamp(std::lround((value - offset) / step), 0L, 65535L));
}

// The decal of runway k along its axis a, the index-th marked one.
RunwayDecal decal_of(const FeatureField& features, int k, const Axis& a, std::size_t index) {
  const Feature& f = features.features()[static_cast<std::size_t>(k)];
  const FeatureSurface& rule = features.surface(k);
  RunwayDecal d;
  char path[48];
  std::snprintf(path, sizeof path, "models/runway_%zu.fvm", index);
  d.path = path;
  d.origin = a.start;
  d.origin_z_m = rule.rule_m(a.start);
  d.heading_rad = std::atan2(a.uy, a.ux);
  d.length_m = a.length_m;
  d.width_m = a.width_m;
  d.designators = designators(f, a);
  formats::Model& m = d.model;
  m.name = "runway " + f.name;
  m.lods = {{kVisibilityRange_m, 0}};
  m.textures.push_back({"markings", kTexelsAcross, kTexelsAlong, false, {}});  // painted by decal_model
  formats::ModelMaterial material;
  material.name = "runway";
  material.texture = 0;
  m.materials.push_back(material);
  formats::ModelMesh mesh;
  const int steps = std::max(1, static_cast<int>(std::ceil(a.length_m / kStripStep_m)));
  std::vector<double> z(static_cast<std::size_t>(steps) + 1);
  for (int i = 0; i <= steps; ++i) {
    const double x = a.length_m * i / steps;
    z[static_cast<std::size_t>(i)] = rule.rule_m({a.start.x_m + x * a.ux, a.start.y_m + x * a.uy}) - d.origin_z_m + kAboveRule_m;
  }
  const auto [z_lo, z_hi] = std::minmax_element(z.begin(), z.end());
  mesh.position_offset_m = {0, static_cast<float>(-a.width_m / 2), static_cast<float>(*z_lo)};
  mesh.position_step_m = {static_cast<float>(a.length_m / 65535), static_cast<float>(a.width_m / 65535),
                          static_cast<float>(std::max(*z_hi - *z_lo, 0.01) / 65535)};
  mesh.uv_step = {1.0f / 65535, 1.0f / 65535};
  const auto up = formats::encode_oct_normal(0, 0, 1);
  for (int i = 0; i <= steps; ++i)
    for (double y : {-a.width_m / 2, a.width_m / 2}) {
      formats::ModelVertex v;
      const double x = a.length_m * i / steps;
      v.position_q = {quantise(x, 0, mesh.position_step_m[0]), quantise(y, mesh.position_offset_m[1], mesh.position_step_m[1]),
                      quantise(z[static_cast<std::size_t>(i)], mesh.position_offset_m[2], mesh.position_step_m[2])};
      v.normal_oct = up;
      v.uv_q = {static_cast<std::uint16_t>(y > 0 ? 65535 : 0), quantise(static_cast<double>(i) / steps, 0, 1.0 / 65535)};
      mesh.vertices.push_back(v);
    }
  for (std::uint32_t i = 0; i < static_cast<std::uint32_t>(steps); ++i) {
    const std::uint32_t a0 = 2 * i, a1 = 2 * i + 1, b0 = 2 * i + 2, b1 = 2 * i + 3;  // 0: right (-y), 1: left
    mesh.indices.insert(mesh.indices.end(), {a0, b0, b1, a0, b1, a1});
  }
  m.meshes.push_back(std::move(mesh));
  formats::ModelNode node;
  node.name = "runway";
  node.lod_meshes = {{0}};
  m.nodes.push_back(node);
  return d;
}

}  // namespace

std::vector<RunwayDecal> runway_decals(const FeatureField& features) {
  std::vector<RunwayDecal> out;
  for (int k = 0; k < static_cast<int>(features.features().size()); ++k) {
    const Feature& f = features.features()[static_cast<std::size_t>(k)];
    if (f.kind != FeatureClass::kRunway || f.polygon.empty()) continue;
    const Axis a = axis_of(f);
    if (a.length_m > 10 && a.width_m > 1) out.push_back(decal_of(features, k, a, out.size()));  // long and wide enough to mark
  }
  return out;
}

formats::Model decal_model(const RunwayDecal& decal) {
  MarkingPainter painter(decal.length_m, decal.width_m);
  paint_end(painter, decal.length_m, decal.width_m, decal.designators[0], false);
  paint_end(painter, decal.length_m, decal.width_m, decal.designators[1], true);
  formats::Model m = decal.model;
  m.textures.at(0).rgba = painter.take();
  return m;
}

formats::CultureModelRef decal_reference(const RunwayDecal& decal) {
  return {decal.path, formats::CultureKind::kBuilding, kVisibilityRange_m};
}

formats::CultureInstance decal_instance(const RunwayDecal& decal, double tile_origin_x_m, double tile_origin_y_m,
                                        std::uint16_t model_index) {
  formats::CultureInstance i;
  i.model = model_index;
  i.position_m = {static_cast<float>(decal.origin.x_m - tile_origin_x_m), static_cast<float>(decal.origin.y_m - tile_origin_y_m),
                  static_cast<float>(decal.origin_z_m)};
  i.heading_rad = static_cast<float>(decal.heading_rad);
  return i;
}

}  // namespace fvss::pipeline
