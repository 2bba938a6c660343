// The equations of motion against closed forms: a torque-free body keeps its angular momentum
// (in the inertial frame) and its rotational energy; a body falling in vacuum on the flat
// Earth follows h = h0 - g t^2 / 2 exactly (RK4 integrates a quadratic exactly, so the only
// error is rounding); and each integrator converges at its order.
#include <gtest/gtest.h>

#include <cmath>

#include "runtime/fdm/integrator.h"
#include "tests/fdm/fdm_test_support.h"

using namespace fvss::fdm;

namespace {

// An asymmetric body with every product of inertia non-zero, spinning near its unstable
// intermediate axis: the hardest torque-free case (the tumbling brick of NASA's Atmos_02).
Vehicle tumbling_body() {
  Vehicle v;
  v.name = "tumbler";
  v.mass.mass = 3;
  v.mass.inertia << 2.0, -0.3, -0.2, -0.3, 5.0, -0.1, -0.2, -0.1, 6.0;
  return v;
}

StateVector spinning(double rate_scale) {
  StateVector x = StateVector::Zero();
  position(x) << 0, 0, -10000;
  set_attitude(x, quaternion_from_euler({0.3, -0.2, 0.5}));
  omega(x) = rate_scale * Eigen::Vector3d(0.5, 3.0, -0.4);
  return x;
}

StepInputs no_inputs() { return StepInputs{}; }

Eigen::Vector3d momentum_inertial(const Vehicle& v, const StateVector& x) {
  return attitude_quaternion(x).normalized() * (v.mass.inertia * Eigen::Vector3d(omega(x)));
}

double rotational_energy(const Vehicle& v, const StateVector& x) {
  const Eigen::Vector3d w = omega(x);
  return 0.5 * w.dot(v.mass.inertia * w);
}

StateVector integrate(const Vehicle& v, Integrator method, double dt, double duration, StateVector x) {
  FlightModel model(v, EarthModel::kFlat);
  const StepInputs in = no_inputs();
  const long steps = std::lround(duration / dt);
  for (long i = 0; i < steps; ++i) integrate_step(method, model, in, static_cast<double>(i) * dt, dt, x);
  return x;
}

}  // namespace

TEST(RigidBody, TorqueFreeBodyConservesMomentumAndEnergy) {
  const Vehicle v = tumbling_body();
  const StateVector x0 = spinning(1.0);
  const StateVector x = integrate(v, Integrator::kRk4, 1.0 / 120, 60.0, x0);
  const Eigen::Vector3d h0 = momentum_inertial(v, x0), h = momentum_inertial(v, x);
  // RK4's error per step is O((w dt)^5) with w dt = 0.026: 1e-9 relative over 7200 steps,
  // and the body tumbles (the momentum vector in body axes swings through large angles).
  EXPECT_LT((h - h0).norm() / h0.norm(), 1e-6);
  EXPECT_NEAR(rotational_energy(v, x) / rotational_energy(v, x0), 1.0, 1e-6);
  const Eigen::Vector3d w_body_end = omega(x), w_body_start = omega(x0);
  EXPECT_GT((w_body_end - w_body_start).norm(), 0.5) << "the test body should really tumble";
}

TEST(RigidBody, FreeFallInVacuumMatchesTheClosedForm) {
  Vehicle v = tumbling_body();
  StateVector x0 = StateVector::Zero();
  position(x0) << 100, -50, -5000;
  velocity(x0) << 20, 5, -30;  // thrown upwards and sideways
  set_attitude(x0, Eigen::Quaterniond::Identity());
  const double t = 25;
  const StateVector x = integrate(v, Integrator::kRk4, 1.0 / 120, t, x0);
  const double g = kStandardGravity;
  EXPECT_NEAR(x[2], -5000 - 30 * t + 0.5 * g * t * t, 1e-8);
  EXPECT_NEAR(x[0], 100 + 20 * t, 1e-9);
  EXPECT_NEAR(x[1], -50 + 5 * t, 1e-9);
  EXPECT_NEAR(x[5], -30 + g * t, 1e-10);
}

