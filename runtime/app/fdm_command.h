// `fvss-fly fdm`: the flight model without the viewer. The paper's experiment
//   fvss-fly fdm --vehicle data/aircraft/kitty_hawk_500.json --trim 250,3000
//                --input elevator=doublet,1,1,0.1 --csv flight.csv --plots plots/
// trims (speed km/h, altitude m), applies the inputs and writes the CSV of the paper's plotted
// quantities and PNGs equivalent to its Figs. 4-6. The general form runs any vehicle from a
// state file on either Earth (`--earth wgs84 --initial STATE.json --duration 30`), e.g. a NASA
// check case, with `--csv-style nasa` for the check cases' column names and units.
#pragma once

#include <CLI/CLI.hpp>
#include <string>
#include <vector>

namespace fvss::app {

struct FdmCommandOptions {
  std::string vehicle;
  std::string trim;  // "SPEED_KMH,ALTITUDE_M"
  double heading_deg = 0, climb_deg = 0, turn_deg_s = 0;
  std::string gear = "up";
  std::vector<std::string> inputs;
  std::string initial;
  bool on_ground = false;
  double ground_height_m = 0;
  std::string earth = "flat";
  std::string origin;  // "LAT_DEG,LON_DEG"
  double duration_s = 30;
  double rate_hz = 120;
  std::string integrator = "rk4";
  std::string turbulence = "off";
  unsigned long long seed = 1;
  std::string wind;  // "FROM_DEG,SPEED_M_S"
  double sample_s = 0;  // 0: every step
  std::string csv;
  std::string csv_style = "fvss";
  std::string axes = "model";
  std::string plots;
};

class FdmCommand {
 public:
  // Adds the `fdm` subcommand to `app`.
  explicit FdmCommand(CLI::App& app);
  bool selected() const { return command_->parsed(); }
  // Runs it: 0 on success; on failure one line "fvss-fly: error: ..." on stderr and 1.
  int run() const;

 private:
  CLI::App* command_;
  FdmCommandOptions options_;
};

}  // namespace fvss::app
