#include "runtime/fdm/atmosphere.h"

#include <algorithm>
#include <array>
#include <cmath>

namespace fvss::fdm {
namespace {

using namespace us76;

struct Layer {
  double base_geopotential_m;
  double lapse_K_per_m;
};

// Table 4 of the 1976 standard: base geopotential altitude and temperature gradient.
constexpr std::array<Layer, 7> kLayers{{
    {0.0, -0.0065},
    {11000.0, 0.0},
    {20000.0, 0.0010},
    {32000.0, 0.0028},
    {47000.0, 0.0},
    {51000.0, -0.0028},
    {71000.0, -0.0020},
}};

constexpr double kSpecificGasConstant = kGasConstantStar / kMolarMass;  // 287.053 J/(kg K)
constexpr double kHydrostatic = kGravity * kMolarMass / kGasConstantStar;  // g0 M0 / R*, K/m

struct LayerBase {
  double temperature_K;
  double pressure_Pa;
};

double layer_pressure(const LayerBase& base, const Layer& layer, double dh) {
  if (layer.lapse_K_per_m == 0.0)
    return base.pressure_Pa * std::exp(-kHydrostatic * dh / base.temperature_K);
  const double t = base.temperature_K + layer.lapse_K_per_m * dh;
  return base.pressure_Pa * std::pow(base.temperature_K / t, kHydrostatic / layer.lapse_K_per_m);
}

// Temperature and pressure at each layer base, integrated once from sea level.
std::array<LayerBase, kLayers.size()> compute_bases() {
  std::array<LayerBase, kLayers.size()> bases{};
  bases[0] = {kSeaLevelTemperature, kSeaLevelPressure};
  for (std::size_t i = 1; i < kLayers.size(); ++i) {
    const double dh = kLayers[i].base_geopotential_m - kLayers[i - 1].base_geopotential_m;
    bases[i].temperature_K = bases[i - 1].temperature_K + kLayers[i - 1].lapse_K_per_m * dh;
    bases[i].pressure_Pa = layer_pressure(bases[i - 1], kLayers[i - 1], dh);
  }
  return bases;
}

const std::array<LayerBase, kLayers.size()>& layer_bases() {
  static const auto bases = compute_bases();
  return bases;
}

}  // namespace

AtmosphereSample standard_atmosphere(double altitude_geometric_m) {
  const double h = std::min(kEarthRadius * altitude_geometric_m / (kEarthRadius + altitude_geometric_m),
                            kTopGeopotential);
  std::size_t i = kLayers.size() - 1;
  while (i > 0 && h < kLayers[i].base_geopotential_m) --i;
  const LayerBase& base = layer_bases()[i];
  const double dh = h - kLayers[i].base_geopotential_m;

  AtmosphereSample s;
  s.temperature_K = base.temperature_K + kLayers[i].lapse_K_per_m * dh;
  s.pressure_Pa = layer_pressure(base, kLayers[i], dh);
  s.density_kg_m3 = s.pressure_Pa / (kSpecificGasConstant * s.temperature_K);
  s.speed_of_sound_m_s = std::sqrt(kGamma * kSpecificGasConstant * s.temperature_K);
  return s;
}

AirData air_data(double true_airspeed_m_s, const AtmosphereSample& air) {
  return {true_airspeed_m_s / air.speed_of_sound_m_s,
          0.5 * air.density_kg_m3 * true_airspeed_m_s * true_airspeed_m_s};
}

// Rows every 10 m of geopotential altitude, so every layer base (a whole kilometre) is a row
// and the temperature, linear in geopotential altitude within a layer, is interpolated exactly.
AtmosphereTable::AtmosphereTable() {
  const std::size_t n = static_cast<std::size_t>((kTopGeopotential - kBottom) / kSpacing) + 1;
  rows_.reserve(n);
  for (std::size_t i = 0; i < n; ++i) {
    const double h = kBottom + kSpacing * static_cast<double>(i);
    rows_.push_back(standard_atmosphere(kEarthRadius * h / (kEarthRadius - h)));  // geometric of h
  }
}

AtmosphereSample AtmosphereTable::operator()(double z) const {
  const double h = kEarthRadius * z / (kEarthRadius + z);
  const double f = (h - kBottom) / kSpacing;
  if (!(f > 0)) return rows_.front();
  const std::size_t last = rows_.size() - 1;
  if (f >= static_cast<double>(last)) return rows_.back();
  const std::size_t i = static_cast<std::size_t>(f);
  const double t = f - static_cast<double>(i);
  const AtmosphereSample& a = rows_[i];
  const AtmosphereSample& b = rows_[i + 1];
  return {a.temperature_K + t * (b.temperature_K - a.temperature_K), a.pressure_Pa + t * (b.pressure_Pa - a.pressure_Pa),
          a.density_kg_m3 + t * (b.density_kg_m3 - a.density_kg_m3),
          a.speed_of_sound_m_s + t * (b.speed_of_sound_m_s - a.speed_of_sound_m_s)};
}

}  // namespace fvss::fdm
