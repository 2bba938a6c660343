// The integrated state of the flight model: 15 numbers in one fixed-size vector so the
// integrators combine stages with plain vector arithmetic and nothing allocates.
//   position  (3)  m     flat: NED from the origin at sea level; WGS-84: ECI
//   velocity  (3)  m/s   in the same frame (Earth-relative on the flat Earth, inertial in ECI)
//   attitude  (4)        q_body_to_frame, scalar first (w, x, y, z)
//   omega     (3)  rad/s body rates with respect to the inertial frame, body axes
//   engine    (1)  rad/s crankshaft speed
//   propeller (1)  rad   blade angle, wrapped to [0, 2 pi) after each step
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace fvss::fdm {

inline constexpr int kStateSize = 15;
using StateVector = Eigen::Matrix<double, kStateSize, 1>;

namespace state_index {
inline constexpr int kPosition = 0;
inline constexpr int kVelocity = 3;
inline constexpr int kAttitude = 6;
inline constexpr int kOmega = 10;
inline constexpr int kEngineSpeed = 13;
inline constexpr int kPropellerAngle = 14;
}  // namespace state_index

inline auto position(StateVector& x) { return x.segment<3>(state_index::kPosition); }
inline auto position(const StateVector& x) { return x.segment<3>(state_index::kPosition); }
inline auto velocity(StateVector& x) { return x.segment<3>(state_index::kVelocity); }
inline auto velocity(const StateVector& x) { return x.segment<3>(state_index::kVelocity); }
inline auto attitude(StateVector& x) { return x.segment<4>(state_index::kAttitude); }
inline auto attitude(const StateVector& x) { return x.segment<4>(state_index::kAttitude); }
inline auto omega(StateVector& x) { return x.segment<3>(state_index::kOmega); }
inline auto omega(const StateVector& x) { return x.segment<3>(state_index::kOmega); }

inline Eigen::Quaterniond attitude_quaternion(const StateVector& x) {
  const auto q = attitude(x);
  return Eigen::Quaterniond(q[0], q[1], q[2], q[3]);
}
inline void set_attitude(StateVector& x, const Eigen::Quaterniond& q) {
  attitude(x) << q.w(), q.x(), q.y(), q.z();
}

}  // namespace fvss::fdm
