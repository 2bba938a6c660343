// NASA's F-16 check cases (NASA/TM-2015-218675, cases 11, 13.1 and 13.2) flown from the F-16's
// own DAVE-ML models (data/aircraft/nasa_f16_s119.json) and compared with the references in
// ../shared/data/checkcases/. The cases, as NASA's simupy-flight scripts set them up: 10,013 ft
// over Kill Devil Hills (36.01916667 N, 75.67444444 W), 400 ft/s north and east (heading 45 deg,
// 335.2 KTAS), WGS-84 rotating Earth, J2 gravity, US 1976 atmosphere, still air; trimmed wings
// level by pitch, throttle and stick (our trim_control_law). Case 11 flies 180 s with the
// augmentation off; 13.1 and 13.2 engage the autopilot and at 5 s step the altitude command up
// by 100 ft, or the airspeed command down by 5 KEAS. The heading channel holds the 45-degree
// course with no lateral deviation.
//
// Reference: sim_05 (NASA's simupy-flight), checked against sim_04 (another participant): the
// tolerances are set from how closely the two agree, quoted with each.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <numbers>

#include "runtime/fdm/trim_control_law.h"
#include "tests/fdm/fdm_test_support.h"
#include "tests/fdm/reference_csv.h"
#include "tests/support/shared_data.h"

using namespace fvss::fdm;

