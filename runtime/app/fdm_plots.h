// The flight plots of `fvss-fly fdm --plots DIR`, drawn from the fvss-style CSV:
//   fig4_air_data.png        airspeed, Mach number, dynamic pressure  (the paper's Fig. 4)
//   fig5_body_velocities.png u, v, w in body axes                     (Fig. 5)
//   fig6_attitude.png        yaw, pitch, roll                         (Fig. 6)
//   fig_alpha_beta_altitude.png, fig_controls.png                     (the rest of the CSV)
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "formats/result.h"

namespace fvss::app {

// Returns the paths written.
Result<std::vector<std::string>> write_flight_plots(const std::filesystem::path& csv, const std::filesystem::path& dir,
                                                    bool paper_axes, const std::string& vehicle);

}  // namespace fvss::app
