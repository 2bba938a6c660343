#include "runtime/scene/haze.h"

#include <algorithm>
#include <cmath>

namespace fvss::scene {

Haze Haze::from_visibility(double visibility_m, double ground_m) {
  Haze h;
  h.beta_ground_per_m = kKoschmiederOpticalDepth / visibility_m;
  h.ground_m = ground_m;
  return h;
}

double Haze::mean_extinction_per_m(double a_m, double b_m) const {
  const double za = (a_m - ground_m) / scale_height_m, zb = (b_m - ground_m) / scale_height_m;
  const double dz = za - zb;
  // Below a thousandth of a scale height the mean is the value at the midpoint (relative error
  // under dz^2 / 24 = 4.2e-8), where the closed form would lose digits to cancellation.
  if (std::abs(dz) < 1e-3) return beta_ground_per_m * std::exp(-0.5 * (za + zb));
  return beta_ground_per_m * (std::exp(-zb) - std::exp(-za)) / dz;
}

double Haze::ground_visual_range_m(double eye_m) const {
  return kKoschmiederOpticalDepth / mean_extinction_per_m(eye_m, std::min(eye_m, ground_m));
}

}  // namespace fvss::scene
