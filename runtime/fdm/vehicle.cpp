#include "runtime/fdm/vehicle.h"

#include <Eigen/Eigenvalues>
#include <cmath>

namespace fvss::fdm {
namespace {

Status check_positive(double v, const char* what) {
  if (!(std::isfinite(v) && v > 0)) return Error{std::string(what) + " must be positive and finite"};
  return Ok{};
}

Status check_finite(const Eigen::Vector3d& v, const std::string& what) {
  if (!v.allFinite()) return Error{what + " must be finite"};
  return Ok{};
}

Status check_table(const Table1D& t, const char* what, bool required) {
  if (t.empty()) {
    if (required) return Error{std::string(what) + " table is missing"};
    return Ok{};
  }
  if (t.x.size() < 2 || t.x.size() != t.y.size())
    return Error{std::string(what) + " table needs at least 2 points and as many values as breakpoints"};
  for (std::size_t i = 0; i < t.x.size(); ++i) {
    if (!std::isfinite(t.x[i]) || !std::isfinite(t.y[i]))
      return Error{std::string(what) + " table holds a non-finite number"};
    if (i > 0 && !(t.x[i] > t.x[i - 1]))
      return Error{std::string(what) + " table breakpoints must be strictly increasing"};
  }
  return Ok{};
}

Status check_inertia(const Eigen::Matrix3d& i) {
  if (!i.allFinite()) return Error{"inertia must be finite"};
  if (!i.isApprox(i.transpose())) return Error{"inertia tensor must be symmetric"};
  const Eigen::Vector3d ev = Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d>(i).eigenvalues();
  if (!(ev.minCoeff() > 0)) return Error{"inertia tensor is not positive definite"};
  // A real body's principal moments satisfy A + B >= C (allow rounding of published data).
  if (ev[0] + ev[1] < ev[2] * (1 - 1e-6)) return Error{"inertia violates the triangle inequality (Ixx + Iyy >= Izz, ...)"};
  return Ok{};
}

Status check_aero(const Aerodynamics& a) {
  if (!a.present) return Ok{};
  if (auto s = check_positive(a.reference.wing_area, "reference wing area"); !s) return s;
  if (auto s = check_positive(a.reference.span, "reference span"); !s) return s;
  if (auto s = check_positive(a.reference.chord, "reference chord"); !s) return s;
  if (auto s = check_positive(a.min_airspeed, "aerodynamic minimum airspeed"); !s) return s;
  if (auto s = check_table(a.lift.alpha, "lift CL(alpha)", false); !s) return s;
  if (auto s = check_table(a.drag.alpha, "drag CD(alpha)", false); !s) return s;
  return check_table(a.pitch.alpha_table, "pitching moment Cm(alpha)", false);
}

Status check_powerplant(const Powerplant& p) {
  const Engine& e = p.engine;
  if (auto s = check_positive(e.max_power, "engine maximum power"); !s) return s;
  if (auto s = check_positive(e.rated_speed, "engine rated speed"); !s) return s;
  if (auto s = check_positive(e.inertia, "engine and propeller inertia"); !s) return s;
  if (!(e.friction_fraction >= 0 && e.friction_fraction < 1)) return Error{"engine friction fraction must be in [0, 1)"};
  if (!(e.idle_fraction >= 0 && e.idle_fraction < 1)) return Error{"engine idle fraction must be in [0, 1)"};
  if (auto s = check_positive(p.propeller.diameter, "propeller diameter"); !s) return s;
  if (auto s = check_table(p.propeller.thrust_coefficient, "propeller CT(J)", true); !s) return s;
  if (auto s = check_table(p.propeller.power_coefficient, "propeller CP(J)", true); !s) return s;
  if (auto s = check_finite(p.propeller.position, "propeller position"); !s) return s;
  if (std::abs(p.propeller.axis.norm() - 1.0) > 1e-6) return Error{"propeller axis must be a unit vector"};
  if (std::abs(p.propeller.rotation) != 1.0) return Error{"propeller rotation must be +1 or -1"};
  return Ok{};
}

Status check_gear(const GearLeg& g) {
  const std::string where = "gear leg '" + g.name + "' ";
  if (!g.position.allFinite()) return Error{where + "position must be finite"};
  if (!(g.spring > 0 && std::isfinite(g.spring))) return Error{where + "spring must be positive"};
  if (!(g.damping >= 0 && std::isfinite(g.damping))) return Error{where + "damping must be non-negative"};
  if (!(g.stroke > 0 && std::isfinite(g.stroke))) return Error{where + "stroke must be positive"};
  for (double mu : {g.rolling_friction, g.side_friction, g.brake_friction})
    if (!(mu >= 0 && mu < 5)) return Error{where + "friction coefficients must be in [0, 5)"};
  return Ok{};
}

}  // namespace

Status validate(const Vehicle& v) {
  if (auto s = check_positive(v.mass.mass, "mass"); !s) return s;
  if (auto s = check_inertia(v.mass.inertia); !s) return s;
  if (auto s = check_finite(v.mass.cg, "centre of mass"); !s) return s;
  if (auto s = check_aero(v.aero); !s) return s;
  const ControlSurfaces& c = v.surfaces;
  for (double d : {c.elevator_up, c.elevator_down, c.aileron, c.rudder, c.flaps_full, c.steering})
    if (!(d >= 0 && d < 1.6)) return Error{"control surface limits must be in [0, 90) deg"};
  if (auto s = check_positive(c.flap_time, "flap travel time"); !s) return s;
  if (v.powerplant)
    if (auto s = check_powerplant(*v.powerplant); !s) return s;
  for (const GearLeg& g : v.gear)
    if (auto s = check_gear(g); !s) return s;
  for (const StructurePoint& p : v.structure)
    if (auto s = check_finite(p.position, "structure point '" + p.name + "' position"); !s) return s;
  if (auto s = check_positive(v.gear_times.door, "gear door time"); !s) return s;
  if (auto s = check_positive(v.gear_times.travel, "gear travel time"); !s) return s;
  if (auto s = check_positive(v.limits.max_sink_rate, "maximum sink rate"); !s) return s;
  if (!(v.limits.max_load_factor > 1 && v.limits.min_load_factor < 0))
    return Error{"load factor limits must bracket 1 g and 0 g"};
  if (!(v.limits.max_airspeed >= 0)) return Error{"maximum airspeed must be non-negative"};
  return Ok{};
}

}  // namespace fvss::fdm
