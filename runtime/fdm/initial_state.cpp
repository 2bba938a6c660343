#include "runtime/fdm/initial_state.h"

#include <cmath>

#include "runtime/fdm/rotation.h"

namespace fvss::fdm {

StateVector state_vector_of(const InitialState& st, EarthModel earth) {
  const Eigen::Quaterniond q_body_to_ned = quaternion_from_euler(st.attitude);
  const Eigen::Vector3d v_ned = q_body_to_ned * st.v_body;
  StateVector x = StateVector::Zero();
  omega(x) = st.omega_body;
  if (earth == EarthModel::kFlat) {
    position(x) << st.north, st.east, -st.position.altitude;
    velocity(x) = v_ned;
    set_attitude(x, q_body_to_ned);
    return x;
  }
  const Eigen::Matrix3d c_ecef_ned = ecef_from_ned(st.position.latitude, st.position.longitude);
  const Eigen::Vector3d r = ecef_from_geodetic(st.position);
  position(x) = r;
  velocity(x) = c_ecef_ned * v_ned + Eigen::Vector3d(0, 0, wgs84::kRotationRate).cross(r);
  set_attitude(x, (Eigen::Quaterniond(c_ecef_ned) * q_body_to_ned).normalized());
  return x;
}

Eigen::Vector3d ned_fixed_body_rates(const Geodetic& p, const Eigen::Vector3d& v_ned, const Eigen::Matrix3d& c_ned_body) {
  const Eigen::Vector3d transport = transport_rate_ned(p, v_ned);
  const Eigen::Vector3d earth(wgs84::kRotationRate * std::cos(p.latitude), 0.0, -wgs84::kRotationRate * std::sin(p.latitude));
  return c_ned_body.transpose() * (transport + earth);
}

}  // namespace fvss::fdm
