#include "runtime/fdm/daveml/units.h"

#include <array>
#include <numbers>
#include <utility>

namespace fvss::fdm::daveml {
namespace {

// Exact definitions (NIST SP 811): ft 0.3048 m, lbf 4.4482216152605 N, slug = lbf s^2/ft,
// nautical mile 1852 m, Rankine 5/9 K.
constexpr double kFoot = 0.3048;
constexpr double kPound = 4.4482216152605;
constexpr double kSlug = kPound / kFoot;
constexpr double kDeg = std::numbers::pi / 180.0;
constexpr double kKnot = 1852.0 / 3600.0;

// What each unit measures, so a connection between models checks dimensions.
enum Quantity { kRatio, kAngle, kLength, kSpeed, kAngularRate, kForce, kMoment, kMass, kInertia, kArea, kTime,
                kTemperature, kPressure, kDensity, kAcceleration };

struct Unit {
  std::string_view name;
  double factor;
  Quantity quantity;
};

constexpr std::array kUnits{
    Unit{"nd", 1.0, kRatio}, Unit{"", 1.0, kRatio}, Unit{"frac", 1.0, kRatio}, Unit{"pct", 0.01, kRatio},
    Unit{"rad", 1.0, kAngle}, Unit{"deg", kDeg, kAngle},
    Unit{"m", 1.0, kLength}, Unit{"ft", kFoot, kLength}, Unit{"in", 0.0254, kLength}, Unit{"nmi", 1852.0, kLength},
    Unit{"m_s", 1.0, kSpeed}, Unit{"ft_s", kFoot, kSpeed}, Unit{"kt", kKnot, kSpeed}, Unit{"kts", kKnot, kSpeed},
    Unit{"nmi_h", kKnot, kSpeed}, Unit{"KEAS", kKnot, kSpeed}, Unit{"KTAS", kKnot, kSpeed}, Unit{"KIAS", kKnot, kSpeed},
    Unit{"ft_min", kFoot / 60.0, kSpeed},
    Unit{"rad_s", 1.0, kAngularRate}, Unit{"deg_s", kDeg, kAngularRate},
    Unit{"N", 1.0, kForce}, Unit{"lbf", kPound, kForce}, Unit{"lb", kPound, kForce},
    Unit{"Nm", 1.0, kMoment}, Unit{"N_m", 1.0, kMoment}, Unit{"ftlbf", kPound * kFoot, kMoment},
    Unit{"lbfft", kPound * kFoot, kMoment}, Unit{"ft_lbf", kPound * kFoot, kMoment},
    Unit{"kg", 1.0, kMass}, Unit{"slug", kSlug, kMass}, Unit{"lbm", 0.45359237, kMass},
    Unit{"kgm2", 1.0, kInertia}, Unit{"kg_m2", 1.0, kInertia}, Unit{"slugft2", kSlug * kFoot * kFoot, kInertia},
    Unit{"slug_ft2", kSlug * kFoot * kFoot, kInertia},
    Unit{"m2", 1.0, kArea}, Unit{"ft2", kFoot * kFoot, kArea},
    Unit{"s", 1.0, kTime}, Unit{"sec", 1.0, kTime},
    Unit{"K", 1.0, kTemperature}, Unit{"R", 5.0 / 9.0, kTemperature}, Unit{"degR", 5.0 / 9.0, kTemperature},
    Unit{"Pa", 1.0, kPressure}, Unit{"psf", kPound / (kFoot * kFoot), kPressure},
    Unit{"lbf_ft2", kPound / (kFoot * kFoot), kPressure},
    Unit{"kg_m3", 1.0, kDensity}, Unit{"slug_ft3", kSlug / (kFoot * kFoot * kFoot), kDensity},
    Unit{"m_s2", 1.0, kAcceleration}, Unit{"ft_s2", kFoot, kAcceleration},
};

const Unit* find(std::string_view units) {
  for (const Unit& u : kUnits)
    if (u.name == units) return &u;
  return nullptr;
}

}  // namespace

std::optional<double> si_factor(std::string_view units) {
  const Unit* u = find(units);
  if (!u) return std::nullopt;
  return u->factor;
}

bool same_quantity(std::string_view a, std::string_view b) {
  if (a == b) return true;
  const Unit* ua = find(a);
  const Unit* ub = find(b);
  return ua && ub && ua->quantity == ub->quantity;
}

}  // namespace fvss::fdm::daveml
