// Frames meet at one place (scene/frames.h) and the views and instruments are built on them:
// what the flight model calls north-east-down, body and model axes lands where the database's
// x east, y north, z up says; each view looks where a pilot expects; the attitude indicator's
// ground is the part of the dial below the horizon.
#include <gtest/gtest.h>

#include <Eigen/Geometry>

#include <cmath>
#include <numbers>

#include "runtime/scene/attitude_indicator.h"
#include "runtime/scene/camera_views.h"
#include "runtime/scene/frames.h"

namespace fvss::scene {
namespace {

constexpr double kPi = std::numbers::pi;

// Body to NED for yaw (heading), pitch, roll: the aerospace 3-2-1 sequence.
Eigen::Quaterniond attitude(double yaw, double pitch, double roll) {
  return Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()) * Eigen::AngleAxisd(pitch, Eigen::Vector3d::UnitY()) *
         Eigen::AngleAxisd(roll, Eigen::Vector3d::UnitX());
}

void expect_near(const osg::Vec3d& a, const osg::Vec3d& b, double tol = 1e-9) {
  EXPECT_NEAR(a.x(), b.x(), tol);
  EXPECT_NEAR(a.y(), b.y(), tol);
  EXPECT_NEAR(a.z(), b.z(), tol);
}

TEST(Frames, NorthEastDownIsYXMinusZ) {
  expect_near(db_from_ned(Eigen::Vector3d(100, 20, -3000)), osg::Vec3d(20, 100, 3000));
  const Eigen::Vector3d back = ned_from_db(osg::Vec3d(20, 100, 3000));
  EXPECT_EQ(back, Eigen::Vector3d(100, 20, -3000));
}

TEST(Frames, BodyAxesInTheDatabaseFrame) {
  // Heading east, level: the nose points +x, the right wing -y (south), the belly down.
  const osg::Quat east = db_from_body(attitude(kPi / 2, 0, 0));
  expect_near(east * osg::Vec3d(1, 0, 0), osg::Vec3d(1, 0, 0));
  expect_near(east * osg::Vec3d(0, 1, 0), osg::Vec3d(0, -1, 0));
  expect_near(east * osg::Vec3d(0, 0, 1), osg::Vec3d(0, 0, -1));
  // Heading north, 30 deg nose up: the nose climbs.
  const osg::Quat climb = db_from_body(attitude(0, kPi / 6, 0));
  expect_near(climb * osg::Vec3d(1, 0, 0), osg::Vec3d(0, std::cos(kPi / 6), std::sin(kPi / 6)));
  // Heading north, right wing down 20 deg.
  const osg::Quat bank = db_from_body(attitude(0, 0, kPi / 9));
  EXPECT_LT((bank * osg::Vec3d(0, 1, 0)).z(), -0.3);
}

TEST(Frames, ModelAxesAreBodyAxesHalfATurnAboutX) {
  // Model axes: x forward, y left, z up (formats/model.h). Heading north, level.
  const osg::Quat q = db_from_model(attitude(0, 0, 0));
  expect_near(q * osg::Vec3d(1, 0, 0), osg::Vec3d(0, 1, 0));   // nose north
  expect_near(q * osg::Vec3d(0, 1, 0), osg::Vec3d(-1, 0, 0));  // left wing west
  expect_near(q * osg::Vec3d(0, 0, 1), osg::Vec3d(0, 0, 1));   // up is up
}

AircraftPlacement aircraft_heading(double heading) {
  return {osg::Vec3d(5000, -2000, 3000), db_from_body(attitude(heading, 0, 0))};
}

TEST(CameraViews, ChaseIsBehindAndAboveAlongTheHeading) {
  ChaseCamera chase(22, 5);
  const AircraftPlacement a = aircraft_heading(kPi / 2);  // east
  const CameraPose p = chase.update(a, 0.02, 0.8);
  EXPECT_NEAR(p.eye.x(), a.position.x() - 22, 1e-6);
  EXPECT_NEAR(p.eye.y(), a.position.y(), 1e-6);
  EXPECT_NEAR(p.eye.z(), a.position.z() + 5, 1e-6);
  EXPECT_GT(p.forward.x(), 0.9);  // looking east, at the aircraft
  EXPECT_NEAR(grid_heading(a.body_to_db), kPi / 2, 1e-12);
  // The heading is followed with a lag: after a sudden turn to north the camera swings over.
  CameraPose later = p;
  for (int i = 0; i < 50; ++i) later = chase.update(aircraft_heading(0), 0.02, 0.8);  // 1 s
  const double lagged = std::atan2(later.forward.x(), later.forward.y());
  EXPECT_GT(lagged, 0.1);
  EXPECT_LT(lagged, kPi / 2 * 0.5);  // more than half of the way after 1.25 time constants
}

TEST(CameraViews, CockpitEyeTurnsWithTheAircraft) {
  const AircraftPlacement a{osg::Vec3d(0, 0, 1000), db_from_body(attitude(kPi, 0.2, 0.3))};
  const osg::Vec3d eye_body(0.35, -0.3, -0.95);
  const CameraPose p = cockpit_camera(a, eye_body, 1.0);
  expect_near(p.eye, a.position + a.body_to_db * eye_body);
  const osg::Vec3d nose = a.body_to_db * osg::Vec3d(1, 0, 0);
  EXPECT_NEAR(p.forward * nose, std::cos(6 * kPi / 180), 1e-9);  // 6 deg below the nose
  EXPECT_NEAR(p.forward * p.up, 0, 1e-12);
}

TEST(CameraViews, TowerZoomsWithDistance) {
  const osg::Vec3d tower(0, 0, 100);
  const CameraPose near_view = tower_camera(tower, {osg::Vec3d(300, 0, 400), osg::Quat()}, 0.8);
  const CameraPose far_view = tower_camera(tower, {osg::Vec3d(6000, 0, 1000), osg::Quat()}, 0.8);
  EXPECT_LT(far_view.vertical_fov, near_view.vertical_fov);
  // The 10 m aircraft keeps about an eighth of the picture when far.
  const double distance = (osg::Vec3d(6000, 0, 1000) - tower).length();
  EXPECT_NEAR(2 * std::tan(far_view.vertical_fov / 2) * distance / 10, 8, 0.1);
  EXPECT_GT(far_view.forward.x(), 0.98);
}

TEST(CameraViews, FreeCameraFliesWhereItLooks) {
  FreeCamera free;
  CameraPose start;
  start.eye = osg::Vec3d(0, 0, 500);
  start.forward = osg::Vec3d(0, 1, 0);
  free.place(start);
  free.look(kPi / 2, 0);  // turn right: now east
  free.move(100, 0, 10);
  expect_near(free.pose(0.8).eye, osg::Vec3d(100, 0, 510), 1e-9);
}

double polygon_area(const std::vector<osg::Vec2>& p) {
  double a = 0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    const osg::Vec2& u = p[i];
    const osg::Vec2& v = p[(i + 1) % p.size()];
    a += u.x() * v.y() - v.x() * u.y();
  }
  return std::abs(a) / 2;
}

