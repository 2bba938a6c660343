// atan2 for the flight model's inner loop. glibc's correctly rounded atan2 costs ~140
// instructions; a step evaluates it about ten times. This one reduces the argument to
// |t| <= tan(pi/24) = 0.1317 about the points tan(k pi/12), k = 0..3, and sums the Taylor
// series of atan to t^15: truncation below t^17/17 = 6e-17, so with rounding the result is
// within 1e-15 rad of the exact angle (tests/fdm/fast_math_test.cpp checks 4e-16).
// atan2(0, 0) is 0 (the model's alpha and beta at rest).
#pragma once

#include <cmath>
#include <numbers>

namespace fvss::fdm {

namespace fast_math_detail {
// atan(x) for 0 <= x <= 1.
inline double atan_unit(double x) {
  constexpr double kStep = std::numbers::pi / 12;
  constexpr double kTan[4] = {0.0, 0.26794919243112270, 0.57735026918962576, 1.0};  // tan(k pi/12)
  const int k = x < 0.13165249758739585 ? 0 : x < 0.41421356237309505 ? 1 : x < 0.76732698797896042 ? 2 : 3;
  const double c = kTan[k];
  const double t = (x - c) / (1.0 + x * c);
  const double t2 = t * t;
  // t - t^3/3 + t^5/5 - ... - t^15/15, by Horner in t^2.
  double s = -1.0 / 15;
  s = s * t2 + 1.0 / 13;
  s = s * t2 - 1.0 / 11;
  s = s * t2 + 1.0 / 9;
  s = s * t2 - 1.0 / 7;
  s = s * t2 + 1.0 / 5;
  s = s * t2 - 1.0 / 3;
  return k * kStep + (t + t * t2 * s);
}
}  // namespace fast_math_detail

inline double fast_atan2(double y, double x) {
  const double a = std::abs(y), b = std::abs(x);
  if (a == 0 && b == 0) return 0.0;
  double r = a <= b ? fast_math_detail::atan_unit(a / b)
                    : std::numbers::pi / 2 - fast_math_detail::atan_unit(b / a);
  if (x < 0) r = std::numbers::pi - r;
  return std::copysign(r, y);
}

}  // namespace fvss::fdm
