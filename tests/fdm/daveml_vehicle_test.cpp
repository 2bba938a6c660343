// DAVE-ML vehicles in the Simulation as the viewer and `fvss-fly fdm` use it: a trimmed start
// through the control law's trimmed positions, level flight held by its stability augmentation,
// our autopilot's route flown through the law's own autopilot, and vehicle files whose models
// cannot be wired refused with the model, variable and line named.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <numbers>

#include "runtime/fdm_io/vehicle_file.h"
#include "tests/fdm/fdm_test_support.h"
#include "tests/support/shared_data.h"

using namespace fvss::fdm;

namespace {

constexpr double kDeg = std::numbers::pi / 180;

std::unique_ptr<Simulation> trimmed_f16(double altitude, double speed_km_h, double heading_deg = 45) {
  auto sim = fvss::test::make_simulation(fvss::test::shipped_vehicle("nasa_f16_s119.json"));
  if (!sim) return nullptr;
  InitialCondition ic;
  ic.altitude = altitude;
  ic.airspeed = speed_km_h / 3.6;
  ic.heading = heading_deg * kDeg;
  ic.trim = TrimMode::kLevel;
  const auto reset = sim->reset(ic);
  EXPECT_TRUE(reset.ok()) << reset.error();
  return reset.ok() ? std::move(sim) : nullptr;
}

}  // namespace

TEST(DaveMlVehicle, ATrimmedF16HoldsLevelFlightOnItsStabilityAugmentation) {
  FVSS_SHARED_FILE_OR_SKIP(aero, "checkcases/models/F16_S119_source/F16_aero.dml");
  auto sim = trimmed_f16(2000, 500);
  ASSERT_TRUE(sim);
  ASSERT_TRUE(sim->control_law_trim().has_value());
  EXPECT_TRUE(sim->control_law_inputs().stability_augmentation);
  const double start_altitude = sim->outputs().altitude, start_speed = sim->outputs().airspeed;
  // What the viewer shows as the throttle is the law's power lever, not the centred pilot lever:
  // 43 knots below its design speed the augmentation's speed loop asks for all of it.
  EXPECT_EQ(sim->outputs().controls.throttle, 1.0);
  sim->advance(60);
  const Outputs& o = sim->outputs();
  ASSERT_FALSE(o.crashed) << o.crash_detail;
  std::printf("F-16 trimmed at 2000 m, 500 km/h: after 60 s altitude %+.2f m, airspeed %+.3f m/s, roll %.3f deg\n",
              o.altitude - start_altitude, o.airspeed - start_speed, o.euler.roll / kDeg);
  EXPECT_NEAR(o.altitude, start_altitude, 5.0);
  EXPECT_NEAR(o.euler.roll, 0.0, 0.5 * kDeg);
  // The augmentation regulates about the law's design point, 287.8 KEAS (F16_README: "optimized
  // for flight at 10,000 ft and 287 KEAS"), so from 245 KEAS it speeds up towards it.
  constexpr double kDesignEas = 287.8 * 1852 / 3600;
  EXPECT_GT(o.airspeed, start_speed);
  EXPECT_LT(o.equivalent_airspeed, kDesignEas);
}

// The pilot's stick and pedals reach the law (F16_control.dml adds them to its trimmed
// positions, then its mixer: elevator -25 deg per unit of aft stick, aileron -21.5 deg per unit
// right, rudder -30 deg per unit right pedal): in the first step the surfaces move in the
// pilot's sense (by part of the mixer's gain: the pilot's controls reach the law through their
// actuators' rates). Then the law's stability augmentation, an LQR regulator about its design
// point (10,000 ft, 287.8 KEAS, pitch 2.654 deg, wings level), answers the motion the
// surfaces start and cancels a held stick within a few tenths of a second: with it on, the
// F-16 holds its design attitude rather than flying the stick. At the design point (620 km/h
// true at 10,000 ft): far from it the regulator's speed loop saturates the longitudinal
// command at its limit and the stick adds nothing at all.
TEST(DaveMlVehicle, ThePilotsStickAndPedalsReachTheF16sControlLaw) {
  FVSS_SHARED_FILE_OR_SKIP(aero, "checkcases/models/F16_S119_source/F16_aero.dml");
  auto sim = trimmed_f16(3048, 620, 20);
  ASSERT_TRUE(sim);
  sim->advance(0.1);
  const SurfaceDeflections before = sim->outputs().surfaces;
  Controls c = sim->controls();
  c.elevator = c.aileron = c.rudder = 0.2;
  ASSERT_TRUE(sim->set_controls(c).ok());
  sim->advance(1.0 / 120);
  const SurfaceDeflections first = sim->outputs().surfaces;
  EXPECT_LT(first.elevator - before.elevator, -1.5 * kDeg) << "aft stick: trailing edge up";
  EXPECT_LT(first.aileron - before.aileron, -1.5 * kDeg) << "right stick: right aileron up";
  EXPECT_LT(first.rudder - before.rudder, -1.5 * kDeg) << "right pedal: trailing edge right";
  const double pitch = sim->outputs().euler.pitch;
  sim->advance(1.0);
  EXPECT_NEAR(sim->outputs().euler.pitch, pitch, 1.0 * kDeg) << "the regulator holds the attitude against the stick";
  EXPECT_NEAR(sim->outputs().surfaces.elevator, before.elevator, 1.0 * kDeg);
}