TEST(AttitudeIndicator, GroundIsTheCircularSegmentBelowTheHorizon) {
  const osg::Vec2 centre(200, 150);
  const float r = 100;
  // Level: half the dial; the polygon of 256 edges loses (1 - sin(2pi/n)/(2pi/n)) of the disc.
  const double disc = 3.14159265358979 * r * r;
  EXPECT_NEAR(polygon_area(disc_below_line(centre, r, centre, osg::Vec2(1, 0), 256)), disc / 2, disc * 1e-3);
  // Nose up: the horizon lies 40 px below the centre; the ground is a circular segment of
  // height 60 px: r^2 acos(d/r) - d sqrt(r^2 - d^2) with d = 40.
  const double d = 40, segment = r * r * std::acos(d / r) - d * std::sqrt(r * r - d * d);
  EXPECT_NEAR(polygon_area(disc_below_line(centre, r, centre - osg::Vec2(0, 40), osg::Vec2(1, 0), 256)), segment,
              segment * 2e-3);
  // Banked: the same area whatever the roll.
  const osg::Vec2 along(std::cos(0.5f), std::sin(0.5f));
  const osg::Vec2 point = centre + osg::Vec2(std::sin(0.5f), -std::cos(0.5f)) * 40;
  EXPECT_NEAR(polygon_area(disc_below_line(centre, r, point, along, 256)), segment, segment * 5e-3);
  // Pitched beyond the dial: no ground at all.
  EXPECT_TRUE(disc_below_line(centre, r, centre - osg::Vec2(0, 150), osg::Vec2(1, 0)).empty());
}

}  // namespace
}  // namespace fvss::scene
