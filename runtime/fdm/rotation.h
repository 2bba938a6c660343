// Attitude conversions of the seed's equations (7), (8), (10), (11): quaternion <-> direction
// cosine matrix <-> Euler angles (yaw psi, pitch theta, roll phi; the paper calls roll gamma).
//
// Conventions (used everywhere in runtime/fdm): body axes x forward, y right, z down; the
// reference frame is local North-East-Down (or, on the round Earth, whatever frame the caller
// names). The quaternion q_body_to_ref is Hamilton, scalar first, and transforms coordinates:
// v_ref = q_body_to_ref * v_body. Its matrix C_ref_body = Rz(yaw) Ry(pitch) Rx(roll).
// The quaternion integrates without a singularity; only the Euler read-out has one at
// pitch +-90 deg, where roll is set to zero and the whole heading is given to yaw.
#pragma once

#include <Eigen/Geometry>

namespace fvss::fdm {

struct EulerAngles {
  double yaw = 0;    // psi, rad, positive nose right
  double pitch = 0;  // theta, rad, positive nose up
  double roll = 0;   // phi (the paper's gamma), rad, positive right wing down
};

// Eq. (10): quaternion of the yaw-pitch-roll sequence.
Eigen::Quaterniond quaternion_from_euler(const EulerAngles& e);

// Eq. (7)/(8): C_ref_body from the quaternion, written out as in the paper (no Eigen shortcut),
// so the test can compare it with Eigen's own conversion.
Eigen::Matrix3d dcm_from_quaternion(const Eigen::Quaterniond& q_body_to_ref);

// Eq. (11): Euler angles from C_ref_body; the pitch +-90 deg case returns roll = 0.
EulerAngles euler_from_dcm(const Eigen::Matrix3d& c_ref_body);
EulerAngles euler_from_quaternion(const Eigen::Quaterniond& q_body_to_ref);

// Eq. (9): the rate of change of q_body_to_ref for body rates omega_body (rad/s):
// q_dot = 1/2 q (x) (0, omega). Returned as (w, x, y, z) coefficients.
Eigen::Vector4d quaternion_rate(const Eigen::Vector4d& q_wxyz, const Eigen::Vector3d& omega_body);

// Wraps an angle to (-pi, pi].
double wrap_pi(double angle);

// The seed paper's body axes are x forward, y up, z right: a vector in ours is (x, -z, y) there.
// Its yaw is positive nose left (about y up), pitch and roll as ours.
Eigen::Vector3d to_seed_axes(const Eigen::Vector3d& v_body);
EulerAngles to_seed_euler(const EulerAngles& e);

}  // namespace fvss::fdm