// The throttle is a lever: F16_control.dml adds its pilot throttle (limited to 0..1) to the
// trimmed throttle, yet the pilot's lever must reach idle and full both ways from the trim. With
// the augmentation off (its LQR adds its own throttle), the power lever is where the pilot's is.
TEST(DaveMlVehicle, TheF16sThrottleLeverReachesIdleAndFullFromTheTrim) {
  FVSS_SHARED_FILE_OR_SKIP(aero, "checkcases/models/F16_S119_source/F16_aero.dml");
  auto sim = trimmed_f16(3048, 620, 20);
  ASSERT_TRUE(sim);
  const double trim = sim->control_law_inputs().trim_throttle;
  ASSERT_GT(trim, 0.05);
  EXPECT_DOUBLE_EQ(sim->controls().throttle, trim) << "the lever starts at the trimmed throttle";
  daveml::ControlLawInputs law = sim->control_law_inputs();
  law.stability_augmentation = false;
  ASSERT_TRUE(sim->set_control_law_inputs(law).ok());
  sim->advance(1.0 / 120);
  EXPECT_NEAR(sim->outputs().controls.throttle, trim, 1e-9) << "at the trim, the trim";
  const double trimmed_thrust = sim->outputs().thrust;
  double last_thrust = -1e12;  // idle thrust is negative at this speed (F16_prop.dml: ram drag)
  for (const double lever : {0.0, 0.5 * trim, 0.6, 1.0}) {
    Controls c = sim->controls();
    c.throttle = lever;
    ASSERT_TRUE(sim->set_controls(c).ok());
    sim->advance(1.0 / 120);
    EXPECT_NEAR(sim->outputs().controls.throttle, lever, 1e-9) << "the power lever follows the pilot's";
    if (lever == 0.0) {
      EXPECT_LT(sim->outputs().thrust, trimmed_thrust) << "idle: less thrust than in the trim";
    }
    EXPECT_GT(sim->outputs().thrust, last_thrust) << "more lever, more thrust";
    last_thrust = sim->outputs().thrust;
  }
  EXPECT_DOUBLE_EQ(sim->control_law_inputs().trim_throttle, trim) << "the law's own trim is kept for the autopilot";
}

TEST(DaveMlVehicle, OurAutopilotFliesARouteThroughTheF16sOwnControlLaw) {
  FVSS_SHARED_FILE_OR_SKIP(aero, "checkcases/models/F16_S119_source/F16_aero.dml");
  auto sim = trimmed_f16(2000, 500, 0);
  ASSERT_TRUE(sim);
  // North 12 km, then east 12 km climbing 300 m: a 90-degree turn at the law's 30-degree bank.
  sim->autopilot().follow_route({{12000, 0, 2000, 500 / 3.6}, {12000, 12000, 2300, 0}});
  double highest_roll = 0;
  for (int i = 0; i < 400 && !sim->autopilot().status().route_complete; ++i) {
    sim->advance(0.5);
    ASSERT_FALSE(sim->outputs().crashed) << sim->outputs().crash_detail;
    highest_roll = std::max(highest_roll, std::abs(sim->outputs().euler.roll));
  }
  const Outputs& o = sim->outputs();
  std::printf("F-16 route: complete at %.0f s, altitude %.1f m, course %.1f deg, highest bank %.1f deg\n", o.time,
              o.altitude, o.course / kDeg, highest_roll / kDeg);
  EXPECT_TRUE(sim->autopilot().status().route_complete);
  EXPECT_TRUE(sim->control_law_inputs().autopilot);
  EXPECT_NEAR(o.altitude, 2300, 40);
  EXPECT_NEAR(std::remainder(o.course / kDeg - 90, 360), 0, 10);
  EXPECT_LT(highest_roll, 31 * kDeg);  // F16_control.dml limits its bank command to 30 degrees
  sim->autopilot().disengage();
  sim->step();
  EXPECT_FALSE(sim->control_law_inputs().autopilot);
}

