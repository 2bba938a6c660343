// NASA TM-2015-218675 six-degree-of-freedom check cases, from ../shared/data/checkcases/
// (reference: sim_05, whose 0.01 s output agrees with sims 01, 04 and 06 to 6-7 digits).
// Atmos_01, the dropped sphere, tests gravitation (WGS-84 + J2) and the translational
// equations on the rotating Earth; Atmos_02, the tumbling brick, the rotational equations.
// Runs at 200 Hz RK4 so every 0.1 s reference row falls on a step.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "runtime/fdm_io/initial_state_file.h"
#include "tests/fdm/fdm_test_support.h"
#include "tests/fdm/reference_csv.h"
#include "tests/support/shared_data.h"

using namespace fvss::fdm;

namespace {

constexpr double kFoot = 0.3048;
constexpr double kDeg = 180 / std::numbers::pi;

struct CaseRun {
  std::vector<Outputs> samples;  // every 0.1 s from 0 to 30 s
};

CaseRun run_vehicle(const Vehicle& vehicle, const std::string& initial, Integrator integrator, double rate = 200) {
  SimulationOptions o;
  o.earth = EarthModel::kWgs84;
  o.step_rate = rate;
  o.integrator = integrator;
  auto sim = fvss::test::make_simulation(vehicle, o);
  const auto st = fvss::fdm_io::load_initial_state_file(std::string(FVSS_SOURCE_DIR) + "/data/checkcases/" + initial);
  EXPECT_TRUE(st.ok()) << st.error();
  const auto reset = sim->reset(*st);
  EXPECT_TRUE(reset.ok()) << reset.error();
  CaseRun run;
  const int per_sample = static_cast<int>(std::lround(rate / 10));
  for (int i = 0; i <= 300; ++i) {
    run.samples.push_back(sim->outputs());
    for (int k = 0; k < per_sample && i < 300; ++k) sim->step();
  }
  return run;
}

CaseRun run_case(const std::string& vehicle, const std::string& initial, Integrator integrator, double rate = 200) {
  return run_vehicle(fvss::test::shipped_vehicle(vehicle), initial, integrator, rate);
}

double angle_error_deg(double a_deg, double b_deg) {
  return std::abs(std::remainder(a_deg - b_deg, 360.0));
}

}  // namespace

TEST(CheckCase, Atmos01DroppedSphere) {
  FVSS_SHARED_FILE_OR_SKIP(csv_path, "checkcases/Atmos_01_DroppedSphere/Atmos_01_sim_05.csv");
  const auto ref = fvss::test::read_reference_csv(csv_path);
  const CaseRun run = run_case("nasa_dragless_sphere.json", "atmos_01_initial.json", Integrator::kRk4);
  double worst_altitude = 0, worst_speed = 0, worst_east = 0, worst_gravity = 0;
  for (std::size_t i = 0; i < run.samples.size(); ++i) {
    const std::size_t row = i * 10;
    ASSERT_NEAR(ref["time"][row], 0.1 * i, 1e-6);
    const Outputs& o = run.samples[i];
    worst_altitude = std::max(worst_altitude, std::abs(o.altitude / kFoot - ref["altitudeMsl_ft"][row]));
    worst_speed = std::max(worst_speed, std::abs(o.v_ned.z() / kFoot - ref["feVelocity_ft_s_Z"][row]));
    worst_east = std::max(worst_east, std::abs(o.v_ned.y() / kFoot - ref["feVelocity_ft_s_Y"][row]));
    worst_gravity = std::max(worst_gravity, std::abs(o.gravity / kFoot - ref["localGravity_ft_s2"][row]));
  }
  std::printf("Atmos_01: max |error| altitude %.3g ft, down speed %.3g ft/s, east speed %.3g ft/s, gravity %.3g ft/s^2\n",
              worst_altitude, worst_speed, worst_east, worst_gravity);
  // After a 14400 ft fall the references agree among themselves to ~1e-3 ft; RK4 at 200 Hz
  // integrates a smooth field with error ~1e-9 of that, so 0.01 ft leaves room only for a
  // difference in constants (GM, J2, a, omega_e), which would show at the 0.1-1 ft level.
  EXPECT_LT(worst_altitude, 0.01);
  EXPECT_LT(worst_speed, 1e-3);
  // The Coriolis drift east (2.1 ft/s at 30 s) checks the Earth's rotation.
  EXPECT_LT(worst_east, 1e-4);
  EXPECT_LT(worst_gravity, 1e-6);
  const Outputs& end = run.samples.back();
  EXPECT_NEAR(end.geodetic.longitude * kDeg, ref["longitude_deg"].back(), 1e-9);
  // The atmosphere: NASA's tools are ~0.1% off pure US76 at 30000 ft (PROVENANCE.txt), so 0.2%.
  for (std::size_t i : {std::size_t{0}, run.samples.size() - 1}) {
    EXPECT_NEAR(run.samples[i].air_density / 515.378818 / ref["airDensity_slug_ft3"][i * 10], 1.0, 2e-3);
    EXPECT_NEAR(run.samples[i].speed_of_sound / kFoot / ref["speedOfSound_ft_s"][i * 10], 1.0, 2e-3);
  }
}

