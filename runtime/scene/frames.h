// The one place where the flight model's frames meet the database's:
//   database frame: x east, y north, z up (metres above mean sea level), formats/geo_frame.h
//   flight model (flat Earth): North-East-Down from the same origin, at sea level below it
//   body axes: x forward, y right, z down;  model axes (formats/model.h): x forward, y left, z up
// The flight model's north is the database's grid north (+y), so a true heading from a config
// becomes a grid heading by subtracting the meridian convergence (GeoFrame::convergence_rad).
#pragma once

#include <Eigen/Geometry>
#include <osg/Quat>
#include <osg/Vec3d>

namespace fvss::scene {

inline osg::Vec3d db_from_ned(const Eigen::Vector3d& ned) { return osg::Vec3d(ned.y(), ned.x(), -ned.z()); }
inline Eigen::Vector3d ned_from_db(const osg::Vec3d& db) { return Eigen::Vector3d(db.y(), db.x(), -db.z()); }

// Rotations as OpenSceneGraph quaternions (q * v rotates v, as Eigen's do).
osg::Quat db_from_body(const Eigen::Quaterniond& q_body_to_ned);
osg::Quat db_from_model(const Eigen::Quaterniond& q_body_to_ned);

}  // namespace fvss::scene
