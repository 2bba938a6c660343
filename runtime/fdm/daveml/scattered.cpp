#include "runtime/fdm/daveml/scattered.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <string>

namespace fvss::fdm::daveml {
namespace {

using Point = std::array<double, 2>;

double cross(const Point& o, const Point& a, const Point& b) {
  return (a[0] - o[0]) * (b[1] - o[1]) - (a[1] - o[1]) * (b[0] - o[0]);
}

// p strictly inside the circumcircle of the counter-clockwise triangle (a, b, c).
bool in_circumcircle(const Point& a, const Point& b, const Point& c, const Point& p) {
  const double ax = a[0] - p[0], ay = a[1] - p[1], bx = b[0] - p[0], by = b[1] - p[1], cx = c[0] - p[0], cy = c[1] - p[1];
  const double det = (ax * ax + ay * ay) * (bx * cy - cx * by) - (bx * bx + by * by) * (ax * cy - cx * ay) +
                     (cx * cx + cy * cy) * (ax * by - bx * ay);
  return det > 1e-14;
}

}  // namespace

Result<Scattered2D> Scattered2D::build(const std::vector<std::array<double, 3>>& points) {
  if (points.size() < 3) return Error{"a two-variable ungridded table needs at least 3 points"};
  // The triangulation is O(n^2): 10,000 points take about a second; beyond, refuse rather than hang.
  if (points.size() > 10000)
    return Error{"a two-variable ungridded table of " + std::to_string(points.size()) + " points is more than the 10000 supported"};
  Scattered2D s;
  double x1 = points[0][0], y1 = points[0][1];
  s.x0_ = x1, s.y0_ = y1;
  for (const auto& p : points) {
    s.x0_ = std::min(s.x0_, p[0]), x1 = std::max(x1, p[0]);
    s.y0_ = std::min(s.y0_, p[1]), y1 = std::max(y1, p[1]);
  }
  s.sx_ = x1 > s.x0_ ? x1 - s.x0_ : 1.0;
  s.sy_ = y1 > s.y0_ ? y1 - s.y0_ : 1.0;
  for (const auto& p : points) {
    s.uv_.push_back({(p[0] - s.x0_) / s.sx_, (p[1] - s.y0_) / s.sy_});
    s.value_.push_back(p[2]);
  }
  {
    std::vector<Point> sorted = s.uv_;
    std::sort(sorted.begin(), sorted.end());
    if (std::adjacent_find(sorted.begin(), sorted.end()) != sorted.end())
      return Error{"a two-variable ungridded table has two points at the same place"};
  }
  // Bowyer-Watson: a super triangle around [0, 1]^2, each point inserted by re-triangulating the
  // cavity of the triangles whose circumcircle holds it. O(n^2): tables have at most thousands.
  const int n = static_cast<int>(s.uv_.size());
  std::vector<Point> all = s.uv_;
  all.push_back({-10, -10});
  all.push_back({30, -10});
  all.push_back({-10, 30});
  std::vector<std::array<int, 3>> tris{{n, n + 1, n + 2}};
  for (int i = 0; i < n; ++i) {
    std::vector<std::array<int, 3>> kept;
    std::map<std::pair<int, int>, int> edges;  // undirected edge -> how many cavity triangles have it
    for (const auto& t : tris) {
      if (in_circumcircle(all[t[0]], all[t[1]], all[t[2]], all[i])) {
        for (int k = 0; k < 3; ++k) {
          const int a = t[k], b = t[(k + 1) % 3];
          ++edges[{std::min(a, b), std::max(a, b)}];
        }
      } else {
        kept.push_back(t);
      }
    }
    // The cavity's boundary, oriented from the removed triangles (each appears once there).
    for (const auto& t : tris) {
      if (!in_circumcircle(all[t[0]], all[t[1]], all[t[2]], all[i])) continue;
      for (int k = 0; k < 3; ++k) {
        const int a = t[k], b = t[(k + 1) % 3];
        if (edges[{std::min(a, b), std::max(a, b)}] == 1) kept.push_back({a, b, i});
      }
    }
    tris = std::move(kept);
  }
  std::map<std::pair<int, int>, int> uses;
  for (const auto& t : tris) {
    if (t[0] >= n || t[1] >= n || t[2] >= n) continue;
    if (std::abs(cross(all[t[0]], all[t[1]], all[t[2]])) < 1e-14) continue;  // a sliver of collinear points
    s.triangles_.push_back(t);
    for (int k = 0; k < 3; ++k) {
      const int a = t[k], b = t[(k + 1) % 3];
      ++uses[{std::min(a, b), std::max(a, b)}];
    }
  }
  if (s.triangles_.empty()) return Error{"the points of a two-variable ungridded table all lie on one line"};
  for (const auto& [edge, count] : uses)
    if (count == 1) s.hull_.push_back({edge.first, edge.second});
  return s;
}

bool Scattered2D::inside(int t, double u, double v, std::array<double, 3>& w) const {
  const Point q{u, v};
  const auto& tri = triangles_[t];
  const Point &a = uv_[tri[0]], &b = uv_[tri[1]], &c = uv_[tri[2]];
  const double area = cross(a, b, c);
  w = {cross(q, b, c) / area, cross(a, q, c) / area, cross(a, b, q) / area};
  constexpr double kEdge = -1e-12;  // points on an edge belong to both triangles
  return w[0] >= kEdge && w[1] >= kEdge && w[2] >= kEdge;
}

double Scattered2D::on_hull(double u, double v) const {
  double best = 1e300, value = 0;
  for (const auto& e : hull_) {
    const Point &a = uv_[e[0]], &b = uv_[e[1]];
    const double dx = b[0] - a[0], dy = b[1] - a[1];
    const double f = std::clamp(((u - a[0]) * dx + (v - a[1]) * dy) / (dx * dx + dy * dy), 0.0, 1.0);
    const double px = a[0] + f * dx - u, py = a[1] + f * dy - v;
    const double d = px * px + py * py;
    if (d < best) best = d, value = value_[e[0]] + f * (value_[e[1]] - value_[e[0]]);
  }
  return value;
}

double Scattered2D::operator()(double x, double y) {
  const double u = (x - x0_) / sx_, v = (y - y0_) / sy_;
  if (!(u == u) || !(v == v)) return value_[0];  // a NaN input takes the first point, as the gridded tables do
  std::array<double, 3> w{};
  const int count = static_cast<int>(triangles_.size());
  for (int k = 0; k < count; ++k) {
    const int t = (cursor_ + k) % count;
    if (inside(t, u, v, w)) {
      cursor_ = t;
      const auto& tri = triangles_[t];
      return w[0] * value_[tri[0]] + w[1] * value_[tri[1]] + w[2] * value_[tri[2]];
    }
  }
  return on_hull(u, v);
}

}  // namespace fvss::fdm::daveml
