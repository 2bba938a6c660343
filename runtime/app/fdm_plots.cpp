#include "runtime/app/fdm_plots.h"

#include "runtime/report/gnuplot.h"

namespace fvss::app {

Result<std::vector<std::string>> write_flight_plots(const std::filesystem::path& csv, const std::filesystem::path& dir,
                                                    bool paper_axes, const std::string& vehicle) {
  using report::Figure;
  using report::Panel;
  const std::string axes = paper_axes ? "paper's body axes: x forward, y up, z right"
                                      : "body axes: x forward, y right, z down";
  const std::string yaw = paper_axes ? "yaw psi (deg, nose left +)" : "yaw psi (deg, nose right +)";
  auto figure = [&](const std::string& title, std::vector<Panel> panels) {
    Figure f;
    f.title = vehicle + ": " + title;
    f.x_column = "time_s";
    f.x_label = "time (s)";
    f.panels = std::move(panels);
    return f;
  };
  const std::vector<std::pair<std::string, Figure>> figures = {
      {"fig4_air_data.png",
       figure("airspeed, Mach number and dynamic pressure (Fig. 4)",
              {{"airspeed V (m/s)", {{"airspeed_m_s", "V"}}},
               {"Mach number", {{"mach", "Ma"}}},
               {"dynamic pressure q (Pa)", {{"dynamic_pressure_Pa", "q"}}}})},
      {"fig5_body_velocities.png",
       figure("body-axis velocities (Fig. 5; " + axes + ")",
              {{"u (m/s)", {{"u_m_s", "u"}}}, {"v (m/s)", {{"v_m_s", "v"}}}, {"w (m/s)", {{"w_m_s", "w"}}}})},
      {"fig6_attitude.png",
       figure("attitude (Fig. 6)", {{yaw, {{"yaw_deg", "psi"}}},
                                    {"pitch theta (deg)", {{"pitch_deg", "theta"}}},
                                    {"roll gamma (deg)", {{"roll_deg", "gamma"}}}})},
      {"fig_alpha_beta_altitude.png",
       figure("angle of attack, sideslip and altitude",
              {{"alpha (deg)", {{"alpha_deg", "alpha"}}},
               {"beta (deg)", {{"beta_deg", "beta"}}},
               {"altitude (m MSL)", {{"altitude_m", "H"}}}})},
      {"fig_controls.png",
       figure("controls and engine",
              {{"surfaces (deg)", {{"elevator_deg", "elevator"}, {"aileron_deg", "aileron"}, {"rudder_deg", "rudder"}}},
               {"throttle", {{"throttle", "throttle"}}},
               {"engine (rpm)", {{"engine_rpm", "rpm"}}}})},
  };
  std::vector<std::string> written;
  for (const auto& [name, f] : figures) {
    const std::filesystem::path png = dir / name;
    if (auto s = report::plot_png(f, csv, png); !s) return s.take_error();
    written.push_back(png.string());
  }
  return written;
}

}  // namespace fvss::app