TEST(CheckCase, Atmos02TumblingBrick) {
  FVSS_SHARED_FILE_OR_SKIP(csv_path, "checkcases/Atmos_02_TumblingBrickNoDamping/Atmos_02_sim_05.csv");
  const auto ref = fvss::test::read_reference_csv(csv_path);
  const CaseRun run = run_case("nasa_tumbling_brick.json", "atmos_02_initial.json", Integrator::kRk4);
  double worst_angle = 0, worst_rate = 0;
  for (std::size_t i = 0; i < run.samples.size(); ++i) {
    const std::size_t row = i * 10;
    const Outputs& o = run.samples[i];
    worst_angle = std::max({worst_angle, angle_error_deg(o.euler.yaw * kDeg, ref["eulerAngle_deg_Yaw"][row]),
                            angle_error_deg(o.euler.pitch * kDeg, ref["eulerAngle_deg_Pitch"][row]),
                            angle_error_deg(o.euler.roll * kDeg, ref["eulerAngle_deg_Roll"][row])});
    const Eigen::Vector3d w = o.omega_body_inertial * kDeg;
    worst_rate = std::max({worst_rate, std::abs(w.x() - ref["bodyAngularRateWrtEi_deg_s_Roll"][row]),
                           std::abs(w.y() - ref["bodyAngularRateWrtEi_deg_s_Pitch"][row]),
                           std::abs(w.z() - ref["bodyAngularRateWrtEi_deg_s_Yaw"][row])});
  }
  const Outputs& end = run.samples.back();
  std::printf("Atmos_02 at 30 s: yaw %.6f (ref %.6f) pitch %.6f (ref %.6f) roll %.6f (ref %.6f) deg\n",
              end.euler.yaw * kDeg, ref["eulerAngle_deg_Yaw"].back(), end.euler.pitch * kDeg,
              ref["eulerAngle_deg_Pitch"].back(), end.euler.roll * kDeg, ref["eulerAngle_deg_Roll"].back());
  std::printf("Atmos_02: max |error| over 30 s: Euler angles %.3g deg, body rates %.3g deg/s\n", worst_angle, worst_rate);
  // Four significant digits on the attitude at 30 s: 56.15 deg of roll to 0.005 deg. The
  // references themselves spread by 0.001 deg (sim_01 vs sim_05), so 0.005 deg over the
  // whole run is the target the TM sets for a 4th-order integrator.
  EXPECT_LT(worst_angle, 0.005);
  EXPECT_LT(worst_rate, 0.005);
}

TEST(CheckCase, FirstOrderIntegratorMissesTheBrickByDegrees) {
  FVSS_SHARED_FILE_OR_SKIP(csv_path, "checkcases/Atmos_02_TumblingBrickNoDamping/Atmos_02_sim_05.csv");
  const auto ref = fvss::test::read_reference_csv(csv_path);
  const CaseRun euler = run_case("nasa_tumbling_brick.json", "atmos_02_initial.json", Integrator::kEuler, 20);
  const Outputs& end = euler.samples.back();
  const double roll_error = angle_error_deg(end.euler.roll * kDeg, ref["eulerAngle_deg_Roll"].back());
  std::printf("Atmos_02 with explicit Euler at 20 Hz: roll error at 30 s %.3f deg\n", roll_error);
  // FLIGHT-DATA.md: a first-order rotational integrator misses the reference by degrees (at
  // the 10-20 Hz of many simulators; the error falls only linearly with the step).
  EXPECT_GT(roll_error, 1.0);
}

