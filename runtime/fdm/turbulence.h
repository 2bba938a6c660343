// Dryden turbulence of MIL-F-8785C (section 3.7): linear gusts u, v, w and the rotational
// gusts p, q, r, in body axes, from white noise through the specification's shaping filters.
// Intensities: below 1000 ft from the wind at 20 ft (W20: light 15 kt, moderate 30 kt,
// severe 45 kt), above 2000 ft the medium/high-altitude sigma of the same severity, linearly
// blended between. Scale lengths: below 1000 ft Lw = h, Lu = Lv = h / (0.177 + 0.000823 h)^1.2
// (ft); above 2000 ft 1750 ft. The generator is seeded, so a run repeats exactly.
#pragma once

#include <Eigen/Core>
#include <cstdint>

namespace fvss::fdm {

enum class TurbulenceSeverity { kLight, kModerate, kSevere };

struct TurbulenceOptions {
  bool enabled = false;
  TurbulenceSeverity severity = TurbulenceSeverity::kLight;
  std::uint64_t seed = 1;
};

struct Gust {
  Eigen::Vector3d velocity_body = Eigen::Vector3d::Zero();  // m/s, the air's velocity
  Eigen::Vector3d rate_body = Eigen::Vector3d::Zero();      // rad/s, the air's rotation
};

// The sigmas and scale lengths at a height above ground, SI.
struct DrydenParameters {
  Eigen::Vector3d sigma = Eigen::Vector3d::Zero();         // m/s for u, v, w
  Eigen::Vector3d scale_length = Eigen::Vector3d::Zero();  // m for u, v, w
};
DrydenParameters dryden_parameters(TurbulenceSeverity severity, double height_agl);

class DrydenTurbulence {
 public:
  explicit DrydenTurbulence(const TurbulenceOptions& options, double span);

  // Advances the filters by dt at airspeed V and height above ground; returns the gust.
  const Gust& step(double dt, double airspeed, double height_agl);
  const Gust& gust() const { return gust_; }

 private:
  double normal();

  // The discrete filters' coefficients, recomputed only when airspeed or height change by
  // more than 0.1% (the spectra move by less than that; it saves a dozen exp/pow a step).
  struct Filters {
    double airspeed = -1, height = -1, dt = -1;
    double u_pole = 0, u_gain = 0, v_pole = 0, v_gain = 0, w_pole = 0, w_gain = 0;
    double p_pole = 0, p_gain = 0, q_pole = 0, q_scale = 0, r_pole = 0, r_scale = 0;
  };
  void update_filters(double dt, double airspeed, double height_agl);

  TurbulenceOptions options_;
  Filters f_;
  double span_;
  std::uint64_t rng_;
  bool has_spare_ = false;
  double spare_ = 0;
  // Filter states: u lag; v and w lead-lag-lag (two lags each); p lag; q, r derivative lags.
  double u_ = 0, v1_ = 0, v2_ = 0, w1_ = 0, w2_ = 0, p_ = 0, q_lag_ = 0, r_lag_ = 0;
  Gust gust_;
};

}  // namespace fvss::fdm
