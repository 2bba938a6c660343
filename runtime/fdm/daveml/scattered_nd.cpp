#include "runtime/fdm/daveml/scattered_nd.h"

#include <Eigen/Dense>

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <string>

namespace fvss::fdm::daveml {
namespace {

// The tie-breaking offset of coordinate k of point i (scattered_nd.h), in [-2^-21, 2^-21).
double offset(std::uint64_t i, int k) {
  std::uint64_t z = i * 8 + static_cast<std::uint64_t>(k) + 0x9e3779b97f4a7c15ull;
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ull;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebull;
  z ^= z >> 31;
  return (static_cast<double>(z >> 11) / 9007199254740992.0 - 0.5) * std::ldexp(1.0, -20);
}

struct Simplex {
  std::vector<int> corners;  // d + 1, sorted
  Eigen::VectorXd centre;
  double radius2 = 0;
};

// The circumsphere of the simplex over `corners` (rows of p); false when it is flat.
bool circumsphere(const Eigen::MatrixXd& p, Simplex& s) {
  const int d = static_cast<int>(p.cols());
  Eigen::MatrixXd a(d, d);
  Eigen::VectorXd b(d);
  const Eigen::VectorXd p0 = p.row(s.corners[0]).transpose();
  for (int k = 1; k <= d; ++k) {
    const Eigen::VectorXd pk = p.row(s.corners[k]).transpose();
    a.row(k - 1) = 2.0 * (pk - p0).transpose();
    b(k - 1) = pk.squaredNorm() - p0.squaredNorm();
  }
  const Eigen::FullPivLU<Eigen::MatrixXd> lu(a);
  if (lu.rank() < d) return false;
  s.centre = lu.solve(b);
  s.radius2 = (s.centre - p0).squaredNorm();
  return std::isfinite(s.radius2);
}

// Which side of the hyperplane through `facet` (d points) the point q lies on: the sign of the
// determinant of their edge vectors.
double side(const Eigen::MatrixXd& p, const std::vector<int>& facet, int q) {
  const int d = static_cast<int>(p.cols());
  Eigen::MatrixXd m(d, d);
  for (int k = 1; k < d; ++k) m.row(k - 1) = p.row(facet[k]) - p.row(facet[0]);
  m.row(d - 1) = p.row(q) - p.row(facet[0]);
  return m.determinant();
}

// Bowyer-Watson over the perturbed points, inside a simplex far around [0, 1]^d.
Result<std::vector<std::vector<int>>> delaunay(const Eigen::MatrixXd& all, int n) {
  const int d = static_cast<int>(all.cols());
  std::vector<Simplex> simplices(1);
  for (int k = 0; k <= d; ++k) simplices[0].corners.push_back(n + k);
  if (!circumsphere(all, simplices[0])) return Error{"internal: the enclosing simplex is flat"};
  for (int i = 0; i < n; ++i) {
    const Eigen::VectorXd q = all.row(i).transpose();
    std::map<std::vector<int>, int> facets;  // cavity facets (sorted corners) -> how many removed simplices have it
    std::vector<char> removed(simplices.size(), 0);
    bool any = false;
    for (std::size_t k = 0; k < simplices.size(); ++k) {
      const Simplex& s = simplices[k];
      if (!((q - s.centre).squaredNorm() < s.radius2)) continue;
      removed[k] = 1;
      any = true;
      for (int drop = 0; drop <= d; ++drop) {
        std::vector<int> f;
        for (int c = 0; c <= d; ++c)
          if (c != drop) f.push_back(s.corners[c]);
        ++facets[f];
      }
    }
    if (!any) return Error{"internal: a point lies in no circumsphere"};
    std::vector<Simplex> kept;
    kept.reserve(simplices.size() + facets.size());
    for (std::size_t k = 0; k < simplices.size(); ++k)
      if (!removed[k]) kept.push_back(std::move(simplices[k]));
    for (const auto& [f, count] : facets) {
      if (count != 1) continue;
      Simplex s;
      s.corners = f;
      s.corners.push_back(i);
      std::sort(s.corners.begin(), s.corners.end());
      if (!circumsphere(all, s)) return Error{"the points are too nearly degenerate to triangulate soundly"};
      kept.push_back(std::move(s));
    }
    simplices = std::move(kept);
    // Simplices grow as n^(d/2) at worst: a table that needs more is refused rather than hung on.
    if (simplices.size() > static_cast<std::size_t>(ScatteredND::kMaxSimplices))
      return Error{"its triangulation needs more than " + std::to_string(ScatteredND::kMaxSimplices) +
                   " simplices (too many points for its variables)"};
  }
  std::vector<std::vector<int>> out;
  for (const Simplex& s : simplices)
    if (std::all_of(s.corners.begin(), s.corners.end(), [n](int c) { return c < n; })) out.push_back(s.corners);
  return out;
}

}  // namespace

Result<ScatteredND> ScatteredND::build(int dimensions, const std::vector<std::vector<double>>& points) {
  const int d = dimensions;
  if (d < 3 || d > 8) return Error{"internal: scattered tables here have 3 to 8 variables"};
  const std::string what = "a " + std::to_string(d) + "-variable ungridded table";
  if (static_cast<int>(points.size()) < d + 1) return Error{what + " needs at least " + std::to_string(d + 1) + " points"};
  if (points.size() > static_cast<std::size_t>(kMaxPoints))
    return Error{what + " of " + std::to_string(points.size()) + " scattered points is more than the " +
                 std::to_string(kMaxPoints) + " supported"};
  ScatteredND s;
  s.d_ = d;
  const int n = static_cast<int>(points.size());
  s.origin_.assign(d, std::numeric_limits<double>::infinity());
  std::vector<double> top(d, -std::numeric_limits<double>::infinity());
  for (const auto& p : points) {
    if (static_cast<int>(p.size()) != d + 1) return Error{"internal: a point of " + what + " has the wrong size"};
    for (double v : p)
      if (!std::isfinite(v)) return Error{what + " has a value that is not a finite number"};
    for (int k = 0; k < d; ++k) s.origin_[k] = std::min(s.origin_[k], p[k]), top[k] = std::max(top[k], p[k]);
  }
  s.scale_.resize(d);
  for (int k = 0; k < d; ++k) {
    if (!(top[k] > s.origin_[k])) return Error{"the points of " + what + " all have one value of variable " + std::to_string(k + 1)};
    s.scale_[k] = top[k] - s.origin_[k];
  }
  Eigen::MatrixXd exact(n, d), all(n + d + 1, d);
  for (int i = 0; i < n; ++i) {
    for (int k = 0; k < d; ++k) {
      exact(i, k) = (points[i][k] - s.origin_[k]) / s.scale_[k];
      all(i, k) = exact(i, k) + offset(static_cast<std::uint64_t>(i), k);
      s.points_.push_back(exact(i, k));
    }
    s.values_.push_back(points[i][d]);
  }
  {
    std::vector<std::vector<double>> sorted(points.size());
    for (int i = 0; i < n; ++i) sorted[i].assign(points[i].begin(), points[i].begin() + d);
    std::sort(sorted.begin(), sorted.end());
    if (std::adjacent_find(sorted.begin(), sorted.end()) != sorted.end()) return Error{what + " has two points at the same place"};
  }
  // The enclosing simplex: x_k >= -100 and sum(x_k + 100) <= 200 (d + 1), far around [0, 1]^d.
  for (int k = 0; k <= d; ++k)
    for (int j = 0; j < d; ++j) all(n + k, j) = -100.0 + (k == j + 1 ? 200.0 * (d + 1) : 0.0);
  auto triangulated = delaunay(all, n);
  if (!triangulated) return Error{what + ": " + triangulated.error()};
  // Simplices flat on the exact points (a tie the offsets broke: zero volume) are left out; the
  // others keep their barycentric inverse on the exact points.
  std::map<std::vector<int>, std::vector<int>> facet_of;  // facet -> the kept simplices' opposite corners
  double factorial = 1;
  for (int k = 2; k <= d; ++k) factorial *= k;
  for (const std::vector<int>& corners : *triangulated) {
    Eigen::MatrixXd t(d, d);
    for (int k = 1; k <= d; ++k) t.col(k - 1) = (exact.row(corners[k]) - exact.row(corners[0])).transpose();
    const Eigen::PartialPivLU<Eigen::MatrixXd> lu(t);
    if (std::abs(lu.determinant()) / factorial < 1e-12) continue;
    const Eigen::MatrixXd inv = lu.inverse();
    for (int r = 0; r < d; ++r)
      for (int c = 0; c < d; ++c) s.inverse_.push_back(inv(r, c));
    s.simplices_.insert(s.simplices_.end(), corners.begin(), corners.end());
    for (int drop = 0; drop <= d; ++drop) {
      std::vector<int> f;
      for (int k = 0; k <= d; ++k)
        if (k != drop) f.push_back(corners[k]);
      facet_of[f].push_back(corners[drop]);
    }
  }
  if (s.simplices_.empty()) return Error{"the points of " + what + " all lie in one hyperplane"};
  // A sound triangulation: each facet has one or two simplices, two on opposite sides of it.
  for (const auto& [f, opposite] : facet_of) {
    if (opposite.size() > 2) return Error{what + ": the points are too nearly degenerate to triangulate soundly"};
    if (opposite.size() == 1) {
      s.hull_.insert(s.hull_.end(), f.begin(), f.end());
      // Its bounding sphere (about the corners' mean), for on_hull's pruning.
      Eigen::VectorXd centre = Eigen::VectorXd::Zero(d);
      for (int c : f) centre += exact.row(c).transpose();
      centre /= d;
      double radius = 0;
      for (int c : f) radius = std::max(radius, (exact.row(c).transpose() - centre).norm());
      s.hull_centre_.insert(s.hull_centre_.end(), centre.data(), centre.data() + d);
      s.hull_radius_.push_back(radius * (1 + 1e-12));
      continue;
    }
    if (side(all, f, opposite[0]) * side(all, f, opposite[1]) >= 0)
      return Error{what + ": the points are too nearly degenerate to triangulate soundly"};
  }
  return s;
}

bool ScatteredND::weights_in(std::size_t simplex, const double* u, double* w) const {
  const int d = d_;
  const int* corners = simplices_.data() + simplex * static_cast<std::size_t>(d + 1);
  const double* inv = inverse_.data() + simplex * static_cast<std::size_t>(d * d);
  const double* p0 = points_.data() + static_cast<std::size_t>(corners[0]) * d;
  double rest = 1;
  for (int r = 0; r < d; ++r) {
    double sum = 0;
    for (int c = 0; c < d; ++c) sum += inv[r * d + c] * (u[c] - p0[c]);
    w[r + 1] = sum;
    rest -= sum;
  }
  w[0] = rest;
  constexpr double kFace = -1e-12;  // points on a face belong to both simplices
  for (int k = 0; k <= d; ++k)
    if (w[k] < kFace) return false;
  return true;
}

// The nearest point of the face over `face` (its corners' affine weights all non-negative), or
// false when the nearest point of its affine hull lies outside it.
bool nearest_on_face(const std::vector<double>& points, int d, const std::vector<int>& face, const double* u,
                     Eigen::VectorXd& mu, double& distance2) {
  const int m = static_cast<int>(face.size());
  auto point = [&](int i) { return Eigen::Map<const Eigen::VectorXd>(points.data() + static_cast<std::size_t>(i) * d, d); };
  const Eigen::Map<const Eigen::VectorXd> q(u, d);
  mu = Eigen::VectorXd::Zero(m);
  mu(0) = 1;
  if (m > 1) {
    Eigen::MatrixXd e(d, m - 1);
    for (int j = 1; j < m; ++j) e.col(j - 1) = point(face[j]) - point(face[0]);
    const Eigen::VectorXd x = e.colPivHouseholderQr().solve(q - point(face[0]));
    mu.tail(m - 1) = x;
    mu(0) = 1 - x.sum();
  }
  if (mu.minCoeff() < -1e-12) return false;
  Eigen::VectorXd at = Eigen::VectorXd::Zero(d);
  for (int j = 0; j < m; ++j) at += mu(j) * point(face[j]);
  distance2 = (at - q).squaredNorm();
  return true;
}

// The value at the nearest point of the hull. Facets are visited nearest bounding sphere first
// and left once their sphere is farther than the best point found; within a facet, its own
// nearest point when that lies inside it, else the nearest over its faces (subsets of corners).
double ScatteredND::on_hull(const double* u) const {
  const int d = d_;
  const std::size_t facets = hull_.size() / static_cast<std::size_t>(d);
  std::vector<std::pair<double, std::size_t>> order;
  order.reserve(facets);
  for (std::size_t f = 0; f < facets; ++f) {
    double centre2 = 0;
    for (int k = 0; k < d; ++k) {
      const double dk = u[k] - hull_centre_[f * static_cast<std::size_t>(d) + static_cast<std::size_t>(k)];
      centre2 += dk * dk;
    }
    const double lower = std::max(0.0, std::sqrt(centre2) - hull_radius_[f]);
    order.push_back({lower * lower, f});
  }
  std::sort(order.begin(), order.end());
  double best = std::numeric_limits<double>::infinity(), value = values_[0];
  Eigen::VectorXd mu;
  std::vector<int> face;
  for (const auto& [lower2, f] : order) {
    if (lower2 >= best) break;
    const int* corners = hull_.data() + f * static_cast<std::size_t>(d);
    const unsigned all = (1u << d) - 1;
    for (unsigned subset = all; subset >= 1; --subset) {
      face.clear();
      for (int k = 0; k < d; ++k)
        if (subset & (1u << k)) face.push_back(corners[k]);
      double dist = 0;
      if (!nearest_on_face(points_, d, face, u, mu, dist)) continue;
      if (dist < best) {
        best = dist;
        value = 0;
        for (std::size_t j = 0; j < face.size(); ++j) value += mu(static_cast<int>(j)) * values_[static_cast<std::size_t>(face[j])];
      }
      if (subset == all) break;  // inside the facet: no face of it is nearer
    }
  }
  return value;
}

double ScatteredND::operator()(std::span<const double> x) {
  const int d = d_;
  double u[8], w[9];
  for (int k = 0; k < d; ++k) {
    if (!(x[k] == x[k])) return values_[0];  // a NaN input takes the first point, as the gridded tables do
    u[k] = (x[k] - origin_[k]) / scale_[k];
  }
  const std::size_t count = simplices();
  for (std::size_t k = 0; k < count; ++k) {
    const std::size_t s = (cursor_ + k) % count;
    if (!weights_in(s, u, w)) continue;
    cursor_ = s;
    const int* corners = simplices_.data() + s * static_cast<std::size_t>(d + 1);
    double value = 0;
    for (int j = 0; j <= d; ++j) value += w[j] * values_[static_cast<std::size_t>(corners[j])];
    return value;
  }
  return on_hull(u);
}

}  // namespace fvss::fdm::daveml