namespace {

std::string write_model(const std::filesystem::path& dir, const std::string& name, const std::string& body) {
  std::ofstream(dir / name) << R"(<?xml version="1.0"?><DAVEfunc xmlns="http://daveml.org/2010/DAVEML"><fileHeader name="t"/>
)" << body << "</DAVEfunc>\n";
  return name;
}

std::string vehicle_error(const std::filesystem::path& dir, const std::string& daveml) {
  const std::string json = R"({"format": "fvss-vehicle-1", "name": "t",
    "mass": {"mass_kg": 1000, "inertia_kg_m2": {"xx": 1000, "yy": 2000, "zz": 2500}},
    "daveml": )" + daveml + "}";
  auto v = fvss::fdm_io::parse_vehicle(json, "t.json", dir);
  return v.ok() ? "(accepted)" : v.error();
}

}  // namespace

TEST(DaveMlVehicle, ModelsThatCannotBeWiredAreRefusedNamingTheModelAndVariable) {
  const auto dir = fvss::test::scratch_dir("daveml_vehicle");
  const std::string reference = R"(<variableDef name="referenceWingArea" varID="S" units="ft2" initialValue="300"><isOutput/></variableDef>
<variableDef name="referenceWingSpan" varID="b" units="ft" initialValue="30"><isOutput/></variableDef>
<variableDef name="referenceWingChord" varID="c" units="ft" initialValue="11"><isOutput/></variableDef>
)";
  write_model(dir, "good.dml", reference + R"(<variableDef name="angleOfAttack" varID="a" units="deg"><isInput/></variableDef>
<variableDef name="aeroBodyForceCoefficient_Z" varID="cz" units="nd"><calculation><math><apply><times/><ci>a</ci><cn>-0.1</cn></apply></math></calculation><isOutput/></variableDef>)");
  EXPECT_EQ(vehicle_error(dir, R"({"aerodynamics": "good.dml"})"), "(accepted)");
  EXPECT_NE(vehicle_error(dir, R"({"aerodynamics": "missing.dml"})").find("daveml.aerodynamics"), std::string::npos);
  write_model(dir, "unfed.dml", reference + R"(<variableDef name="tailHookAngle" varID="h" units="deg"><isInput/></variableDef>
<variableDef name="aeroBodyForceCoefficient_Z" varID="cz" units="nd"><calculation><math><ci>h</ci></math></calculation><isOutput/></variableDef>)");
  EXPECT_NE(vehicle_error(dir, R"({"aerodynamics": "unfed.dml"})").find("unfed.dml: 'tailHookAngle' (line 5): input is fed by nothing"),
            std::string::npos);
  // A constant of the vehicle file feeds it.
  EXPECT_EQ(vehicle_error(dir, R"({"aerodynamics": "unfed.dml", "inputs": {"tailHookAngle": 2}})"), "(accepted)");
  write_model(dir, "extra.dml", reference + R"(<variableDef name="angleOfAttack" varID="a" units="deg"><isInput/></variableDef>
<variableDef name="buffetLevel" varID="z" units="nd"><calculation><math><ci>a</ci></math></calculation><isOutput/></variableDef>)");
  EXPECT_NE(vehicle_error(dir, R"({"aerodynamics": "extra.dml"})").find("'buffetLevel' (line 6): the aerodynamics model's output is not connected"),
            std::string::npos);
  EXPECT_EQ(vehicle_error(dir, R"({"aerodynamics": "extra.dml", "unused_outputs": ["buffetLevel"]})"), "(accepted)");
  write_model(dir, "units.dml", reference + R"(<variableDef name="angleOfAttack" varID="a" units="ft"><isInput/></variableDef>
<variableDef name="aeroBodyForceCoefficient_Z" varID="cz" units="nd"><calculation><math><ci>a</ci></math></calculation><isOutput/></variableDef>)");
  EXPECT_NE(vehicle_error(dir, R"({"aerodynamics": "units.dml"})").find("units 'ft' cannot take the flight model's angleOfAttack (rad)"),
            std::string::npos);
  EXPECT_NE(vehicle_error(dir, R"({})").find("names no model"), std::string::npos);
}
