// The flight's CSV: one row per flight-model step, the quantities the paper plots (airspeed,
// Mach, dynamic pressure; body velocities; yaw, pitch, roll; alpha, beta, altitude) and where the
// aircraft is over the database (frame position, latitude/longitude, terrain and height above
// it), the controls and the autopilot's route state. Units in the column names; angles in
// degrees, headings true.
#pragma once

#include <filesystem>

#include "formats/geo_frame.h"
#include "formats/result.h"
#include "runtime/fdm/simulation.h"
#include "runtime/report/csv_table.h"

namespace fvss::flight {

class FlightLog {
 public:
  FlightLog(const formats::GeoFrame& frame, double grid_convergence);

  void record(const fdm::Outputs& outputs, const fdm::AutopilotStatus& autopilot);
  std::size_t rows() const { return table_.row_count(); }
  const report::CsvTable& table() const { return table_; }
  Status write(const std::filesystem::path& path) const { return table_.write(path); }

 private:
  formats::GeoFrame frame_;
  double grid_convergence_;
  report::CsvTable table_;
};

}  // namespace fvss::flight
