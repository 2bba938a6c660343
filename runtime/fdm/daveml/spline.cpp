#include "runtime/fdm/daveml/spline.h"

#include <algorithm>

namespace fvss::fdm::daveml {
namespace {

// Second derivatives M of the natural cubic spline through values v (M[0] = M[n-1] = 0):
//   h[i-1] M[i-1] + 2 (h[i-1] + h[i]) M[i] + h[i] M[i+1] = 6 (d[i] - d[i-1]),  d[i] = (v[i+1] - v[i]) / h[i],
// solved by the Thomas algorithm (the system is diagonally dominant).
std::vector<double> natural_second_derivatives(const double* x, const std::vector<double>& v) {
  const int n = static_cast<int>(v.size());
  std::vector<double> m(n, 0.0);
  if (n < 3) return m;
  const int k = n - 2;  // unknowns M[1..n-2]
  std::vector<double> diag(k), upper(k), rhs(k);
  for (int j = 0; j < k; ++j) {
    const int i = j + 1;
    const double h0 = x[i] - x[i - 1], h1 = x[i + 1] - x[i];
    diag[j] = 2 * (h0 + h1);
    upper[j] = h1;
    rhs[j] = 6 * ((v[i + 1] - v[i]) / h1 - (v[i] - v[i - 1]) / h0);
  }
  for (int j = 1; j < k; ++j) {
    const double lower = x[j + 1] - x[j];  // h[i-1] of row j
    const double f = lower / diag[j - 1];
    diag[j] -= f * upper[j - 1];
    rhs[j] -= f * rhs[j - 1];
  }
  for (int j = k - 1; j >= 0; --j) {
    const double next = j + 1 < k ? m[j + 2] : 0.0;
    m[j + 1] = (rhs[j] - upper[j] * next) / diag[j];
  }
  return m;
}

// Slopes s of the C1 quadratic spline whose first two intervals share one parabola: s[0] is
// that parabola's slope at x[0], then s[i+1] = 2 d[i] - s[i] (each interval's mean slope is d[i]).
std::vector<double> quadratic_slopes(const double* x, const std::vector<double>& v) {
  const int n = static_cast<int>(v.size());
  std::vector<double> s(n, 0.0);
  if (n < 2) return s;
  const double d0 = (v[1] - v[0]) / (x[1] - x[0]);
  s[0] = d0;
  if (n > 2) {
    const double d1 = (v[2] - v[1]) / (x[2] - x[1]);
    s[0] = d0 - (x[1] - x[0]) * (d1 - d0) / (x[2] - x[0]);
  }
  for (int i = 0; i + 1 < n; ++i) s[i + 1] = 2 * (v[i + 1] - v[i]) / (x[i + 1] - x[i]) - s[i];
  return s;
}

}  // namespace

std::vector<double> spline_matrix(Interpolation kind, const double* x, int count) {
  std::vector<double> matrix(static_cast<std::size_t>(count) * count, 0.0);
  std::vector<double> unit(count, 0.0);
  for (int j = 0; j < count; ++j) {  // column j: the parameters of the spline through e_j
    std::fill(unit.begin(), unit.end(), 0.0);
    unit[j] = 1;
    const std::vector<double> p =
        kind == Interpolation::kCubicSpline ? natural_second_derivatives(x, unit) : quadratic_slopes(x, unit);
    for (int i = 0; i < count; ++i) matrix[static_cast<std::size_t>(i) * count + j] = p[i];
  }
  return matrix;
}

void spline_weights(Interpolation kind, const double* x, int count, const double* matrix, int i, double t,
                    double* w) {
  std::fill(w, w + count, 0.0);
  if (count == 1) {
    w[0] = 1;
    return;
  }
  const double h = x[i + 1] - x[i];
  const double* row0 = matrix + static_cast<std::size_t>(i) * count;
  const double* row1 = row0 + count;
  if (kind == Interpolation::kCubicSpline) {
    // v(t) = (1-t) v_i + t v_i+1 + h^2/6 (((1-t)^3 - (1-t)) M_i + (t^3 - t) M_i+1)
    const double u = 1 - t;
    const double a = h * h / 6 * (u * u * u - u), b = h * h / 6 * (t * t * t - t);
    for (int j = 0; j < count; ++j) w[j] = a * row0[j] + b * row1[j];
    w[i] += u;
    w[i + 1] += t;
    return;
  }
  // v(t) = (1 - t^2) v_i + t^2 v_i+1 + h (t - t^2) s_i
  const double c = h * (t - t * t);
  for (int j = 0; j < count; ++j) w[j] = c * row0[j];
  w[i] += 1 - t * t;
  w[i + 1] += t * t;
}

}  // namespace fvss::fdm::daveml