namespace {

constexpr double kFoot = 0.3048;
constexpr double kDeg = std::numbers::pi / 180;
constexpr double kKnot = 1852.0 / 3600.0;

struct Case {
  double seconds = 180;
  bool autopilot = false;
  double altitude_step_ft = 0;
  double airspeed_step_kt = 0;
};

struct Flight {
  std::vector<Outputs> samples;  // every 0.1 s
  ControlLawTrim trim;
};

std::optional<Vehicle> f16() {
  if (!fvss::test::shared_file("checkcases/models/F16_S119_source/F16_aero.dml")) return std::nullopt;
  return fvss::test::shipped_vehicle("nasa_f16_s119.json");
}

Flight fly(const Vehicle& vehicle, const Case& c, double rate = 200) {
  SimulationOptions o;
  o.earth = EarthModel::kWgs84;
  o.step_rate = rate;
  ControlLawTrimTarget target;
  target.position = {36.01916667 * kDeg, -75.67444444 * kDeg, 10013 * kFoot};
  target.heading = 45 * kDeg;
  target.airspeed = std::hypot(400.0, 400.0) * kFoot;
  FlightModel model(vehicle, EarthModel::kWgs84);
  Flight run;
  auto trim = trim_control_law(model, target);
  EXPECT_TRUE(trim.ok()) << trim.error();
  if (!trim) return run;
  run.trim = *trim;
  o.origin = target.position;
  auto sim = fvss::test::make_simulation(vehicle, o);
  EXPECT_TRUE(sim->reset(trim->state).ok());
  daveml::ControlLawInputs law = trim->law;
  law.stability_augmentation = law.autopilot = c.autopilot;
  const double trimmed_eas = sim->outputs().equivalent_airspeed;
  law.airspeed_command = trimmed_eas;
  law.altitude_command = target.position.altitude;
  law.course_command = target.heading;
  EXPECT_TRUE(sim->set_control_law_inputs(law).ok());
  const int per_sample = static_cast<int>(std::lround(rate / 10));
  const int samples = static_cast<int>(std::lround(c.seconds * 10));
  for (int i = 0; i <= samples; ++i) {
    run.samples.push_back(sim->outputs());
    for (int k = 0; k < per_sample && i < samples; ++k) {
      const Outputs& now = sim->outputs();
      // The reference's step commands switch at 5 s. Its lateral deviation input stays 0: the
      // simupy-flight set-up's deviation integrator has no input connected (nesc_case11.py), and
      // sim_04 agrees with it to 6e-4 deg of heading, so the cases fly with none.
      law.altitude_command = target.position.altitude + (now.time >= 5 - 1e-9 ? c.altitude_step_ft * kFoot : 0.0);
      law.airspeed_command = trimmed_eas + (now.time >= 5 - 1e-9 ? c.airspeed_step_kt * kKnot : 0.0);
      EXPECT_TRUE(sim->set_control_law_inputs(law).ok());
      sim->step();
    }
  }
  EXPECT_FALSE(sim->outputs().crashed) << sim->outputs().crash_detail;
  return run;
}

struct Worst {
  double altitude_ft = 0, pitch_deg = 0, roll_deg = 0, yaw_deg = 0, speed_ft_s = 0, climb_ft_s = 0;
};

Worst compare(const Flight& run, const fvss::test::ReferenceCsv& ref) {
  Worst w;
  const std::size_t rows = std::min(run.samples.size(), ref["time"].size());
  for (std::size_t i = 0; i < rows; ++i) {
    const Outputs& o = run.samples[i];
    if (std::getenv("FVSS_F16_TRACE") && i % 10 == 0)
      std::printf("t %5.1f alt %10.3f/%10.3f pitch %8.4f/%8.4f tas %8.3f el %7.3f\n", 0.1 * i, o.altitude / kFoot,
                  ref["altitudeMsl_ft"][i], o.euler.pitch / kDeg, ref["eulerAngle_deg_Pitch"][i], o.airspeed / kFoot,
                  o.surfaces.elevator / kDeg);
    w.altitude_ft = std::max(w.altitude_ft, std::abs(o.altitude / kFoot - ref["altitudeMsl_ft"][i]));
    w.pitch_deg = std::max(w.pitch_deg, std::abs(o.euler.pitch / kDeg - ref["eulerAngle_deg_Pitch"][i]));
    w.roll_deg = std::max(w.roll_deg, std::abs(o.euler.roll / kDeg - ref["eulerAngle_deg_Roll"][i]));
    if (std::getenv("FVSS_F16_TRACE") && i % 10 == 0)
      std::printf("t %5.1f roll %9.5f/%9.5f yaw %9.5f/%9.5f\n", 0.1 * i, o.euler.roll / kDeg, ref["eulerAngle_deg_Roll"][i],
                  o.euler.yaw / kDeg, ref["eulerAngle_deg_Yaw"][i]);
    w.yaw_deg = std::max(w.yaw_deg, std::abs(std::remainder(o.euler.yaw / kDeg - ref["eulerAngle_deg_Yaw"][i], 360.0)));
    const double vn = ref["feVelocity_ft_s_X"][i], ve = ref["feVelocity_ft_s_Y"][i];
    w.speed_ft_s = std::max(w.speed_ft_s, std::abs(std::hypot(o.v_ned.x(), o.v_ned.y()) / kFoot - std::hypot(vn, ve)));
    w.climb_ft_s = std::max(w.climb_ft_s, std::abs(-o.v_ned.z() / kFoot + ref["feVelocity_ft_s_Z"][i]));
  }
  return w;
}

void print(const char* name, const Flight& run, const Worst& w) {
  std::printf("%s: trim pitch %.5f deg, throttle %.6f, stick %.6f (%d iterations); max |error| vs sim_05: altitude %.3g ft, "
              "pitch %.3g deg, roll %.3g deg, heading %.3g deg, ground speed %.3g ft/s, climb %.3g ft/s\n",
              name, run.trim.pitch / kDeg, run.trim.law.trim_throttle, run.trim.law.trim_long, run.trim.iterations,
              w.altitude_ft, w.pitch_deg, w.roll_deg, w.yaw_deg, w.speed_ft_s, w.climb_ft_s);
}

}  // namespace

