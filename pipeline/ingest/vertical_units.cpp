#include "pipeline/ingest/vertical_units.h"

#include <algorithm>
#include <array>
#include <cctype>
#include <utility>

namespace fvss::pipeline {

Result<double> metres_per_vertical_unit(const std::string& unit) {
  std::string u;
  for (char c : unit)
    if (!std::isspace(static_cast<unsigned char>(c))) u += static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  static const std::array<std::pair<const char*, double>, 13> kUnits{{
      {"", 1.0}, {"m", 1.0}, {"metre", 1.0}, {"metres", 1.0}, {"meter", 1.0}, {"meters", 1.0},
      {"ft", 0.3048}, {"foot", 0.3048}, {"feet", 0.3048}, {"internationalfoot", 0.3048},
      {"ussurveyfoot", 1200.0 / 3937.0}, {"ftus", 1200.0 / 3937.0}, {"us-ft", 1200.0 / 3937.0},
  }};
  const auto it = std::find_if(kUnits.begin(), kUnits.end(), [&](const auto& e) { return u == e.first; });
  if (it == kUnits.end()) return Error{"unknown vertical unit '" + unit + "' (expected metres or feet)"};
  return it->second;
}

}  // namespace fvss::pipeline
