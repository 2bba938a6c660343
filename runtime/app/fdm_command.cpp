#include "runtime/app/fdm_command.h"

#include <charconv>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <numbers>
#include <sstream>

#include "runtime/app/fdm_plots.h"
#include "runtime/fdm/simulation.h"
#include "runtime/fdm_io/initial_state_file.h"
#include "runtime/fdm_io/vehicle_file.h"
#include "runtime/flight/control_inputs.h"
#include "runtime/flight/flight_recorder.h"

namespace fvss::app {
namespace {

constexpr double kDeg = std::numbers::pi / 180;

Result<std::vector<double>> numbers(const std::string& text, std::size_t count, const std::string& option) {
  std::vector<double> out;
  std::stringstream s(text);
  for (std::string part; std::getline(s, part, ',');) {
    double v = 0;
    const auto r = std::from_chars(part.data(), part.data() + part.size(), v);
    if (r.ec != std::errc() || r.ptr != part.data() + part.size() || !std::isfinite(v))
      return Error{option + " '" + text + "': '" + part + "' is not a number"};
    out.push_back(v);
  }
  if (out.size() != count) return Error{option + " '" + text + "': expected " + std::to_string(count) + " numbers separated by commas"};
  return out;
}

struct Plan {
  fdm::Vehicle vehicle;
  fdm::SimulationOptions sim;
  std::vector<flight::ControlInput> inputs;
};

Result<fdm::SimulationOptions> simulation_options(const FdmCommandOptions& o) {
  fdm::SimulationOptions s;
  s.step_rate = o.rate_hz;
  if (o.integrator == "rk4") s.integrator = fdm::Integrator::kRk4;
  else if (o.integrator == "heun") s.integrator = fdm::Integrator::kHeun;
  else if (o.integrator == "euler") s.integrator = fdm::Integrator::kEuler;
  else return Error{"--integrator '" + o.integrator + "' is not one of rk4, heun, euler"};
  if (o.earth == "wgs84") s.earth = fdm::EarthModel::kWgs84;
  else if (o.earth != "flat") return Error{"--earth '" + o.earth + "' is not one of flat, wgs84"};
  if (!o.origin.empty()) {
    auto ll = numbers(o.origin, 2, "--origin");
    if (!ll) return ll.take_error();
    s.origin.latitude = (*ll)[0] * kDeg;
    s.origin.longitude = (*ll)[1] * kDeg;
  }
  if (o.turbulence != "off") {
    s.turbulence.enabled = true;
    s.turbulence.seed = o.seed;
    if (o.turbulence == "light") s.turbulence.severity = fdm::TurbulenceSeverity::kLight;
    else if (o.turbulence == "moderate") s.turbulence.severity = fdm::TurbulenceSeverity::kModerate;
    else if (o.turbulence == "severe") s.turbulence.severity = fdm::TurbulenceSeverity::kSevere;
    else return Error{"--turbulence '" + o.turbulence + "' is not one of off, light, moderate, severe"};
  }
  if (!o.wind.empty()) {
    auto w = numbers(o.wind, 2, "--wind");
    if (!w) return w.take_error();
    const double from = (*w)[0] * kDeg, speed = (*w)[1];
    s.wind_ned = -speed * Eigen::Vector3d(std::cos(from), std::sin(from), 0.0);  // blows from `from`
  }
  if (o.on_ground) {
    const double h = o.ground_height_m;
    s.terrain = [h](double, double) -> std::optional<double> { return h; };
  }
  return s;
}

Status reset(fdm::Simulation& sim, const FdmCommandOptions& o) {
  if (!o.initial.empty()) {
    auto st = fdm_io::load_initial_state_file(o.initial);
    if (!st) return st.take_error();
    return sim.reset(*st);
  }
  fdm::InitialCondition ic;
  ic.heading = o.heading_deg * kDeg;
  ic.controls.gear_down = o.gear == "down";
  if (o.on_ground) {
    ic.on_ground = true;
    ic.controls.gear_down = true;
    return sim.reset(ic);
  }
  if (o.trim.empty()) return Error{"give --trim SPEED_KMH,ALTITUDE_M, --initial STATE.json or --on-ground"};
  auto t = numbers(o.trim, 2, "--trim");
  if (!t) return t.take_error();
  ic.airspeed = (*t)[0] / 3.6;
  ic.altitude = (*t)[1];
  ic.trim = o.turn_deg_s != 0 ? fdm::TrimMode::kTurn : o.climb_deg != 0 ? fdm::TrimMode::kClimb : fdm::TrimMode::kLevel;
  ic.flight_path_angle = o.climb_deg * kDeg;
  ic.turn_rate = o.turn_deg_s * kDeg;
  return sim.reset(ic);
}

void print_trim(const fdm::TrimResult& t) {
  constexpr double k = 180 / std::numbers::pi;
  std::printf("trim: alpha %.4f deg, beta %.4f deg, pitch %.4f deg, roll %.4f deg\n", t.alpha * k, t.beta * k, t.pitch * k,
              t.roll * k);
  std::printf("trim: elevator %.4f deg, aileron %.4f deg, rudder %.4f deg, throttle %.4f, engine %.1f rpm (%d iterations)\n",
              t.surfaces.elevator * k, t.surfaces.aileron * k, t.surfaces.rudder * k, t.controls.throttle,
              t.engine_speed * 30 / std::numbers::pi, t.iterations);
  std::printf("trim residuals: u' %.2e v' %.2e w' %.2e m/s^2, p' %.2e q' %.2e r' %.2e rad/s^2, engine %.2e rad/s^2\n",
              t.residual[0], t.residual[1], t.residual[2], t.residual[3], t.residual[4], t.residual[5], t.residual[6]);
}

Status run(const FdmCommandOptions& o) {
  if (o.csv.empty()) return Error{"--csv OUT is required"};
  if (!(o.duration_s > 0 && o.duration_s <= 86400)) return Error{"--duration must be within (0, 86400] s"};
  if (o.gear != "up" && o.gear != "down") return Error{"--gear '" + o.gear + "' is not one of up, down"};
  const flight::CsvStyle style = o.csv_style == "nasa" ? flight::CsvStyle::kNasa : flight::CsvStyle::kFvss;
  if (o.csv_style != "nasa" && o.csv_style != "fvss") return Error{"--csv-style '" + o.csv_style + "' is not one of fvss, nasa"};
  if (o.axes != "model" && o.axes != "paper") return Error{"--axes '" + o.axes + "' is not one of model, paper"};
  if (!o.plots.empty() && style == flight::CsvStyle::kNasa) return Error{"--plots draws from the fvss-style CSV; drop --csv-style nasa"};
  std::vector<flight::ControlInput> inputs;
  for (const std::string& spec : o.inputs) {
    auto in = flight::parse_control_input(spec);
    if (!in) return in.take_error();
    inputs.push_back(*in);
  }
  auto vehicle = fdm_io::load_vehicle_file(o.vehicle);
  if (!vehicle) return vehicle.take_error();
  auto options = simulation_options(o);
  if (!options) return options.take_error();
  auto created = fdm::Simulation::create(*vehicle, *options);
  if (!created) return created.take_error();
  fdm::Simulation& sim = **created;
  if (auto s = reset(sim, o); !s) return s;
  if (sim.trim_result()) print_trim(*sim.trim_result());
  if (const auto& t = sim.control_law_trim()) {
    constexpr double k = 180 / std::numbers::pi;
    std::printf("trim (DAVE-ML control law): alpha %.4f deg, pitch %.4f deg, trimmed throttle %.6f, trimmed stick %.6f "
                "(%d iterations); residuals %.1e m/s^2, %.1e rad/s^2\n",
                t->alpha * k, t->pitch * k, t->law.trim_throttle, t->law.trim_long, t->iterations,
                t->residual.head<3>().norm(), t->residual.tail<3>().norm());
  }

  flight::FlightRecorder recorder(style, o.axes == "paper" ? flight::BodyAxes::kPaper : flight::BodyAxes::kModel,
                          options->earth == fdm::EarthModel::kWgs84);
  const long steps = std::lround(o.duration_s / sim.step_size());
  const long every = o.sample_s > 0 ? std::max(1L, std::lround(o.sample_s / sim.step_size())) : 1;
  const fdm::Controls base = sim.controls();
  recorder.record(sim.outputs());
  for (long i = 1; i <= steps; ++i) {
    if (!inputs.empty())
      if (auto s = sim.set_controls(flight::apply_inputs(inputs, sim.time(), base)); !s) return s;
    sim.step();
    if (i % every == 0 || i == steps || sim.outputs().crashed) recorder.record(sim.outputs());
    if (sim.outputs().crashed) break;
  }
  if (auto s = recorder.table().write(o.csv); !s) return s;
  const fdm::Outputs& end = sim.outputs();
  std::printf("wrote %s: %zu rows, %.2f s of flight\n", o.csv.c_str(), recorder.table().row_count(), end.time);
  if (end.crashed)
    std::fprintf(stderr, "fvss-fly: note: the vehicle crashed at %.2f s: %s: %s\n", end.time,
                 fdm::crash_reason_name(end.crash_reason), end.crash_detail.c_str());
  if (!o.plots.empty()) {
    std::error_code ec;
    std::filesystem::create_directories(o.plots, ec);
    if (ec) return Error{"cannot create " + o.plots + ": " + ec.message()};
    auto written = write_flight_plots(o.csv, o.plots, o.axes == "paper", vehicle->name);
    if (!written) return written.take_error();
    for (const std::string& png : *written) std::printf("wrote %s\n", png.c_str());
  }
  return Ok{};
}

}  // namespace

FdmCommand::FdmCommand(CLI::App& app) {
  command_ = app.add_subcommand("fdm", "Fly the flight model alone: trim, inputs, CSV and plots");
  FdmCommandOptions& o = options_;
  command_->add_option("--vehicle", o.vehicle, "Vehicle definition (data/aircraft/*.json)")->required();
  command_->add_option("--trim", o.trim, "Trim at SPEED_KMH,ALTITUDE_M (level unless --climb/--turn)");
  command_->add_option("--heading", o.heading_deg, "Heading, deg (trimmed or on-ground starts)");
  command_->add_option("--climb", o.climb_deg, "Trim in a steady climb at this flight-path angle, deg");
  command_->add_option("--turn", o.turn_deg_s, "Trim in a coordinated turn at this rate, deg/s (right +)");
  command_->add_option("--gear", o.gear, "Gear up or down for the trim (default up)");
  command_->add_option("--input", o.inputs, "AXIS=SHAPE,START_S,DURATION_S,AMPLITUDE (repeatable)")
      ->expected(1)->multi_option_policy(CLI::MultiOptionPolicy::TakeAll);
  command_->add_option("--initial", o.initial, "Initial state (fvss-initial-state-1 JSON) instead of a trim");
  command_->add_flag("--on-ground", o.on_ground, "Start at rest on flat ground, gear down");
  command_->add_option("--ground-height", o.ground_height_m, "Height of the flat ground for --on-ground, m MSL");
  command_->add_option("--earth", o.earth, "flat (default) or wgs84 (rotating, J2 gravity)");
  command_->add_option("--origin", o.origin, "Origin LAT_DEG,LON_DEG of the local frame (wgs84)");
  command_->add_option("--duration", o.duration_s, "Seconds to fly (default 30)");
  command_->add_option("--rate", o.rate_hz, "Integration rate, Hz (default 120)");
  command_->add_option("--integrator", o.integrator, "rk4 (default), heun or euler");
  command_->add_option("--turbulence", o.turbulence, "off (default), light, moderate or severe (Dryden)");
  command_->add_option("--seed", o.seed, "Turbulence random seed");
  command_->add_option("--wind", o.wind, "Steady wind FROM_DEG,SPEED_M_S");
  command_->add_option("--sample", o.sample_s, "CSV row interval, s (default every step)");
  command_->add_option("--csv", o.csv, "CSV file to write")->required();
  command_->add_option("--csv-style", o.csv_style, "fvss (SI, default) or nasa (check-case names, US units)");
  command_->add_option("--axes", o.axes, "Body axes of the CSV: model (x fwd, y right, z down) or paper (x fwd, y up, z right)");
  command_->add_option("--plots", o.plots, "Directory for the PNG plots (the paper's Figs. 4-6 and more)");
}

int FdmCommand::run() const {
  if (auto s = fvss::app::run(options_); !s) {
    std::fprintf(stderr, "fvss-fly: error: %s\n", s.error().c_str());
    return 1;
  }
  return 0;
}

}  // namespace fvss::app
