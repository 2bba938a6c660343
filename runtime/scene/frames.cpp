#include "runtime/scene/frames.h"

namespace fvss::scene {
namespace {

osg::Quat to_osg(const Eigen::Quaterniond& q) { return osg::Quat(q.x(), q.y(), q.z(), q.w()); }

// NED -> ENU swaps north and east and flips down: a proper rotation (determinant +1).
Eigen::Matrix3d db_from_ned_matrix() { return (Eigen::Matrix3d() << 0, 1, 0, 1, 0, 0, 0, 0, -1).finished(); }

}  // namespace

osg::Quat db_from_body(const Eigen::Quaterniond& q_body_to_ned) {
  const Eigen::Matrix3d r = db_from_ned_matrix() * q_body_to_ned.normalized().toRotationMatrix();
  return to_osg(Eigen::Quaterniond(r));
}

osg::Quat db_from_model(const Eigen::Quaterniond& q_body_to_ned) {
  // Model axes are body axes turned half a turn about x (y left, z up).
  const Eigen::Matrix3d body_from_model = Eigen::Vector3d(1, -1, -1).asDiagonal();
  const Eigen::Matrix3d r = db_from_ned_matrix() * q_body_to_ned.normalized().toRotationMatrix() * body_from_model;
  return to_osg(Eigen::Quaterniond(r));
}

}  // namespace fvss::scene