TEST(RigidBody, IntegratorsConvergeAtTheirOrder) {
  const Vehicle v = tumbling_body();
  const StateVector x0 = spinning(1.0);
  const double t = 10;
  const StateVector reference = integrate(v, Integrator::kRk4, 1.0 / 3200, t, x0);
  auto error = [&](Integrator m, double dt) {
    const StateVector x = integrate(v, m, dt, t, x0);
    return (Eigen::Vector3d(omega(x)) - Eigen::Vector3d(omega(reference))).norm();
  };
  // Halving the step divides the error by 2^order (within 25%: the constant of the leading
  // error term varies a little between step sizes).
  const double euler = error(Integrator::kEuler, 1.0 / 200) / error(Integrator::kEuler, 1.0 / 400);
  const double heun = error(Integrator::kHeun, 1.0 / 100) / error(Integrator::kHeun, 1.0 / 200);
  const double rk4 = error(Integrator::kRk4, 1.0 / 50) / error(Integrator::kRk4, 1.0 / 100);
  std::printf("error ratio on halving the step: Euler %.2f, Heun %.2f, RK4 %.2f\n", euler, heun, rk4);
  EXPECT_NEAR(euler, 2.0, 0.5);
  EXPECT_NEAR(heun, 4.0, 1.0);
  EXPECT_NEAR(rk4, 16.0, 4.0);
}

TEST(RigidBody, PitchesThroughTheVerticalWithoutASingularity) {
  // A body pitching at a steady 1 rad/s about a principal axis (no torque keeps it so) loops
  // through +90 and -90 deg of pitch; with Euler-angle kinematics the yaw and roll rates would
  // blow up there (tan theta), with the quaternion nothing happens.
  Vehicle v;
  v.name = "looper";
  v.mass.mass = 2;
  v.mass.inertia = Eigen::Vector3d(1.0, 2.0, 3.0).asDiagonal();
  StateVector x = StateVector::Zero();
  position(x) << 0, 0, -1e6;  // falling freely all along, far from any ground
  set_attitude(x, quaternion_from_euler({0.4, 0.0, 0.0}));
  omega(x) << 0, 1.0, 0;
  const StateVector start = x;
  FlightModel model(v, EarthModel::kFlat);
  const double dt = 1.0 / 120;
  const long steps = std::lround(2 * M_PI / dt);
  double highest = 0, lowest = 0;
  for (long i = 0; i < steps; ++i) {
    integrate_step(Integrator::kRk4, model, no_inputs(), static_cast<double>(i) * dt, dt, x);
    const EulerAngles e = euler_from_quaternion(attitude_quaternion(x));
    ASSERT_TRUE(std::isfinite(e.yaw) && std::isfinite(e.pitch) && std::isfinite(e.roll)) << i;
    highest = std::max(highest, e.pitch);
    lowest = std::min(lowest, e.pitch);
  }
  // The sampled pitch comes within half a step (0.004 rad) of the vertical both ways; 754
  // steps of 1/120 s fall short of 2 pi by `left`, which the expected attitude accounts for.
  const double left = 2 * M_PI - static_cast<double>(steps) * dt;
  EXPECT_GT(highest, M_PI / 2 - 0.005);
  EXPECT_LT(lowest, -M_PI / 2 + 0.005);
  const Eigen::Quaterniond expected =
      attitude_quaternion(start) * Eigen::Quaterniond(Eigen::AngleAxisd(-left, Eigen::Vector3d::UnitY()));
  // RK4 on the quaternion's exponential: (w dt)^5 / 120 = 3e-13 rad a step, 754 steps.
  const double miss = attitude_quaternion(x).normalized().angularDistance(expected);
  std::printf("loop through the vertical: attitude after one revolution off by %.2e rad\n", miss);
  EXPECT_LT(miss, 1e-9);
  EXPECT_LT((Eigen::Vector3d(omega(x)) - Eigen::Vector3d(0, 1, 0)).norm(), 1e-12);
}
