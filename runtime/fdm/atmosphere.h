// US Standard Atmosphere 1976 (NOAA-S/T 76-1562), 0 to 84.852 km geopotential (86 km geometric).
// Input is geometric altitude above mean sea level; the layers are defined in geopotential
// altitude H = r0 Z / (r0 + Z). Above the model's top the top layer is held, below 0 the
// first layer is extrapolated (it is valid to the Dead Sea and beyond).
#pragma once

#include <vector>

namespace fvss::fdm {

struct AtmosphereSample {
  double temperature_K = 0;
  double pressure_Pa = 0;
  double density_kg_m3 = 0;
  double speed_of_sound_m_s = 0;
};

AtmosphereSample standard_atmosphere(double altitude_geometric_m);

// Air data a flight model and an instrument panel need from the airspeed and the air.
struct AirData {
  double mach = 0;
  double dynamic_pressure_Pa = 0;
};
AirData air_data(double true_airspeed_m_s, const AtmosphereSample& air);

// The same atmosphere tabulated every 10 m of geopotential altitude from -500 m to the top
// and interpolated linearly: no transcendental function per call, so the flight model can ask
// at every integration stage. Layer bases fall on rows, so temperature is exact; pressure and
// density are off by at most h^2 / (8 H^2) relative, below 4e-7 (scale height H >= 5.7 km).
// Outside the range the end values are held (as standard_atmosphere does above its top).
class AtmosphereTable {
 public:
  AtmosphereTable();
  // Rows are equally spaced: the row is found by one division, no search.
  AtmosphereSample operator()(double altitude_geometric_m) const;

 private:
  static constexpr double kBottom = -500.0, kSpacing = 10.0;
  std::vector<AtmosphereSample> rows_;
};

namespace us76 {
inline constexpr double kGasConstantStar = 8.31432;    // R*, J/(mol K)
inline constexpr double kMolarMass = 0.0289644;        // M0, kg/mol
inline constexpr double kGravity = 9.80665;            // g0, m/s^2
inline constexpr double kEarthRadius = 6356766.0;      // r0, m (the 1976 standard's value)
inline constexpr double kGamma = 1.4;                  // ratio of specific heats of air
inline constexpr double kSeaLevelPressure = 101325.0;  // Pa
inline constexpr double kSeaLevelTemperature = 288.15; // K
inline constexpr double kTopGeopotential = 84852.0;    // m
}  // namespace us76

}  // namespace fvss::fdm
