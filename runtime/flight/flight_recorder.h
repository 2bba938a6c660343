// The table `fvss-fly fdm` writes: one row per sample of the Simulation's outputs.
//   fvss style: SI with units in the column names (airspeed_m_s, pitch_deg ...); body axes as in
//     the model (x forward, y right, z down), or the seed paper's (x forward, y up, z right).
//   nasa style: the check cases' ANSI/AIAA S-119 names and US customary units
//     (altitudeMsl_ft, feVelocity_ft_s_X, eulerAngle_deg_Yaw, ...), comparable column by column.
#pragma once

#include <string>
#include <vector>

#include "runtime/fdm/simulation.h"
#include "runtime/report/csv_table.h"

namespace fvss::flight {

enum class CsvStyle { kFvss, kNasa };
enum class BodyAxes { kModel, kPaper };

class FlightRecorder {
 public:
  FlightRecorder(CsvStyle style, BodyAxes axes, bool round_earth);
  void record(const fdm::Outputs& o);
  const report::CsvTable& table() const { return table_; }

 private:
  struct Column {
    std::string name;
    double (*value)(const fdm::Outputs&);
  };
  std::vector<Column> columns_;
  report::CsvTable table_;
  std::vector<double> row_;
};

}  // namespace fvss::flight