TEST(CheckCase, Atmos02AgreesWithTheConvergedReferencesToEightDigits) {
  // sim_01 and sim_04 agree with each other to 3e-9 deg of roll at 30 s: both converged
  // solutions of the same equations. A converged RK4 run (ours is: 200 and 1000 Hz give the
  // same angles to 1e-9 deg) must then match them to the printed digits; 1e-6 deg of 56 deg
  // is 8 significant digits and leaves room for their output rounding (12 digits).
  const CaseRun run = run_case("nasa_tumbling_brick.json", "atmos_02_initial.json", Integrator::kRk4);
  const Outputs& end = run.samples.back();
  for (const char* sim : {"01", "04"}) {
    const std::string name = std::string("checkcases/Atmos_02_TumblingBrickNoDamping/Atmos_02_sim_") + sim + ".csv";
    FVSS_SHARED_FILE_OR_SKIP(csv_path, name);
    const auto ref = fvss::test::read_reference_csv(csv_path);
    ASSERT_NEAR(ref["time"].back(), 30.0, 1e-9);
    const double yaw = angle_error_deg(end.euler.yaw * kDeg, ref["eulerAngle_deg_Yaw"].back());
    const double pitch = angle_error_deg(end.euler.pitch * kDeg, ref["eulerAngle_deg_Pitch"].back());
    const double roll = angle_error_deg(end.euler.roll * kDeg, ref["eulerAngle_deg_Roll"].back());
    std::printf("Atmos_02 vs sim_%s at 30 s: yaw %.1e, pitch %.1e, roll %.1e deg\n", sim, yaw, pitch, roll);
    EXPECT_LT(std::max({yaw, pitch, roll}), 1e-6);
  }
}

// Atmos_03, the damped tumbling brick, as NASA defines it: the brick of Atmos_02 with
// brick_aero.dml's damping moments and no aerodynamic force, flown from the DAVE-ML models
// (data/aircraft/nasa_tumbling_brick_damped.json). ../shared holds no Atmos_03 trajectory, so the
// DAVE-ML run is checked against the same brick written by hand in our own parametric terms
// (Clp = Cmq = Cnr = -1 per rad, the file's S, b, c): the reader, compiler and wiring must give the
// same loads to rounding, the forces must be zero throughout, and the tumble must decay.
TEST(CheckCase, Atmos03DampedBrickFromDaveMlMatchesTheSameBrickWrittenByHand) {
  FVSS_SHARED_FILE_OR_SKIP(aero, "checkcases/models/brick_aero.dml");
  const CaseRun dml = run_case("nasa_tumbling_brick_damped.json", "atmos_02_initial.json", Integrator::kRk4);
  Vehicle by_hand = fvss::test::shipped_vehicle("nasa_tumbling_brick.json");
  by_hand.aero.present = true;
  by_hand.aero.reference = {0.22222 * kFoot * kFoot, 0.33333 * kFoot, 0.66667 * kFoot, Eigen::Vector3d::Zero()};
  by_hand.aero.roll.p = by_hand.aero.pitch.q = by_hand.aero.yaw.r = -1.0;
  by_hand.aero.min_airspeed = 0.5 * kFoot;
  const CaseRun hand = run_vehicle(by_hand, "atmos_02_initial.json", Integrator::kRk4);
  ASSERT_EQ(dml.samples.size(), hand.samples.size());
  double worst_rate = 0, worst_force = 0;
  for (std::size_t i = 0; i < dml.samples.size(); ++i) {
    worst_rate = std::max(worst_rate, (dml.samples[i].omega_body_inertial - hand.samples[i].omega_body_inertial).norm());
    worst_force = std::max(worst_force, dml.samples[i].aero_force_body.norm());
  }
  const double start = dml.samples.front().omega_body_inertial.norm(), end = dml.samples.back().omega_body_inertial.norm();
  std::printf("Atmos_03: |omega| %.4f -> %.4f deg/s in 30 s; DAVE-ML vs by hand: max |d omega| %.2g rad/s; max |aero force| %.2g N\n",
              start * kDeg, end * kDeg, worst_rate, worst_force);
  EXPECT_EQ(worst_force, 0.0);
  EXPECT_LT(worst_rate, 1e-10);  // rounding only: the two compute the same products in another order
  EXPECT_LT(end, 0.9 * start);   // it damps (Atmos_02, undamped, keeps its rate magnitude within 1e-6)
}
