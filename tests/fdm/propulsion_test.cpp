// The LE-500-class engine and its propeller (data/aircraft/kitty_hawk_500.json): rated power at
// sea level, Gagg-Ferrar's fall with density altitude, thrust and torque from the CT(J) and
// CP(J) tables, an engine speed that rises with throttle and airspeed, a dead engine that
// stops on the ground and windmills in flight.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "runtime/fdm/atmosphere.h"
#include "runtime/fdm/propulsion.h"
#include "tests/fdm/fdm_test_support.h"

using namespace fvss::fdm;

namespace {

Powerplant shipped_powerplant() {
  const Vehicle v = fvss::test::shipped_vehicle("kitty_hawk_500.json");
  EXPECT_TRUE(v.powerplant.has_value());
  return v.powerplant.value_or(Powerplant{});
}

PropulsionOutput run(const Powerplant& p, double throttle, double speed, double density, double airspeed = 0,
                     bool ignition = true) {
  PropellerCursors cursors;
  return propulsion(p, PropulsionInput{throttle, ignition, speed, density, airspeed}, cursors);
}

}  // namespace

TEST(Propulsion, RatedPowerAtSeaLevelFallingWithDensityAltitude) {
  const Powerplant p = shipped_powerplant();
  const double rated = p.engine.rated_speed;
  // Full throttle, rated speed, sea level: the rated shaft power (the indicated torque carries
  // the friction on top, so the net is the rating). Exact up to rounding.
  EXPECT_NEAR(run(p, 1, rated, 1.225).engine_power / p.engine.max_power, 1.0, 1e-12);
  // Up high the indicated part follows Gagg-Ferrar (sigma - 0.117) / 0.883 and friction stays.
  for (const double altitude : {1000.0, 3000.0, 6000.0}) {
    const double sigma = standard_atmosphere(altitude).density_kg_m3 / 1.225;
    const double f = p.engine.friction_fraction;
    const double expected = (1 + f) * (sigma - 0.117) / 0.883 - f;
    const double power = run(p, 1, rated, sigma * 1.225).engine_power / p.engine.max_power;
    EXPECT_NEAR(power, expected, 1e-12) << altitude;
    EXPECT_LT(power, sigma);  // a normally aspirated engine loses power faster than density
  }
  EXPECT_NEAR(gagg_ferrar(1.0), 1.0, 1e-15);
  EXPECT_EQ(gagg_ferrar(0.1), 0.0);  // never negative
}

TEST(Propulsion, ThrustAndTorqueFollowTheAdvanceRatioTables) {
  const Powerplant p = shipped_powerplant();
  const double d = p.propeller.diameter, rho = 1.0;
  const double n = 2400.0 / 60, omega = 2 * std::numbers::pi * n;
  for (const double j : {0.0, 0.4, 0.8, 1.2}) {  // table points: no interpolation error
    const PropulsionOutput o = run(p, 0.8, omega, rho, j * n * d);
    EXPECT_NEAR(o.advance_ratio, j, 1e-12);
    PropellerCursors c;
    EXPECT_NEAR(o.thrust, p.propeller.thrust_coefficient(j, c.thrust) * rho * n * n * std::pow(d, 4), 1e-9);
    EXPECT_NEAR(o.propeller_torque * omega, p.propeller.power_coefficient(j, c.power) * rho * n * n * n * std::pow(d, 5),
                1e-6);
  }
  // Static thrust of the shipped propeller at full throttle on the equilibrium speed: a 250 hp
  // fixed-pitch installation gives some 3-4 kN (0.3-0.4 of the weight of a 1000 kg aircraft).
  const double static_speed = equilibrium_engine_speed(p, 1.0, true, 1.225, 0.0);
  const double thrust = run(p, 1.0, static_speed, 1.225).thrust;
  std::printf("static: %.0f rpm, thrust %.0f N\n", static_speed * 60 / (2 * std::numbers::pi), thrust);
  EXPECT_GT(thrust, 2500);
  EXPECT_LT(thrust, 4500);
}

TEST(Propulsion, EngineSpeedRisesWithThrottleAndAirspeed) {
  const Powerplant p = shipped_powerplant();
  double previous = 0;
  for (const double throttle : {0.0, 0.25, 0.5, 0.75, 1.0}) {
    const double speed = equilibrium_engine_speed(p, throttle, true, 1.0, 50.0);
    EXPECT_GT(speed, previous) << throttle;
    // At the equilibrium the engine's torque and the propeller's balance (bisection: 1e-12).
    EXPECT_NEAR(run(p, throttle, speed, 1.0, 50.0).engine_acceleration, 0.0, 1e-6);
    previous = speed;
  }
  // A faster airstream unloads a fixed-pitch propeller (CP falls with J): the RPM rises.
  EXPECT_GT(equilibrium_engine_speed(p, 0.7, true, 1.0, 70.0), equilibrium_engine_speed(p, 0.7, true, 1.0, 30.0));
}

TEST(Propulsion, DeadEngineStopsOnTheGroundAndWindmillsInFlight) {
  // On the ground at idle, ignition off: the engine stops within seconds.
  SimulationOptions ground;
  ground.terrain = [](double, double) -> std::optional<double> { return 0.0; };
  auto sim = fvss::test::make_simulation(fvss::test::shipped_vehicle("kitty_hawk_500.json"), ground);
  InitialCondition ic;
  ic.on_ground = true;
  ic.controls.brake_left = ic.controls.brake_right = 1;
  ASSERT_TRUE(sim->reset(ic).ok());
  const double idle_rpm = sim->outputs().engine_rpm;
  Controls c = sim->controls();
  c.ignition = false;
  ASSERT_TRUE(sim->set_controls(c).ok());
  double stopped_after = -1;
  for (int i = 0; i < 120 * 30 && stopped_after < 0; ++i) {
    sim->step();
    if (sim->outputs().engine_rpm < 1) stopped_after = sim->time();
  }
  std::printf("idle %.0f rpm; ignition off: below 1 rpm after %.2f s\n", idle_rpm, stopped_after);
  EXPECT_GT(idle_rpm, 400);
  // The propeller's drag and the engine's friction bring it down, compression stops it: a few
  // seconds from idle (measured 5.8 s), where without the compression drag it turned for minutes.
  EXPECT_GT(stopped_after, 0.2);
  EXPECT_LT(stopped_after, 10);

  // In flight at 250 km/h the airstream keeps a dead engine turning, at a negative thrust.
  auto flying = fvss::test::make_simulation(fvss::test::shipped_vehicle("kitty_hawk_500.json"));
  ASSERT_TRUE(flying->reset(fvss::test::paper_condition()).ok());
  c = flying->controls();
  c.ignition = false;
  ASSERT_TRUE(flying->set_controls(c).ok());
  for (int i = 0; i < 120 * 20; ++i) flying->step();
  const Outputs& o = flying->outputs();
  std::printf("windmilling at %.1f m/s: %.0f rpm, thrust %.0f N\n", o.airspeed, o.engine_rpm, o.thrust);
  EXPECT_GT(o.engine_rpm, 300);
  EXPECT_LT(o.thrust, 0);
  EXPECT_FALSE(o.crashed);
}
