// One flight of the configured aircraft: the flight model stepping at its own fixed rate,
// decoupled from the frame rate. Each frame the viewer hands over the elapsed time; whole steps
// are taken and the remainder carried, and the pose drawn is interpolated between the last two
// steps at that remainder (the fixed-timestep accumulator), so what is drawn lags the model by
// less than one step and moves smoothly at any frame rate. The ground under the gear comes from
// the terrain-height function (the loaded terrain). A crash freezes the aircraft until reset().
#pragma once

#include <functional>
#include <memory>
#include <optional>
#include <string>

#include "formats/result.h"
#include "runtime/fdm/simulation.h"
#include "runtime/flight/flight_setup.h"

namespace fvss::flight {

class Flight {
 public:
  // Trims (when asked) and starts the flight; the error names what failed.
  static Result<std::unique_ptr<Flight>> create(const fdm::Vehicle& vehicle, FlightSetup setup,
                                                fdm::TerrainHeight terrain);

  Status reset();
  // Frame time in, whole steps out. At most kMaxFrame_s is taken from one frame (a stall of the
  // process must not make the aircraft jump, nor the steps pile up).
  void advance(double elapsed_s);
  static constexpr double kMaxFrame_s = 0.25;

  // The pilot's controls (the autopilot overrides the axes it holds). Non-finite values are ignored.
  void set_pilot_controls(const fdm::Controls& controls);
  const fdm::Controls& pilot_controls() const { return pilot_; }

  void set_paused(bool paused) { paused_ = paused; }
  bool paused() const { return paused_; }
  // On: the route when the config has one, else hold the altitude, heading and airspeed of now.
  // Off: the pilot's controls become the trim of the flight the autopilot leaves (release_trim).
  void set_autopilot(bool on);
  bool autopilot_engaged() const;
  std::string autopilot_summary() const;  // "off", "ALT 3000 HDG 045 SPD 250", "ROUTE 2/5 ..."
  // Terrain following: while the autopilot is engaged, its altitude target becomes the highest
  // ground the terrain knows along the next kTerrainLookahead_s of the track plus `height_agl_m`,
  // so it climbs before a ridge instead of at it. nullopt: the route's altitudes.
  void set_terrain_following(std::optional<double> height_agl_m) { terrain_following_agl_m_ = height_agl_m; }
  static constexpr double kTerrainLookahead_s = 20;

  fdm::Pose pose() const;  // interpolated at the carried remainder
  const fdm::Outputs& outputs() { return sim_->outputs(); }
  bool crashed() { return sim_->outputs().crashed; }
  double time() const { return sim_->time(); }
  double step_size() const { return sim_->step_size(); }
  const FlightSetup& setup() const { return setup_; }
  fdm::Simulation& simulation() { return *sim_; }

  // Called after every step with the outputs then (the flight's CSV).
  void on_step(std::function<void(const fdm::Outputs&)> callback) { on_step_ = std::move(callback); }

 private:
  Flight(std::unique_ptr<fdm::Simulation> sim, FlightSetup setup, fdm::TerrainHeight terrain)
      : sim_(std::move(sim)), setup_(std::move(setup)), terrain_(std::move(terrain)) {}
  void follow_terrain();
  fdm::Controls release_trim();

  std::unique_ptr<fdm::Simulation> sim_;
  FlightSetup setup_;
  fdm::TerrainHeight terrain_;
  std::optional<double> terrain_following_agl_m_;
  fdm::Controls pilot_;
  double remainder_s_ = 0;
  bool paused_ = false;
  bool reported_crash_ = false;
  std::function<void(const fdm::Outputs&)> on_step_;
};

}  // namespace fvss::flight
