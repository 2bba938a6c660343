#include <algorithm>
#include <cmath>

#include "runtime/fdm_io/vehicle_file.h"
#include "runtime/flight/flight.h"
#include "runtime/flight/flight_setup.h"
#include "runtime/measure/aircraft_motion.h"

namespace fvss::measure {
namespace {

paging::Vec3 db_from_ned(const Eigen::Vector3d& ned) { return {ned.y(), ned.x(), -ned.z()}; }

class FlownMotion final : public AircraftMotion {
 public:
  FlownMotion(std::unique_ptr<flight::Flight> flight, bool until_route_complete)
      : flight_(std::move(flight)), until_route_complete_(until_route_complete) {}

  void advance(double dt_s) override { flight_->advance(dt_s); }

  AircraftState state() override {
    const fdm::Outputs& o = flight_->outputs();
    AircraftState s;
    s.time_s = o.time;
    s.position_db = {o.position_ned.y(), o.position_ned.x(), o.altitude};
    s.yaw = o.euler.yaw;
    s.pitch = o.euler.pitch;
    s.roll = o.euler.roll;
    s.velocity_db = db_from_ned(o.v_ned);
    // The Euler yaw rate from the body rates, as the viewer hands it to the pager.
    const double yaw_rate = (o.omega_body.y() * std::sin(o.euler.roll) + o.omega_body.z() * std::cos(o.euler.roll)) /
                            std::max(std::cos(o.euler.pitch), 0.1);
    s.turn_rate = -yaw_rate;
    return s;
  }

  bool finished() override {
    if (flight_->crashed()) return true;
    return until_route_complete_ && flight_->simulation().autopilot().status().route_complete;
  }

  std::string problem() override {
    if (!flight_->crashed()) return "";
    return "the aircraft crashed at t = " + std::to_string(flight_->time()) + " s: " + flight_->outputs().crash_detail;
  }

 private:
  std::unique_ptr<flight::Flight> flight_;
  bool until_route_complete_;
};

}  // namespace

Result<std::unique_ptr<AircraftMotion>> make_flown_motion(const HeadlessRoute& route, const formats::Manifest& manifest,
                                                          std::shared_ptr<const paging::TerrainHeightQuery> heights) {
  const flight::AppConfig& config = route.config;
  auto vehicle = fdm_io::load_vehicle_file(config.aircraft.vehicle);
  if (!vehicle) return Error{"aircraft: " + vehicle.error()};
  auto setup = flight::make_flight_setup(config, manifest);
  if (!setup) return setup.take_error();
  fdm::TerrainHeight terrain = [heights](double north, double east) -> std::optional<double> {
    const auto h = heights->height_at(east, north);
    if (!h) return std::nullopt;
    return h->ground.height_m;
  };
  auto flight = flight::Flight::create(*vehicle, std::move(*setup), std::move(terrain));
  if (!flight) return flight.take_error();
  (*flight)->set_terrain_following(route.height_agl_m);
  const bool until_complete = !route.duration_s && !config.autopilot.route.empty();
  return std::unique_ptr<AircraftMotion>(new FlownMotion(std::move(*flight), until_complete));
}

}  // namespace fvss::measure
