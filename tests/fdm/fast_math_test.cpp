// fast_atan2 replaces the library's atan2 in the inner loop: it must agree with it to a few
// ulps everywhere (4.5e-16 rad is 2 ulps of pi/2), including quadrants, signs and extremes.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "runtime/fdm/atmosphere.h"
#include "runtime/fdm/fast_math.h"

using fvss::fdm::fast_atan2;

TEST(FastMath, Atan2AgreesWithTheLibrary) {
  std::mt19937_64 g(7);
  std::uniform_real_distribution<double> u(-1, 1);
  double worst = 0;
  for (int i = 0; i < 2000000; ++i) {
    const double y = u(g) * std::pow(10.0, 8 * u(g)), x = u(g) * std::pow(10.0, 8 * u(g));
    worst = std::max(worst, std::abs(fast_atan2(y, x) - std::atan2(y, x)));
  }
  for (double t = 0; t <= 1.0; t += 1e-5) worst = std::max(worst, std::abs(fast_atan2(t, 1) - std::atan(t)));
  EXPECT_LT(worst, 4.5e-16);
  EXPECT_EQ(fast_atan2(0, 0), 0.0);
  EXPECT_EQ(fast_atan2(0, 5), 0.0);
  EXPECT_NEAR(fast_atan2(0, -5), M_PI, 1e-16);
  EXPECT_NEAR(fast_atan2(-1e-300, -5), -M_PI, 1e-16);
  EXPECT_NEAR(fast_atan2(3, 0), M_PI / 2, 1e-16);
  EXPECT_NEAR(fast_atan2(-3, 0), -M_PI / 2, 1e-16);
}

TEST(FastMath, AtmosphereTableMatchesTheStandard) {
  // Linear interpolation every 10 m: relative error below h^2 / (8 H^2) ~ 4e-7 for pressure
  // and density (scale height H >= 5.7 km), far inside the 1976 table's printed digits; rows
  // on the layer bases make the temperature exact but for rounding.
  const fvss::fdm::AtmosphereTable table;
  double worst_rho = 0, worst_p = 0, worst_t = 0;
  for (double z = -400; z < 85000; z += 3.7) {
    const auto exact = fvss::fdm::standard_atmosphere(z), fast = table(z);
    worst_rho = std::max(worst_rho, std::abs(fast.density_kg_m3 / exact.density_kg_m3 - 1));
    worst_p = std::max(worst_p, std::abs(fast.pressure_Pa / exact.pressure_Pa - 1));
    worst_t = std::max(worst_t, std::abs(fast.temperature_K - exact.temperature_K));
  }
  EXPECT_LT(worst_rho, 4e-7);
  EXPECT_LT(worst_p, 4e-7);
  EXPECT_LT(worst_t, 1e-9);
}
