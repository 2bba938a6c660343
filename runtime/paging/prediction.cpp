#include "runtime/paging/prediction.h"

#include <cmath>

namespace fvss::paging {
namespace {

Vec3 yawed(const Vec3& v, double angle_rad) {
  const double c = std::cos(angle_rad), s = std::sin(angle_rad);
  return {c * v.x - s * v.y, s * v.x + c * v.y, v.z};
}

// Displacement after t seconds at constant speed turning at rate w: the integral of the yawed
// horizontal velocity, exact (not stepped), with the straight line as the w -> 0 limit.
Vec3 displacement(const Vec3& velocity, double w, double t) {
  const Vec3 horizontal{velocity.x, velocity.y, 0};
  const Vec3 left{-velocity.y, velocity.x, 0};
  const double wt = w * t;
  const bool straight = std::abs(wt) < 1e-9;
  const double along = straight ? t : std::sin(wt) / w;
  const double across = straight ? w * t * t / 2 : (1 - std::cos(wt)) / w;
  return horizontal * along + left * across + Vec3{0, 0, velocity.z * t};
}

}  // namespace

std::vector<ViewCamera> predict_cameras(const ViewCamera& now, const Vec3& velocity_m_s, double turn_rate_rad_s,
                                        double horizon_s, int samples) {
  std::vector<ViewCamera> cameras;
  for (int i = 1; i <= samples; ++i) {
    const double t = horizon_s * i / samples;
    ViewCamera camera = now;
    camera.position_m = now.position_m + displacement(velocity_m_s, turn_rate_rad_s, t);
    camera.forward = yawed(now.forward, turn_rate_rad_s * t);
    camera.up = yawed(now.up, turn_rate_rad_s * t);
    cameras.push_back(camera);
  }
  return cameras;
}

}  // namespace fvss::paging
