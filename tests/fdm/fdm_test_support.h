// Shared by the FDM tests: the shipped vehicles, loaded once per call.
#pragma once

#include <gtest/gtest.h>

#include <memory>
#include <string>

#include "runtime/fdm/simulation.h"
#include "runtime/fdm_io/vehicle_file.h"

namespace fvss::test {

inline fdm::Vehicle shipped_vehicle(const std::string& name) {
  auto v = fdm_io::load_vehicle_file(std::string(FVSS_SOURCE_DIR) + "/data/aircraft/" + name);
  EXPECT_TRUE(v.ok()) << v.error();
  return v.ok() ? *v : fdm::Vehicle{};
}

inline std::unique_ptr<fdm::Simulation> make_simulation(const fdm::Vehicle& v, const fdm::SimulationOptions& o = {}) {
  auto sim = fdm::Simulation::create(v, o);
  EXPECT_TRUE(sim.ok()) << sim.error();
  return sim.ok() ? std::move(*sim) : nullptr;
}

// The paper's experiment: 250 km/h at 3000 m, trimmed level, gear up.
inline fdm::InitialCondition paper_condition() {
  fdm::InitialCondition ic;
  ic.altitude = 3000;
  ic.airspeed = 250 / 3.6;
  ic.trim = fdm::TrimMode::kLevel;
  ic.controls.gear_down = false;
  return ic;
}

}  // namespace fvss::test
