#include "runtime/fdm/fast_math.h"
#include "runtime/fdm/rotation.h"

#include <cmath>
#include <numbers>

namespace fvss::fdm {

Eigen::Quaterniond quaternion_from_euler(const EulerAngles& e) {
  const double cy = std::cos(e.yaw / 2), sy = std::sin(e.yaw / 2);
  const double cp = std::cos(e.pitch / 2), sp = std::sin(e.pitch / 2);
  const double cr = std::cos(e.roll / 2), sr = std::sin(e.roll / 2);
  return Eigen::Quaterniond(cy * cp * cr + sy * sp * sr,   // w
                            cy * cp * sr - sy * sp * cr,   // x
                            cy * sp * cr + sy * cp * sr,   // y
                            sy * cp * cr - cy * sp * sr);  // z
}

Eigen::Matrix3d dcm_from_quaternion(const Eigen::Quaterniond& q) {
  const double w = q.w(), x = q.x(), y = q.y(), z = q.z();
  Eigen::Matrix3d c;
  c << w * w + x * x - y * y - z * z, 2 * (x * y - w * z), 2 * (x * z + w * y),
      2 * (x * y + w * z), w * w - x * x + y * y - z * z, 2 * (y * z - w * x),
      2 * (x * z - w * y), 2 * (y * z + w * x), w * w - x * x - y * y + z * z;
  return c;
}

EulerAngles euler_from_dcm(const Eigen::Matrix3d& c) {
  EulerAngles e;
  const double s = -c(2, 0);
  // Within ~1e-7 rad of vertical the roll/yaw split is numerically meaningless: give it all to yaw.
  if (std::abs(s) > 1.0 - 1e-14) {
    e.pitch = std::copysign(std::numbers::pi / 2, s);
    e.roll = 0;
    e.yaw = std::atan2(-c(0, 1), c(1, 1));
    return e;
  }
  // atan2 of sin and cos of pitch is well conditioned everywhere, unlike asin near +-1.
  e.pitch = fast_atan2(s, std::sqrt(c(2, 1) * c(2, 1) + c(2, 2) * c(2, 2)));
  e.yaw = fast_atan2(c(1, 0), c(0, 0));
  e.roll = fast_atan2(c(2, 1), c(2, 2));
  return e;
}

EulerAngles euler_from_quaternion(const Eigen::Quaterniond& q) {
  return euler_from_dcm(dcm_from_quaternion(q.normalized()));
}

Eigen::Vector4d quaternion_rate(const Eigen::Vector4d& q, const Eigen::Vector3d& w) {
  // 1/2 q (x) (0, w), Hamilton product with q = (q0, q1, q2, q3).
  return 0.5 * Eigen::Vector4d(-q[1] * w.x() - q[2] * w.y() - q[3] * w.z(),
                               q[0] * w.x() + q[2] * w.z() - q[3] * w.y(),
                               q[0] * w.y() + q[3] * w.x() - q[1] * w.z(),
                               q[0] * w.z() + q[1] * w.y() - q[2] * w.x());
}

double wrap_pi(double a) {
  if (a > -std::numbers::pi && a <= std::numbers::pi) return a;  // the common case, no division
  a = std::remainder(a, 2 * std::numbers::pi);
  return a <= -std::numbers::pi ? a + 2 * std::numbers::pi : a;
}

Eigen::Vector3d to_seed_axes(const Eigen::Vector3d& v) { return {v.x(), -v.z(), v.y()}; }

EulerAngles to_seed_euler(const EulerAngles& e) { return {-e.yaw, e.pitch, e.roll}; }

}  // namespace fvss::fdm
