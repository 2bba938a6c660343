#include "pipeline/model/node_transforms.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace fvss::pipeline {

Matrix4 identity_matrix() { return {1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1}; }

Matrix4 multiply(const Matrix4& a, const Matrix4& b) {
  Matrix4 m{};
  for (int r = 0; r < 4; ++r)
    for (int c = 0; c < 4; ++c)
      for (int k = 0; k < 4; ++k) m[4 * r + c] += a[4 * r + k] * b[4 * k + c];
  return m;
}

Matrix4 node_matrix(const Vec3f& t, const std::array<float, 4>& q, const Vec3f& s) {
  const double x = q[0], y = q[1], z = q[2], w = q[3];
  const double r[9] = {1 - 2 * (y * y + z * z), 2 * (x * y - z * w),     2 * (x * z + y * w),
                       2 * (x * y + z * w),     1 - 2 * (x * x + z * z), 2 * (y * z - x * w),
                       2 * (x * z - y * w),     2 * (y * z + x * w),     1 - 2 * (x * x + y * y)};
  return {r[0] * s[0], r[1] * s[1], r[2] * s[2], t[0], r[3] * s[0], r[4] * s[1], r[5] * s[2], t[1],
          r[6] * s[0], r[7] * s[1], r[8] * s[2], t[2], 0,           0,           0,           1};
}

std::array<double, 3> transform_point(const Matrix4& m, const std::array<double, 3>& p) {
  return {m[0] * p[0] + m[1] * p[1] + m[2] * p[2] + m[3], m[4] * p[0] + m[5] * p[1] + m[6] * p[2] + m[7],
          m[8] * p[0] + m[9] * p[1] + m[10] * p[2] + m[11]};
}

std::array<double, 3> transform_direction(const Matrix4& m, const std::array<double, 3>& d) {
  return {m[0] * d[0] + m[1] * d[1] + m[2] * d[2], m[4] * d[0] + m[5] * d[1] + m[6] * d[2],
          m[8] * d[0] + m[9] * d[1] + m[10] * d[2]};
}

Matrix4 inverse_affine(const Matrix4& m) {
  const double a = m[0], b = m[1], c = m[2], d = m[4], e = m[5], f = m[6], g = m[8], h = m[9], i = m[10];
  const double det = a * (e * i - f * h) - b * (d * i - f * g) + c * (d * h - e * g);
  const double inv[9] = {(e * i - f * h) / det, (c * h - b * i) / det, (b * f - c * e) / det,
                         (f * g - d * i) / det, (a * i - c * g) / det, (c * d - a * f) / det,
                         (d * h - e * g) / det, (b * g - a * h) / det, (a * e - b * d) / det};
  const double tx = m[3], ty = m[7], tz = m[11];
  return {inv[0], inv[1], inv[2], -(inv[0] * tx + inv[1] * ty + inv[2] * tz),
          inv[3], inv[4], inv[5], -(inv[3] * tx + inv[4] * ty + inv[5] * tz),
          inv[6], inv[7], inv[8], -(inv[6] * tx + inv[7] * ty + inv[8] * tz),
          0,      0,      0,      1};
}

double max_scale(const Matrix4& m) {
  double best = 0;
  for (int c = 0; c < 3; ++c) best = std::max(best, std::sqrt(m[c] * m[c] + m[4 + c] * m[4 + c] + m[8 + c] * m[8 + c]));
  return best;
}

std::vector<Matrix4> world_matrices(const SourceModel& model) {
  std::vector<Matrix4> world;
  for (const SourceNode& node : model.nodes) {
    const Matrix4 local = node_matrix(node.translation_m, node.rotation, node.scale);
    world.push_back(node.parent < 0 ? local : multiply(world[static_cast<std::size_t>(node.parent)], local));
  }
  return world;
}

Bounds model_bounds(const SourceModel& model) {
  const auto world = world_matrices(model);
  std::array<double, 3> lo{std::numeric_limits<double>::max(), std::numeric_limits<double>::max(),
                           std::numeric_limits<double>::max()};
  std::array<double, 3> hi{-lo[0], -lo[1], -lo[2]};
  std::vector<std::array<double, 3>> points;
  for (std::size_t n = 0; n < model.nodes.size(); ++n)
    for (std::uint32_t m : model.nodes[n].meshes)
      for (const SourceVertex& v : model.meshes[m].vertices) {
        const auto p = transform_point(world[n], {v.position[0], v.position[1], v.position[2]});
        points.push_back(p);
        for (int a = 0; a < 3; ++a) lo[a] = std::min(lo[a], p[a]), hi[a] = std::max(hi[a], p[a]);
      }
  Bounds bounds;
  if (points.empty()) return bounds;
  for (int a = 0; a < 3; ++a) bounds.centre[a] = (lo[a] + hi[a]) / 2;
  for (const auto& p : points)
    bounds.radius_m = std::max(bounds.radius_m, std::hypot(p[0] - bounds.centre[0], p[1] - bounds.centre[1],
                                                           p[2] - bounds.centre[2]));
  return bounds;
}

}  // namespace fvss::pipeline
