// US Standard Atmosphere 1976 against the published table (FLIGHT-DATA.md, from NOAA-S/T
// 76-1562). The table prints 5-6 significant digits, so each value must match to half a unit
// of its last printed digit, plus a little for the table's own rounding of the constants.
#include <gtest/gtest.h>

#include "runtime/fdm/atmosphere.h"

using fvss::fdm::standard_atmosphere;

namespace {
struct Row {
  double z_m, t_K, p_Pa, rho, a_m_s;
};
}  // namespace

TEST(StandardAtmosphere, MatchesThe1976Table) {
  const Row rows[] = {
      {0, 288.150, 101325, 1.22500, 340.294},    {1000, 281.651, 89876, 1.11166, 336.435},
      {3000, 268.659, 70121, 0.90925, 328.584},  {5000, 255.676, 54048, 0.73643, 320.546},
      {11000, 216.774, 22700, 0.36480, 295.154}, {20000, 216.650, 5529.3, 0.088910, 295.070},
  };
  for (const Row& r : rows) {
    const auto s = standard_atmosphere(r.z_m);
    EXPECT_NEAR(s.temperature_K, r.t_K, 0.0006) << r.z_m;
    EXPECT_NEAR(s.pressure_Pa / r.p_Pa, 1.0, 2e-5) << r.z_m;
    EXPECT_NEAR(s.density_kg_m3 / r.rho, 1.0, 2e-5) << r.z_m;
    EXPECT_NEAR(s.speed_of_sound_m_s, r.a_m_s, 0.0006) << r.z_m;
  }
}

TEST(StandardAtmosphere, PaperConditionAirData) {
  // The paper's experiment: 250 km/h at 3000 m gives Mach 0.2113 and q = 2192 Pa.
  const double v = 250.0 / 3.6;
  const auto air = fvss::fdm::air_data(v, standard_atmosphere(3000));
  EXPECT_NEAR(air.mach, 0.2113, 0.00005);
  EXPECT_NEAR(air.dynamic_pressure_Pa, 2192, 0.5);
}
