#include "runtime/fdm/turbulence.h"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace fvss::fdm {
namespace {

constexpr double kFoot = 0.3048;
constexpr double kKnot = 1852.0 / 3600.0;
constexpr double kPi = std::numbers::pi;
// The Dryden forms lose meaning at very low airspeed (the scale time L/V grows without bound).
constexpr double kMinAirspeed = 5.0;  // m/s

struct Severity {
  double w20_kt;      // wind at 20 ft for the low-altitude model
  double sigma_high;  // m/s, medium/high altitude (MIL-F-8785C Fig. 7, 2000-10000 ft, read off)
};
Severity severity_of(TurbulenceSeverity s) {
  switch (s) {
    case TurbulenceSeverity::kLight: return {15.0, 1.5};
    case TurbulenceSeverity::kModerate: return {30.0, 3.0};
    case TurbulenceSeverity::kSevere: return {45.0, 6.5};
  }
  return {15.0, 1.5};
}

DrydenParameters low_altitude(double w20, double h_ft) {
  const double base = 0.177 + 0.000823 * h_ft;
  DrydenParameters p;
  const double sigma_w = 0.1 * w20;
  const double sigma_uv = sigma_w / std::pow(base, 0.4);
  const double l_uv = h_ft / std::pow(base, 1.2) * kFoot;
  p.sigma = {sigma_uv, sigma_uv, sigma_w};
  p.scale_length = {l_uv, l_uv, h_ft * kFoot};
  return p;
}

double lag(double state, double input, double a) { return a * state + (1.0 - a) * input; }

}  // namespace

DrydenParameters dryden_parameters(TurbulenceSeverity severity, double height_agl) {
  const Severity s = severity_of(severity);
  const double h_ft = std::max(height_agl / kFoot, 10.0);  // the model starts at 10 ft
  const double w20 = s.w20_kt * kKnot;
  DrydenParameters high;
  high.sigma = Eigen::Vector3d::Constant(s.sigma_high);
  high.scale_length = Eigen::Vector3d::Constant(1750.0 * kFoot);
  if (h_ft >= 2000.0) return high;
  const DrydenParameters low = low_altitude(w20, std::min(h_ft, 1000.0));
  if (h_ft <= 1000.0) return low;
  const double t = (h_ft - 1000.0) / 1000.0;
  return {low.sigma + t * (high.sigma - low.sigma), low.scale_length + t * (high.scale_length - low.scale_length)};
}

DrydenTurbulence::DrydenTurbulence(const TurbulenceOptions& options, double span)
    : options_(options), span_(span > 0 ? span : 1.0), rng_(options.seed) {}

// splitmix64 and Marsaglia's polar method: fast, portable, the same sequence on every machine.
double DrydenTurbulence::normal() {
  if (has_spare_) {
    has_spare_ = false;
    return spare_;
  }
  auto uniform = [this] {  // in [-1, 1)
    std::uint64_t z = (rng_ += 0x9e3779b97f4a7c15ULL);
    z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
    z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
    z ^= z >> 31;
    return static_cast<double>(z >> 11) * 0x1.0p-52 - 1.0;
  };
  double x, y, r2;
  do {
    x = uniform();
    y = uniform();
    r2 = x * x + y * y;
  } while (r2 >= 1.0 || r2 == 0.0);
  const double scale = std::sqrt(-2.0 * std::log(r2) / r2);
  spare_ = y * scale;
  has_spare_ = true;
  return x * scale;
}

void DrydenTurbulence::update_filters(double dt, double v, double h) {
  const bool same = dt == f_.dt && std::abs(v - f_.airspeed) <= 1e-3 * f_.airspeed &&
                    std::abs(h - f_.height) <= std::max(1.0, 1e-3 * f_.height);
  if (same) return;
  f_.airspeed = v;
  f_.height = h;
  f_.dt = dt;
  const DrydenParameters d = dryden_parameters(options_.severity, h);
  // White noise of two-sided intensity pi held over the step: with the specification's
  // transfer functions this gives the specification's variances.
  const double noise = std::sqrt(kPi / dt);
  // u: first order, discretised exactly (variance sigma_u^2 at any step).
  f_.u_pole = std::exp(-dt * v / d.scale_length.x());
  f_.u_gain = d.sigma.x() * std::sqrt(1.0 - f_.u_pole * f_.u_pole);
  f_.v_pole = std::exp(-dt * v / d.scale_length.y());
  f_.v_gain = d.sigma.y() * std::sqrt(d.scale_length.y() / (kPi * v)) * noise;
  f_.w_pole = std::exp(-dt * v / d.scale_length.z());
  f_.w_gain = d.sigma.z() * std::sqrt(d.scale_length.z() / (kPi * v)) * noise;
  // p: sigma_w sqrt(0.8 / V) (pi / 4b)^(1/6) / Lw^(1/3) / (1 + 4b/(pi V) s).
  const double tp = 4.0 * span_ / (kPi * v);
  f_.p_pole = std::exp(-dt / tp);
  f_.p_gain = d.sigma.z() * std::sqrt(0.8 / v) * std::pow(kPi / (4.0 * span_), 1.0 / 6.0) /
              std::cbrt(d.scale_length.z()) * noise;
  // q = (s / V) / (1 + 4b/(pi V) s) w_g and r = -(s / V) / (1 + 3b/(pi V) s) v_g.
  const double tr = 3.0 * span_ / (kPi * v);
  f_.q_pole = f_.p_pole;
  f_.q_scale = 1.0 / (v * tp);
  f_.r_pole = std::exp(-dt / tr);
  f_.r_scale = -1.0 / (v * tr);
}

const Gust& DrydenTurbulence::step(double dt, double airspeed, double height_agl) {
  if (!options_.enabled) return gust_;
  update_filters(dt, std::max(airspeed, kMinAirspeed), height_agl);
  u_ = f_.u_pole * u_ + f_.u_gain * normal();
  // v, w: K (1 + sqrt3 T s) / (1 + T s)^2 = K [sqrt3 + (1 - sqrt3) / (1 + T s)] / (1 + T s).
  constexpr double kRoot3 = 1.7320508075688772;
  auto second_order = [&](double& s1, double& s2, double gain, double pole) {
    const double k = gain * normal();
    s1 = lag(s1, k, pole);
    s2 = lag(s2, kRoot3 * k + (1.0 - kRoot3) * s1, pole);
    return s2;
  };
  const double vg = second_order(v1_, v2_, f_.v_gain, f_.v_pole);
  const double wg = second_order(w1_, w2_, f_.w_gain, f_.w_pole);
  p_ = lag(p_, f_.p_gain * normal(), f_.p_pole);
  q_lag_ = lag(q_lag_, wg, f_.q_pole);
  r_lag_ = lag(r_lag_, vg, f_.r_pole);
  gust_.velocity_body = {u_, vg, wg};
  gust_.rate_body = {p_, (wg - q_lag_) * f_.q_scale, (vg - r_lag_) * f_.r_scale};
  return gust_;
}

}  // namespace fvss::fdm
