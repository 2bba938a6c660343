// The dynamic modes of the trimmed Kitty Hawk 500 at the paper's condition, three ways:
// the eigenvalues of the model linearised about the trim; the same modes measured on a
// simulated time history of the full nonlinear model (Prony's method, which never sees the
// linear model); and, for the phugoid period, Lanchester's estimate T = pi sqrt(2) V / g.
#include <gtest/gtest.h>

#include <cmath>
#include <complex>
#include <numbers>

#include "runtime/fdm/integrator.h"
#include "runtime/fdm/linear_model.h"
#include "tests/fdm/fdm_test_support.h"

using namespace fvss::fdm;

namespace {

struct TrimmedKittyHawk {
  Vehicle vehicle = fvss::test::shipped_vehicle("kitty_hawk_500.json");
  FlightModel model{vehicle, EarthModel::kFlat};
  TrimResult trim;
  FlightModes modes;
};

TrimmedKittyHawk& setup() {
  static TrimmedKittyHawk s = [] {
    TrimmedKittyHawk x;
    auto t = fvss::fdm::trim(x.model, TrimTarget{250 / 3.6, 3000});
    EXPECT_TRUE(t.ok()) << t.error();
    x.trim = *t;
    auto m = flight_modes(linearize(x.model, x.trim), x.trim, 1.9, 10.0);
    EXPECT_TRUE(m.ok()) << m.error();
    x.modes = *m;
    return x;
  }();
  return s;
}

// Simulates the trimmed flight with a perturbation, sampling a signal every `every` steps.
template <class Signal>
std::vector<double> simulate(const StateVector& start, double duration, int every, Signal signal) {
  TrimmedKittyHawk& s = setup();
  const double dt = 1.0 / 120;
  StateVector x = start;
  std::vector<double> samples;
  const long steps = std::lround(duration / dt);
  for (long i = 0; i <= steps; ++i) {
    if (i % every == 0) samples.push_back(signal(x));
    integrate_step(Integrator::kRk4, s.model, s.trim.inputs, 0.0, dt, x);
  }
  return samples;
}

// The oscillatory root with the largest (or smallest) frequency.
Mode pick(const std::vector<std::complex<double>>& roots, bool fastest) {
  std::complex<double> best = 0;
  for (const auto& r : roots)
    if (r.imag() > 1e-6 && (best == 0.0 || (fastest ? std::abs(r) > std::abs(best) : std::abs(r) < std::abs(best)))) best = r;
  return mode_of(best);
}

}  // namespace

TEST(Modes, LinearisedModesAreThoseOfALightAircraft) {
  const FlightModes& m = setup().modes;
  std::printf("short period: wn %.3f rad/s, zeta %.3f (period %.2f s); phugoid: period %.2f s, zeta %.4f; "
              "dutch roll: wn %.3f rad/s, zeta %.3f\n",
              m.short_period.natural_frequency, m.short_period.damping_ratio, m.short_period.period, m.phugoid.period,
              m.phugoid.damping_ratio, m.dutch_roll.natural_frequency, m.dutch_roll.damping_ratio);
  for (const auto& l : m.eigenvalues) std::printf("  eigenvalue %+.5f %+.5fi\n", l.real(), l.imag());
  // Navion-class values (FLIGHT-DATA.md: 3.6 rad/s, 0.69 and 29.4 s, 0.08 at sea level, 54 m/s):
  // the same derivatives at 69 m/s and 3000 m move them, but not out of these bands.
  EXPECT_GT(m.short_period.natural_frequency, 2.5);
  EXPECT_LT(m.short_period.natural_frequency, 6.0);
  EXPECT_GT(m.short_period.damping_ratio, 0.4);
  EXPECT_LT(m.short_period.damping_ratio, 0.9);
  EXPECT_GT(m.phugoid.period, 20);
  EXPECT_LT(m.phugoid.period, 45);
  EXPECT_GT(m.phugoid.damping_ratio, 0.0);
  EXPECT_LT(m.phugoid.damping_ratio, 0.2);
}

TEST(Modes, SimulatedPhugoidMatchesTheEigenvaluesAndLanchester) {
  TrimmedKittyHawk& s = setup();
  StateVector x = s.trim.state;
  velocity(x) *= 1.0 + 0.5 / (250 / 3.6);  // +0.5 m/s along the flight path
  const double v0 = 250 / 3.6;
  // Airspeed every 0.5 s for 300 s, from 10 s on (the short period has died away by then).
  auto speed = simulate(x, 310, 60, [](const StateVector& y) { return Eigen::Vector3d(velocity(y)).norm(); });
  speed.erase(speed.begin(), speed.begin() + 20);
  for (double& v : speed) v -= v0;
  const Mode measured = pick(fit_exponentials(speed, 0.5, 4), false);
  const Mode& linear = s.modes.phugoid;
  const double lanchester = std::numbers::pi * std::sqrt(2.0) * v0 / kStandardGravity;
  std::printf("phugoid: simulated period %.3f s, zeta %.4f; linearised %.3f s, zeta %.4f; Lanchester %.2f s\n",
              measured.period, measured.damping_ratio, linear.period, linear.damping_ratio, lanchester);
  // A 0.5 m/s disturbance is 0.7% of the speed: the nonlinear terms it brings in shift the
  // period and the damping by about as much, so 1% and 0.005 in zeta.
  EXPECT_NEAR(measured.period / linear.period, 1.0, 0.01);
  EXPECT_NEAR(measured.damping_ratio, linear.damping_ratio, 0.005);
  // Lanchester's estimate ignores drag, thrust and the pitching dynamics and comes out short:
  // for the Navion, whose derivatives these are, the 4th-order phugoid is 29.4 s where
  // Lanchester gives pi sqrt(2) 53.6 / g = 24.3 s (FLIGHT-DATA.md), a ratio of 1.21. The same
  // derivatives at another speed and density keep that ratio to within 0.05 (the density
  // gradient and thrust terms change a little); Lanchester alone is within 25%.
  EXPECT_NEAR(linear.period / lanchester, 29.4 / (std::numbers::pi * std::sqrt(2.0) * 53.64 / kStandardGravity), 0.05);
  EXPECT_NEAR(linear.period / lanchester, 1.0, 0.25);
}

TEST(Modes, SimulatedShortPeriodMatchesTheEigenvalues) {
  TrimmedKittyHawk& s = setup();
  StateVector x = s.trim.state;
  omega(x).y() += 0.02;  // a 1.1 deg/s pitch-rate kick
  // Pitch rate every step for 4 s; order 4 also fits the slow phugoid the kick excites.
  const auto q = simulate(x, 4, 1, [](const StateVector& y) { return y[state_index::kOmega + 1]; });
  const Mode measured = pick(fit_exponentials(q, 1.0 / 120, 4), true);
  const Mode& linear = s.modes.short_period;
  std::printf("short period: simulated wn %.4f rad/s, zeta %.4f; linearised wn %.4f, zeta %.4f\n",
              measured.natural_frequency, measured.damping_ratio, linear.natural_frequency, linear.damping_ratio);
  // The kick changes alpha by ~0.2 deg: nonlinear effects of order 1e-3; RK4 at 120 Hz is
  // exact to 1e-8 on a 3 rad/s mode. 1% on the frequency and 0.01 on the damping ratio.
  EXPECT_NEAR(measured.natural_frequency / linear.natural_frequency, 1.0, 0.01);
  EXPECT_NEAR(measured.damping_ratio, linear.damping_ratio, 0.01);
}
