// From the configuration to the flight model's terms, in the database frame: the start position
// (latitude/longitude through formats::GeoFrame, or local), the grid heading (true heading less
// the meridian convergence), the wind turned the same way, the route's waypoints. The flight
// model's flat Earth is North-East-Down from the database origin: north = y, east = x.
#pragma once

#include <optional>
#include <vector>

#include "formats/geo_frame.h"
#include "formats/manifest.h"
#include "formats/result.h"
#include "runtime/fdm/simulation.h"
#include "runtime/flight/app_config.h"

namespace fvss::flight {

struct FlightSetup {
  fdm::SimulationOptions options;  // everything but the terrain, which the flight adds
  fdm::InitialCondition initial;
  std::vector<fdm::Waypoint> route;
  bool autopilot_at_start = false;
  std::optional<fdm::TakeoffPlan> takeoff;  // engaging the autopilot on the ground takes off
  double grid_convergence = 0;     // rad, true north to grid north at the start
};

// The database frame position of a place.
formats::FramePoint frame_point(const Place& place, const formats::GeoFrame& frame);

// Fails when a place lies far outside the database (more than 100 km beyond its data), naming the
// field.
Result<FlightSetup> make_flight_setup(const AppConfig& config, const formats::Manifest& manifest);

}  // namespace fvss::flight
