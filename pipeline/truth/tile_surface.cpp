#include "pipeline/truth/tile_surface.h"

#include <algorithm>
#include <cmath>

#include "formats/vertex_attributes.h"
#include "pipeline/truth/source_points.h"

namespace fvss::pipeline::truth {
namespace {

// Barycentric slack, relative: a point on a shared edge is found in one of its triangles
// despite rounding, and a point that slack admits is at most ~1e-9 of the triangle outside it.
constexpr double kSlack = 1e-9;

}  // namespace

TileSurface::TileSurface(const formats::Tile& tile)
    : origin_x_m_(tile.origin_x_m), origin_y_m_(tile.origin_y_m), size_m_(tile.size_m()) {
  const auto& mesh = tile.mesh;
  const std::uint32_t triangles = mesh.surface_index_count / 3;
  corners_.reserve(3 * static_cast<std::size_t>(triangles));
  for (std::uint32_t k = 0; k < 3 * triangles; ++k) {
    const auto p = formats::vertex_local_position_m(tile, mesh.vertices[mesh.indices[k]]);
    corners_.push_back({p[0], p[1], p[2]});
  }
  // About two triangles a bucket.
  buckets_ = std::clamp(static_cast<int>(std::sqrt(triangles / 2.0)), 1, 512);
  const double cell = size_m_ / buckets_;
  std::vector<std::uint32_t> count(static_cast<std::size_t>(buckets_) * buckets_ + 1, 0);
  auto span = [&](std::uint32_t t, int* i0, int* i1, int* j0, int* j1) {
    const Corner* c = &corners_[3 * static_cast<std::size_t>(t)];
    const double lo_x = std::min({c[0].x, c[1].x, c[2].x}), hi_x = std::max({c[0].x, c[1].x, c[2].x});
    const double lo_y = std::min({c[0].y, c[1].y, c[2].y}), hi_y = std::max({c[0].y, c[1].y, c[2].y});
    const auto at = [&](double v) { return std::clamp(static_cast<int>(std::floor(v / cell)), 0, buckets_ - 1); };
    *i0 = at(lo_x - 1e-9 * size_m_), *i1 = at(hi_x + 1e-9 * size_m_);
    *j0 = at(lo_y - 1e-9 * size_m_), *j1 = at(hi_y + 1e-9 * size_m_);
  };
  for (int pass = 0; pass < 2; ++pass) {
    if (pass == 1) {
      for (std::size_t b = 1; b < count.size(); ++b) count[b] += count[b - 1];
      start_ = count;  // start_[b]: the triangles of the buckets before b
      ids_.resize(count.back());
      count.assign(count.size(), 0);
    }
    for (std::uint32_t t = 0; t < triangles; ++t) {
      int i0, i1, j0, j1;
      span(t, &i0, &i1, &j0, &j1);
      for (int j = j0; j <= j1; ++j)
        for (int i = i0; i <= i1; ++i) {
          const std::size_t b = static_cast<std::size_t>(j) * buckets_ + i;
          if (pass == 0) ++count[b + 1];
          else ids_[start_[b] + count[b]++] = t;
        }
    }
  }
}

std::optional<double> TileSurface::in_triangle(std::uint32_t t, double x, double y) const {
  const Corner* c = &corners_[3 * static_cast<std::size_t>(t)];
  const double d = (c[1].y - c[2].y) * (c[0].x - c[2].x) + (c[2].x - c[1].x) * (c[0].y - c[2].y);
  if (d == 0) return std::nullopt;
  const double a = ((c[1].y - c[2].y) * (x - c[2].x) + (c[2].x - c[1].x) * (y - c[2].y)) / d;
  const double b = ((c[2].y - c[0].y) * (x - c[2].x) + (c[0].x - c[2].x) * (y - c[2].y)) / d;
  const double g = 1.0 - a - b;
  if (a < -kSlack || b < -kSlack || g < -kSlack) return std::nullopt;
  return a * c[0].z + b * c[1].z + g * c[2].z;
}

std::optional<double> TileSurface::height_at(double x_m, double y_m) const {
  double x = x_m - origin_x_m_, y = y_m - origin_y_m_;
  // A sample on the tile's edge belongs to it (FrameRect's slack): measured where the edge is.
  const double slack = std::max(kEdgeSlackM, 1e-9 * size_m_);
  if (x < -slack || y < -slack || x > size_m_ + slack || y > size_m_ + slack || ids_.empty()) return std::nullopt;
  x = std::clamp(x, 0.0, size_m_);
  y = std::clamp(y, 0.0, size_m_);
  const double cell = size_m_ / buckets_;
  const int i = std::clamp(static_cast<int>(std::floor(x / cell)), 0, buckets_ - 1);
  const int j = std::clamp(static_cast<int>(std::floor(y / cell)), 0, buckets_ - 1);
  const std::size_t b = static_cast<std::size_t>(j) * buckets_ + i;
  for (std::uint32_t k = start_[b]; k < start_[b + 1]; ++k)
    if (auto z = in_triangle(ids_[k], x, y)) return z;
  return std::nullopt;
}

}  // namespace fvss::pipeline::truth
