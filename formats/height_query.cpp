#include "formats/height_query.h"

#include <algorithm>
#include <cassert>
#include <cmath>

#include "formats/vertex_attributes.h"

namespace fvss::formats {

namespace {

// Twice the signed area of (a, b, p): positive when p is left of a -> b. Exact for the integer
// vertex coordinates; p's rounding only matters within an ulp of an edge.
double edge(double au, double av, double bu, double bv, double pu, double pv) {
  return (bu - au) * (pv - av) - (bv - av) * (pu - au);
}

// A point this far outside a triangle, relative to the triangle's size, still counts as on it:
// rounding of a point on a shared edge must not let it fall between both triangles.
constexpr double kEdgeTolerance = 1e-12;

}  // namespace

TileHeightField::TileHeightField(const Tile& tile)
    : origin_x_m_(tile.origin_x_m),
      origin_y_m_(tile.origin_y_m),
      sample_spacing_m_(tile.sample_spacing_m),
      extent_(static_cast<double>(tile.posts_per_side - 1) * tile.post_step) {
  const TileMesh& mesh = tile.mesh;
  assert(mesh.surface_vertex_count <= mesh.vertices.size() && mesh.surface_index_count <= mesh.indices.size());
  corners_.reserve(mesh.surface_vertex_count);
  for (std::uint32_t i = 0; i < mesh.surface_vertex_count; ++i) {
    const MeshVertex& vertex = mesh.vertices[i];
    corners_.push_back({static_cast<double>(vertex.u), static_cast<double>(vertex.v),
                        vertex_height_m(mesh, vertex)});
  }
  for (std::uint32_t t = 0; t + 2 < mesh.surface_index_count; t += 3) {
    const std::array<std::uint32_t, 3> tri{mesh.indices[t], mesh.indices[t + 1], mesh.indices[t + 2]};
    assert(tri[0] < corners_.size() && tri[1] < corners_.size() && tri[2] < corners_.size());
    const Corner &a = corners_[tri[0]], &b = corners_[tri[1]], &c = corners_[tri[2]];
    if (edge(a.u, a.v, b.u, b.v, c.u, c.v) != 0) triangles_.push_back(tri);
  }
  build_grid();
}

std::array<int, 4> TileHeightField::cell_box(std::uint32_t t) const {
  const Corner &a = corners_[triangles_[t][0]], &b = corners_[triangles_[t][1]], &c = corners_[triangles_[t][2]];
  const int last = cells_per_side_ - 1;
  auto cell = [&](double samples) { return std::clamp(static_cast<int>(samples * cells_per_sample_), 0, last); };
  return {cell(std::min({a.u, b.u, c.u})), cell(std::min({a.v, b.v, c.v})), cell(std::max({a.u, b.u, c.u})),
          cell(std::max({a.v, b.v, c.v}))};
}

void TileHeightField::build_grid() {
  // About two triangles per cell keeps a query to a handful of edge tests. A mesh whose
  // triangles overlap many cells each (not a height field: hostile or broken) gets coarser
  // cells instead of a grid quadratic in its size.
  const std::size_t budget = 16 * triangles_.size() + 1024;
  cells_per_side_ = static_cast<int>(std::clamp(std::ceil(std::sqrt(triangles_.size() / 2.0)), 1.0, 512.0));
  for (;; cells_per_side_ = std::max(1, cells_per_side_ / 2)) {
    cells_per_sample_ = extent_ > 0 ? cells_per_side_ / extent_ : 0;
    std::size_t entries = 0;
    for (std::uint32_t t = 0; t < triangles_.size() && entries <= budget; ++t) {
      const auto [u0, v0, u1, v1] = cell_box(t);
      entries += static_cast<std::size_t>(u1 - u0 + 1) * (v1 - v0 + 1);
    }
    if (entries <= budget || cells_per_side_ == 1) break;
  }
  const std::size_t cells = static_cast<std::size_t>(cells_per_side_) * cells_per_side_;
  cell_start_.assign(cells + 1, 0);
  // Count per cell, prefix-sum, fill: the CSR layout.
  for (std::uint32_t t = 0; t < triangles_.size(); ++t) {
    const auto [u0, v0, u1, v1] = cell_box(t);
    for (int cv = v0; cv <= v1; ++cv)
      for (int cu = u0; cu <= u1; ++cu) ++cell_start_[static_cast<std::size_t>(cv) * cells_per_side_ + cu + 1];
  }
  for (std::size_t i = 0; i < cells; ++i) cell_start_[i + 1] += cell_start_[i];
  cell_triangles_.resize(cell_start_.back());
  std::vector<std::uint32_t> fill(cell_start_.begin(), cell_start_.end() - 1);
  for (std::uint32_t t = 0; t < triangles_.size(); ++t) {
    const auto [u0, v0, u1, v1] = cell_box(t);
    for (int cv = v0; cv <= v1; ++cv)
      for (int cu = u0; cu <= u1; ++cu) cell_triangles_[fill[static_cast<std::size_t>(cv) * cells_per_side_ + cu]++] = t;
  }
}

std::optional<TileHeightField::Hit> TileHeightField::locate(double u, double v) const {
  if (!(u >= 0 && v >= 0 && u <= extent_ && v <= extent_)) return std::nullopt;  // NaN fails too
  const int last = cells_per_side_ - 1;
  const int cu = std::min(static_cast<int>(u * cells_per_sample_), last);
  const int cv = std::min(static_cast<int>(v * cells_per_sample_), last);
  const std::size_t cell = static_cast<std::size_t>(cv) * cells_per_side_ + cu;
  for (std::uint32_t i = cell_start_[cell]; i < cell_start_[cell + 1]; ++i) {
    const auto& tri = triangles_[cell_triangles_[i]];
    const Corner &a = corners_[tri[0]], &b = corners_[tri[1]], &c = corners_[tri[2]];
    const double area = edge(a.u, a.v, b.u, b.v, c.u, c.v);
    const double wa = edge(b.u, b.v, c.u, c.v, u, v) / area;
    const double wb = edge(c.u, c.v, a.u, a.v, u, v) / area;
    const double wc = edge(a.u, a.v, b.u, b.v, u, v) / area;
    if (wa >= -kEdgeTolerance && wb >= -kEdgeTolerance && wc >= -kEdgeTolerance)
      return Hit{cell_triangles_[i], {wa, wb, wc}};
  }
  return std::nullopt;
}

std::optional<GroundSample> TileHeightField::sample_local(double east_m, double north_m) const {
  const auto hit = locate(east_m / sample_spacing_m_, north_m / sample_spacing_m_);
  if (!hit) return std::nullopt;
  const auto& tri = triangles_[hit->triangle];
  const Corner &a = corners_[tri[0]], &b = corners_[tri[1]], &c = corners_[tri[2]];
  GroundSample ground;
  ground.height_m = hit->w[0] * a.height_m + hit->w[1] * b.height_m + hit->w[2] * c.height_m;
  const double s = sample_spacing_m_;
  const double e1[3] = {(b.u - a.u) * s, (b.v - a.v) * s, b.height_m - a.height_m};
  const double e2[3] = {(c.u - a.u) * s, (c.v - a.v) * s, c.height_m - a.height_m};
  double n[3] = {e1[1] * e2[2] - e1[2] * e2[1], e1[2] * e2[0] - e1[0] * e2[2], e1[0] * e2[1] - e1[1] * e2[0]};
  const double length = std::copysign(std::sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]), n[2]);
  ground.normal = {n[0] / length, n[1] / length, n[2] / length};
  return ground;
}

std::optional<GroundSample> TileHeightField::sample(double x_m, double y_m) const {
  return sample_local(x_m - origin_x_m_, y_m - origin_y_m_);
}

std::optional<double> TileHeightField::height_at(double x_m, double y_m) const {
  const auto hit = locate((x_m - origin_x_m_) / sample_spacing_m_, (y_m - origin_y_m_) / sample_spacing_m_);
  if (!hit) return std::nullopt;
  const auto& tri = triangles_[hit->triangle];
  return hit->w[0] * corners_[tri[0]].height_m + hit->w[1] * corners_[tri[1]].height_m +
         hit->w[2] * corners_[tri[2]].height_m;
}

bool TileHeightField::contains(double x_m, double y_m) const {
  const double u = (x_m - origin_x_m_) / sample_spacing_m_, v = (y_m - origin_y_m_) / sample_spacing_m_;
  return u >= 0 && v >= 0 && u <= extent_ && v <= extent_;
}

}  // namespace fvss::formats