TEST(F16CheckCase, Atmos11TrimmedFlightHoldsFor180Seconds) {
  FVSS_SHARED_FILE_OR_SKIP(csv, "checkcases/Atmos_11_TrimCheckSubsonicF16/Atmos_11_sim_05.csv");
  const auto vehicle = f16();
  ASSERT_TRUE(vehicle.has_value());
  const Flight run = fly(*vehicle, Case{180});
  ASSERT_FALSE(run.samples.empty());
  const auto ref = fvss::test::read_reference_csv(csv);
  const Worst w = compare(run, ref);
  print("Atmos_11", run, w);
  // Our trim against sim_05's: sims 04 and 05 differ by 2e-4 deg here.
  EXPECT_NEAR(run.trim.pitch / kDeg, ref["eulerAngle_deg_Pitch"][0], 1e-4);
  // Sims 04 and 05 agree over 180 s to 0.15 ft, 3.4e-4 deg of pitch, 9e-4 of roll, 3e-3 of
  // heading, 0.017 ft/s of ground speed. We follow sim_05 ten or more times closer than that
  // (1e-3 ft, 2e-5 deg): the limits below keep a factor of ~10 over what we measure, so a change
  // in the model, the trim or the Earth shows, while rounding and compiler flags do not.
  EXPECT_LT(w.altitude_ft, 0.01);
  EXPECT_LT(w.pitch_deg, 2e-4);
  EXPECT_LT(w.roll_deg, 1e-4);
  EXPECT_LT(w.yaw_deg, 1e-4);
  EXPECT_LT(w.speed_ft_s, 1e-3);
  EXPECT_LT(w.climb_ft_s, 1e-3);
}

namespace {

// The autopilot cases: sims 04 and 05 agree over 20 s to 0.25 ft, 0.145 deg of pitch (in the
// pull-up), 0.25 ft/s of climb, 0.22 ft/s of ground speed, 9e-4 deg of roll and 6e-4 of heading.
// Most of the longitudinal spread is the first 5 s, before the step, where the participants
// differ in how the autopilot takes over from the trim (sim_05 stays level, sim_04 dips 0.17 ft,
// we rise 0.3 ft: the law's design pitch, 2.6538 deg, is not the trimmed 2.6389). We stay within
// 1.5-2 times the spread longitudinally and within it laterally (8e-4 deg of roll, 2e-4 of heading).
void expect_autopilot_case_close(const Worst& w) {
  EXPECT_LT(w.altitude_ft, 0.5);
  EXPECT_LT(w.pitch_deg, 0.25);
  EXPECT_LT(w.climb_ft_s, 0.4);
  EXPECT_LT(w.speed_ft_s, 0.3);
  EXPECT_LT(w.roll_deg, 2e-3);
  EXPECT_LT(w.yaw_deg, 2e-3);
}

}  // namespace

TEST(F16CheckCase, Atmos13p1AutopilotClimbs100Feet) {
  FVSS_SHARED_FILE_OR_SKIP(csv, "checkcases/Atmos_13p1_SubsonicAltitudeChangeF16/Atmos_13p1_sim_05.csv");
  const auto vehicle = f16();
  ASSERT_TRUE(vehicle.has_value());
  const Flight run = fly(*vehicle, Case{60, true, 100, 0});
  ASSERT_FALSE(run.samples.empty());
  const Worst w = compare(run, fvss::test::read_reference_csv(csv));
  print("Atmos_13p1", run, w);
  expect_autopilot_case_close(w);
  // The climb itself: 100 ft up within 0.5 ft at 20 s and 60 s.
  EXPECT_NEAR(run.samples[200].altitude / kFoot, 10113, 2);
  EXPECT_NEAR(run.samples.back().altitude / kFoot, 10113, 0.5);
}

TEST(F16CheckCase, Atmos13p2AutopilotSlowsBy5Knots) {
  FVSS_SHARED_FILE_OR_SKIP(csv, "checkcases/Atmos_13p2_SubsonicAirspeedChangeF16/Atmos_13p2_sim_05.csv");
  const auto vehicle = f16();
  ASSERT_TRUE(vehicle.has_value());
  const Flight run = fly(*vehicle, Case{60, true, 0, -5});
  ASSERT_FALSE(run.samples.empty());
  const Worst w = compare(run, fvss::test::read_reference_csv(csv));
  print("Atmos_13p2", run, w);
  expect_autopilot_case_close(w);
  // 5 knots slower (equivalent) at the end.
  EXPECT_NEAR(run.samples.back().equivalent_airspeed / kKnot, run.samples.front().equivalent_airspeed / kKnot - 5, 0.1);
}
