// Dryden turbulence (MIL-F-8785C): switched off it changes nothing; switched on its gusts have
// the specification's standard deviations; the same seed repeats the same air.
#include <gtest/gtest.h>

#include <cmath>

#include "runtime/fdm/turbulence.h"
#include "tests/fdm/fdm_test_support.h"

using namespace fvss::fdm;

TEST(Turbulence, GustsHaveTheSpecifiedIntensity) {
  for (const auto severity : {TurbulenceSeverity::kLight, TurbulenceSeverity::kSevere})
    for (const double height : {3000.0, 100.0}) {
      DrydenTurbulence t({true, severity, 42}, 10.0);
      const DrydenParameters p = dryden_parameters(severity, height);
      const double dt = 1.0 / 120, v = 70;
      Eigen::Vector3d sum = Eigen::Vector3d::Zero(), sum2 = Eigen::Vector3d::Zero();
      const int n = 120 * 20000;
      for (int i = 0; i < n; ++i) {
        const Gust& g = t.step(dt, v, height);
        sum += g.velocity_body;
        sum2 += g.velocity_body.cwiseProduct(g.velocity_body);
      }
      const Eigen::Vector3d mean = sum / n;
      const Eigen::Vector3d sigma = (sum2 / n - mean.cwiseProduct(mean)).cwiseSqrt();
      std::printf("h %.0f m: sigma u %.3f (spec %.3f), v %.3f (%.3f), w %.3f (%.3f) m/s\n", height, sigma.x(), p.sigma.x(),
                  sigma.y(), p.sigma.y(), sigma.z(), p.sigma.z());
      // 20000 s is ~2600 scale times L/V at 3000 m (more at 100 m): the sample variance's
      // relative error is about sqrt(2 / 2600) = 3%, the sigma's half that; 6% is 4 of them.
      for (int k = 0; k < 3; ++k) EXPECT_NEAR(sigma[k] / p.sigma[k], 1.0, 0.06) << k;
    }
}

TEST(Turbulence, LowAltitudeScalesFollowTheSpecification) {
  const DrydenParameters p = dryden_parameters(TurbulenceSeverity::kModerate, 100 * 0.3048);  // 100 ft
  // W20 = 30 kt: sigma_w = 3 kt; sigma_u = sigma_w / (0.177 + 0.0823)^0.4; Lw = h.
  EXPECT_NEAR(p.sigma.z(), 0.1 * 30 * 1852.0 / 3600, 1e-9);
  EXPECT_NEAR(p.sigma.x(), p.sigma.z() / std::pow(0.177 + 0.0823, 0.4), 1e-9);
  EXPECT_NEAR(p.scale_length.z(), 100 * 0.3048, 1e-9);
  EXPECT_NEAR(p.scale_length.x(), 100 / std::pow(0.177 + 0.0823, 1.2) * 0.3048, 1e-9);
  const DrydenParameters high = dryden_parameters(TurbulenceSeverity::kModerate, 3000);
  EXPECT_NEAR(high.scale_length.x(), 1750 * 0.3048, 1e-9);
}

TEST(Turbulence, SwitchedOffChangesNothingAndASeedRepeats) {
  const Vehicle v = fvss::test::shipped_vehicle("kitty_hawk_500.json");
  auto fly = [&](const TurbulenceOptions& t) {
    SimulationOptions o;
    o.turbulence = t;
    auto sim = fvss::test::make_simulation(v, o);
    EXPECT_TRUE(sim->reset(fvss::test::paper_condition()).ok());
    for (int i = 0; i < 120 * 30; ++i) sim->step();
    return sim->outputs();
  };
  TurbulenceOptions off;
  off.severity = TurbulenceSeverity::kSevere;  // disabled: the severity must not matter
  const Outputs calm = fly(TurbulenceOptions{}), calm2 = fly(off);
  EXPECT_EQ(calm.position_ned, calm2.position_ned);
  EXPECT_NEAR(calm.altitude, 3000, 0.01);
  const TurbulenceOptions rough{true, TurbulenceSeverity::kModerate, 7};
  const Outputs a = fly(rough), b = fly(rough);
  EXPECT_EQ(a.position_ned, b.position_ned);
  EXPECT_GT(std::abs(a.altitude - 3000), 0.5);  // it really is rough air
  TurbulenceOptions other = rough;
  other.seed = 8;
  EXPECT_NE(fly(other).position_ned, a.position_ned);
}
