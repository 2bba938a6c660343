// Steps per second of the flight model, one core (`make bench`). The headline case is the
// Kitty Hawk 500 with RK4 and everything on: engine and propeller, gear down and tested
// against the terrain callback every step, steady wind and light Dryden turbulence. The
// counters give steps/s and the real-time factor at 120 Hz; Google Benchmark's repetitions
// give the median. Others: the autopilot flying a route, a take-off roll (all three wheels in
// contact), NASA's sphere on the rotating WGS-84 Earth, NASA's F-16 from its DAVE-ML models
// (control law, aerodynamics and engine evaluated at every RK4 stage) on either Earth, and the
// damped brick from DAVE-ML against the same brick written by hand (the interpretation's cost).
#include <benchmark/benchmark.h>

#include <cstdio>
#include <filesystem>
#include <numbers>
#include <memory>
#include <string>

#include "runtime/fdm/simulation.h"
#include "runtime/fdm/trim_control_law.h"
#include "runtime/fdm_io/vehicle_file.h"

using namespace fvss::fdm;

namespace {

Vehicle vehicle(const std::string& name) {
  auto v = fvss::fdm_io::load_vehicle_file(std::string(FVSS_SOURCE_DIR) + "/data/aircraft/" + name);
  if (!v) {
    std::fprintf(stderr, "%s\n", v.error().c_str());
    std::abort();
  }
  return *v;
}

SimulationOptions everything_on() {
  SimulationOptions o;
  o.turbulence.enabled = true;
  o.turbulence.severity = TurbulenceSeverity::kLight;
  o.wind_ned = {-5.0, 2.0, 0.0};
  o.terrain = [](double north, double east) -> std::optional<double> { return 50.0 + 1e-3 * north - 2e-3 * east; };
  return o;
}

std::unique_ptr<Simulation> make(const Vehicle& v, const SimulationOptions& o) { return Simulation::create(v, o).value(); }

// Steps the simulation, going back to `start` every `restore_steps` (default: 2 simulated
// minutes, before the spiral mode in turbulence can take it down) so a long run stays in
// flight (a crashed vehicle would step for free). The restore is one copy of ~2 kB.
void run(benchmark::State& state, Simulation& sim, const Snapshot& start, long restore_steps = 120 * 120) {
  long count = 0;
  for (auto _ : state) {
    sim.step();
    if (++count % restore_steps == 0) sim.restore(start);
  }
  if (sim.outputs().crashed) state.SkipWithError(("crashed: " + sim.outputs().crash_detail).c_str());
  state.counters["steps_per_s"] = benchmark::Counter(static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
  state.counters["realtime_x_at_120Hz"] =
      benchmark::Counter(static_cast<double>(state.iterations()) / 120.0, benchmark::Counter::kIsRate);
}

void BM_KittyHawk500_Rk4_EverythingOn(benchmark::State& state) {
  const Vehicle v = vehicle("kitty_hawk_500.json");
  auto sim = make(v, everything_on());
  InitialCondition ic;
  ic.altitude = 1500;
  ic.airspeed = 55;
  ic.trim = TrimMode::kLevel;
  ic.controls.gear_down = true;
  if (auto s = sim->reset(ic); !s) return state.SkipWithError(s.error().c_str());
  run(state, *sim, sim->save());
}
BENCHMARK(BM_KittyHawk500_Rk4_EverythingOn);

void BM_KittyHawk500_Rk4_AutopilotRoute(benchmark::State& state) {
  const Vehicle v = vehicle("kitty_hawk_500.json");
  auto sim = make(v, everything_on());
  InitialCondition ic;
  ic.altitude = 3000;
  ic.airspeed = 250 / 3.6;
  ic.trim = TrimMode::kLevel;
  ic.controls.gear_down = false;
  if (auto s = sim->reset(ic); !s) return state.SkipWithError(s.error().c_str());
  sim->autopilot().follow_route({{8000, 0, 3000, 69}, {8000, 8000, 3200, 69}, {0, 8000, 3000, 69}, {0, 0, 3000, 69}});
  run(state, *sim, sim->save());
}
BENCHMARK(BM_KittyHawk500_Rk4_AutopilotRoute);

void BM_KittyHawk500_Rk4_TakeOffRoll(benchmark::State& state) {
  const Vehicle v = vehicle("kitty_hawk_500.json");
  SimulationOptions o = everything_on();
  o.terrain = [](double, double) -> std::optional<double> { return 50.0; };
  auto sim = make(v, o);
  InitialCondition ic;
  ic.on_ground = true;
  ic.controls.throttle = 0.3;
  if (auto s = sim->reset(ic); !s) return state.SkipWithError(s.error().c_str());
  // Roll for 5 s, then benchmark the roll from there (restored every 10 simulated s).
  for (int i = 0; i < 600; ++i) sim->step();
  run(state, *sim, sim->save(), 1200);
}
BENCHMARK(BM_KittyHawk500_Rk4_TakeOffRoll);

void BM_NasaSphere_Rk4_Wgs84(benchmark::State& state) {
  SimulationOptions o;
  o.earth = EarthModel::kWgs84;
  auto sim = make(vehicle("nasa_dragless_sphere.json"), o);
  InitialState s;
  s.position.altitude = 9144;
  if (auto r = sim->reset(s); !r) return state.SkipWithError(r.error().c_str());
  run(state, *sim, sim->save(), 120 * 30);  // 30 s of fall, as in Atmos_01
}
BENCHMARK(BM_NasaSphere_Rk4_Wgs84);

// The F-16 flown from its DAVE-ML models (aero, engine, mass, control law; ../shared), trimmed at
// 10,013 ft and 335 KTAS on the rotating Earth with the stability augmentation and autopilot on:
// four evaluations of the control law, aerodynamics and engine plans per RK4 step.
void BM_F16_DaveMl_Rk4_Wgs84_Autopilot(benchmark::State& state) {
  const std::string models = std::string(FVSS_SHARED_DATA_DIR) + "/checkcases/models/F16_S119_source/F16_aero.dml";
  if (!std::filesystem::exists(models)) return state.SkipWithError("../shared/data/checkcases is absent");
  const Vehicle v = vehicle("nasa_f16_s119.json");
  SimulationOptions o;
  o.earth = EarthModel::kWgs84;
  o.step_rate = 120;
  ControlLawTrimTarget target;
  target.position = {36.01916667 * std::numbers::pi / 180, -75.67444444 * std::numbers::pi / 180, 10013 * 0.3048};
  target.heading = std::numbers::pi / 4;
  target.airspeed = 172.4;
  FlightModel model(v, EarthModel::kWgs84);
  auto trim = trim_control_law(model, target);
  if (!trim) return state.SkipWithError(trim.error().c_str());
  o.origin = target.position;
  auto sim = make(v, o);
  if (auto r = sim->reset(trim->state); !r) return state.SkipWithError(r.error().c_str());
  daveml::ControlLawInputs law = trim->law;
  law.stability_augmentation = law.autopilot = true;
  law.airspeed_command = sim->outputs().equivalent_airspeed;
  law.altitude_command = target.position.altitude + 30;  // a climb, so the law works
  law.course_command = target.heading;
  (void)sim->set_control_law_inputs(law);
  run(state, *sim, sim->save());
  state.counters["plan_instructions"] = static_cast<double>(v.daveml->instruction_count());
  state.counters["table_lookups"] = static_cast<double>(v.daveml->lookup_count());
}
BENCHMARK(BM_F16_DaveMl_Rk4_Wgs84_Autopilot);

// The same F-16 on the flat Earth the viewer flies (as the Kitty Hawk's headline case), 500 km/h
// at 2000 m on the law's autopilot.
void BM_F16_DaveMl_Rk4_Flat_Autopilot(benchmark::State& state) {
  if (!std::filesystem::exists(std::string(FVSS_SHARED_DATA_DIR) + "/checkcases/models/F16_S119_source/F16_aero.dml"))
    return state.SkipWithError("../shared/data/checkcases is absent");
  const Vehicle v = vehicle("nasa_f16_s119.json");
  auto sim = make(v, SimulationOptions{});
  InitialCondition ic;
  ic.altitude = 2000;
  ic.airspeed = 500 / 3.6;
  ic.trim = TrimMode::kLevel;
  if (auto r = sim->reset(ic); !r) return state.SkipWithError(r.error().c_str());
  sim->autopilot().hold_altitude(2100);
  sim->autopilot().hold_airspeed(ic.airspeed);
  sim->autopilot().hold_heading(0.5);
  run(state, *sim, sim->save());
}
BENCHMARK(BM_F16_DaveMl_Rk4_Flat_Autopilot);

// Interpretation overhead: NASA's damped brick (Atmos_03) from brick_aero.dml, and the same
// brick written by hand in our parametric aerodynamics (the test checks both fly the same to
// 1e-10 rad/s). The difference per step is what the DAVE-ML plan and its wiring cost.
void brick(benchmark::State& state, bool from_daveml) {
  if (!std::filesystem::exists(std::string(FVSS_SHARED_DATA_DIR) + "/checkcases/models/brick_aero.dml"))
    return state.SkipWithError("../shared/data/checkcases is absent");
  Vehicle v = vehicle(from_daveml ? "nasa_tumbling_brick_damped.json" : "nasa_tumbling_brick.json");
  if (!from_daveml) {
    constexpr double ft = 0.3048;
    v.aero.present = true;
    v.aero.reference = {0.22222 * ft * ft, 0.33333 * ft, 0.66667 * ft, Eigen::Vector3d::Zero()};
    v.aero.roll.p = v.aero.pitch.q = v.aero.yaw.r = -1.0;
    v.aero.min_airspeed = 0.5 * ft;
  }
  SimulationOptions o;
  o.earth = EarthModel::kWgs84;
  auto sim = make(v, o);
  InitialState s;
  s.position.altitude = 9144;
  s.omega_body = {0.1745, 0.3491, 0.5236};
  if (auto r = sim->reset(s); !r) return state.SkipWithError(r.error().c_str());
  run(state, *sim, sim->save(), 120 * 30);
}
void BM_Brick_Damped_DaveMl_Rk4_Wgs84(benchmark::State& state) { brick(state, true); }
void BM_Brick_Damped_ByHand_Rk4_Wgs84(benchmark::State& state) { brick(state, false); }
BENCHMARK(BM_Brick_Damped_DaveMl_Rk4_Wgs84);
BENCHMARK(BM_Brick_Damped_ByHand_Rk4_Wgs84);

}  // namespace

BENCHMARK_MAIN();
