// Attitude conversions of the seed's equations (7)-(11). Round trips are exact up to rounding,
// so the tolerances are a few hundred ulps of a unit quantity (1e-12); the Euler read-out near
// +-90 deg pitch loses precision as sqrt(eps) (asin near 1), hence 1e-7 there.
#include <gtest/gtest.h>

#include <numbers>

#include "runtime/fdm/rotation.h"

using namespace fvss::fdm;

namespace {
constexpr double kPi = std::numbers::pi;
constexpr double kDeg = kPi / 180;

Eigen::Matrix3d rz(double a) { return Eigen::AngleAxisd(a, Eigen::Vector3d::UnitZ()).toRotationMatrix(); }
Eigen::Matrix3d ry(double a) { return Eigen::AngleAxisd(a, Eigen::Vector3d::UnitY()).toRotationMatrix(); }
Eigen::Matrix3d rx(double a) { return Eigen::AngleAxisd(a, Eigen::Vector3d::UnitX()).toRotationMatrix(); }
}  // namespace

TEST(Rotation, QuaternionOfEulerIsTheYawPitchRollSequence) {
  for (double yaw = -170; yaw <= 180; yaw += 35)
    for (double pitch = -85; pitch <= 85; pitch += 17)
      for (double roll = -175; roll <= 180; roll += 25) {
        const EulerAngles e{yaw * kDeg, pitch * kDeg, roll * kDeg};
        const Eigen::Matrix3d expected = rz(e.yaw) * ry(e.pitch) * rx(e.roll);
        const Eigen::Quaterniond q = quaternion_from_euler(e);
        EXPECT_NEAR(q.norm(), 1.0, 1e-14);
        EXPECT_LT((dcm_from_quaternion(q) - expected).cwiseAbs().maxCoeff(), 1e-12);
        // The paper's written-out form agrees with Eigen's own conversion.
        EXPECT_LT((dcm_from_quaternion(q) - q.toRotationMatrix()).cwiseAbs().maxCoeff(), 1e-12);
        const EulerAngles back = euler_from_quaternion(q);
        EXPECT_NEAR(wrap_pi(back.yaw - e.yaw), 0, 1e-12);
        EXPECT_NEAR(back.pitch, e.pitch, 1e-12);
        EXPECT_NEAR(wrap_pi(back.roll - e.roll), 0, 1e-12);
      }
}

TEST(Rotation, VerticalPitchHasNoSingularity) {
  for (double sign : {-1.0, 1.0})
    for (double yaw = -150; yaw <= 180; yaw += 30)
      for (double roll = -150; roll <= 180; roll += 30) {
        const EulerAngles e{yaw * kDeg, sign * kPi / 2, roll * kDeg};
        const Eigen::Quaterniond q = quaternion_from_euler(e);
        const EulerAngles back = euler_from_quaternion(q);
        EXPECT_TRUE(std::isfinite(back.yaw) && std::isfinite(back.roll));
        EXPECT_NEAR(back.pitch, sign * kPi / 2, 1e-7);
        EXPECT_EQ(back.roll, 0.0);
        // Same attitude: the read-out gives a different split of yaw and roll, not another orientation.
        const Eigen::Quaterniond again = quaternion_from_euler(back);
        EXPECT_NEAR(std::abs(again.dot(q)), 1.0, 1e-12);
      }
}

TEST(Rotation, QuaternionRateIsHalfQTimesOmega) {
  const Eigen::Quaterniond q = quaternion_from_euler({0.3, -0.4, 1.1});
  const Eigen::Vector3d w(0.2, -0.7, 0.45);
  const Eigen::Vector4d qv(q.w(), q.x(), q.y(), q.z());
  const Eigen::Vector4d rate = quaternion_rate(qv, w);
  // Finite difference of q(t) = q (x) exp(w t / 2): central, h = 1e-6, error ~ h^2.
  const double h = 1e-6;
  auto at = [&](double t) {
    const Eigen::Quaterniond d(Eigen::AngleAxisd(w.norm() * t, w.normalized()));
    const Eigen::Quaterniond r = q * d;
    return Eigen::Vector4d(r.w(), r.x(), r.y(), r.z());
  };
  EXPECT_LT(((at(h) - at(-h)) / (2 * h) - rate).norm(), 1e-9);
  // The rate is orthogonal to q: it preserves the unit norm.
  EXPECT_NEAR(rate.dot(qv), 0.0, 1e-15);
}

TEST(Rotation, SeedAxesAreForwardUpRight) {
  // Ours: x forward, y right, z down. The seed's: x forward, y up, z right.
  EXPECT_EQ(to_seed_axes({1, 2, 3}), Eigen::Vector3d(1, -3, 2));
  const EulerAngles seed = to_seed_euler({0.2, 0.1, -0.3});
  EXPECT_EQ(seed.yaw, -0.2);  // the seed's yaw turns about its y axis, which points up
  EXPECT_EQ(seed.pitch, 0.1);
  EXPECT_EQ(seed.roll, -0.3);
}
