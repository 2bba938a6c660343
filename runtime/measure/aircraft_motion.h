// Where the aircraft is, frame by frame, in a headless run: flown by the flight model on the
// route's autopilot (holding a height above the ground ahead when the route asks), or replayed
// from a recorded flight. Both advance in simulated time only.
#pragma once

#include <filesystem>
#include <memory>
#include <string>

#include "formats/manifest.h"
#include "formats/result.h"
#include "runtime/measure/route_file.h"
#include "runtime/paging/geometry.h"
#include "runtime/paging/height_query.h"

namespace fvss::measure {

struct AircraftState {
  double time_s = 0;
  paging::Vec3 position_db;      // database frame: x east, y north, z up (MSL)
  double yaw = 0, pitch = 0, roll = 0;  // rad, NED Euler angles; yaw from grid north
  paging::Vec3 velocity_db;      // m/s
  double turn_rate = 0;          // rad/s about +z, positive turning left
};

class AircraftMotion {
 public:
  virtual ~AircraftMotion() = default;
  virtual void advance(double dt_s) = 0;
  virtual AircraftState state() = 0;
  // The autopilot's route is complete, the recording has ended, or the aircraft crashed.
  virtual bool finished() = 0;
  // Why it finished early, when it did (a crash); empty otherwise.
  virtual std::string problem() = 0;
};

// The flight model answers the ground from `heights` (what the pager has resident), like the viewer.
Result<std::unique_ptr<AircraftMotion>> make_flown_motion(const HeadlessRoute& route, const formats::Manifest& manifest,
                                                          std::shared_ptr<const paging::TerrainHeightQuery> heights);

// The CSV (fvss-fly --csv writes one) needs time_s increasing, altitude_m, pitch_deg, roll_deg and
// either latitude_deg, longitude_deg, heading_true_deg (placed through the database's frame) or
// east_m, north_m, yaw_deg (the database frame itself); fails with one line naming the file.
Result<std::unique_ptr<AircraftMotion>> make_recorded_motion(const std::filesystem::path& csv,
                                                             const formats::Manifest& manifest);

}  // namespace fvss::measure
