// Initial-state files (fvss-initial-state-1): a full state for `fvss-fly fdm --initial`, so a
// user can start any vehicle anywhere, e.g. at a NASA check case's first CSV row. Each
// quantity may be given in one of its units (altitude_m or altitude_ft, velocity_body_m_s or
// velocity_body_ft_s, omega_body_deg_s or omega_body_rad_s); SI after parsing.
//   latitude_deg, longitude_deg (WGS-84) or north_m, east_m (flat Earth), altitude_m|_ft,
//   yaw_deg, pitch_deg, roll_deg (relative to local NED), velocity_body_m_s|_ft_s (Earth-
//   relative, body axes), omega_body_deg_s|_rad_s (w.r.t. the inertial frame), engine_rpm,
//   controls {elevator, aileron, rudder, throttle, flaps, gear_down, ...} (controls.h).
#pragma once

#include <filesystem>
#include <string>

#include "formats/result.h"
#include "runtime/fdm/simulation.h"

namespace fvss::fdm_io {

inline constexpr const char* kInitialStateFormat = "fvss-initial-state-1";

Result<fdm::InitialState> parse_initial_state(const std::string& json_text, const std::string& source_name);
Result<fdm::InitialState> load_initial_state_file(const std::filesystem::path& path);

}  // namespace fvss::fdm_io
