#include "runtime/measure/headless_flight.h"

#include <algorithm>
#include <cmath>
#include <thread>

#include "runtime/flight/process_memory.h"
#include "runtime/paging/prediction.h"

namespace fvss::measure {
namespace {

paging::PagerOptions pager_options(const flight::AppConfig& config, const HeadlessOptions& o) {
  paging::PagerOptions p;
  const bool reactive = o.policy ? *o.policy == paging::PagerPolicy::kReactive
                                 : config.paging.policy == flight::PagingPolicy::kReactive;
  p.policy = reactive ? paging::PagerPolicy::kReactive : paging::PagerPolicy::kPredictive;
  p.budget_bytes = o.budget_bytes.value_or(config.paging.budget_bytes);
  p.selection.max_pixel_error = config.paging.max_pixel_error;
  p.selection.max_texel_pixels = config.paging.max_texel_pixels;
  p.workers = config.paging.workers;
  if (o.deterministic) p.deterministic = o.load_model;
  p.warn = o.warn;
  return p;
}

// The viewer's far plane: fog hides the terrain beyond about 1.3 visibilities.
double far_plane(const flight::WeatherConfig& w) { return std::clamp(w.visibility_m * 1.6, 20000.0, 250000.0); }

}  // namespace

Result<std::unique_ptr<HeadlessFlight>> HeadlessFlight::create(const HeadlessRoute& route, const HeadlessOptions& options) {
  auto database = paging::open_paged_database(route.config.database, options.injected_faults);
  if (!database) return Error{"database " + route.config.database.string() + ": " + database.error()};
  std::unique_ptr<HeadlessFlight> flight(new HeadlessFlight(route, options, std::move(*database)));
  auto motion = route.trajectory_csv ? make_recorded_motion(*route.trajectory_csv, flight->manifest_)
                                     : make_flown_motion(route, flight->manifest_, flight->pager_->heights());
  if (!motion) return motion.take_error();
  flight->motion_ = std::move(*motion);
  return flight;
}

HeadlessFlight::HeadlessFlight(HeadlessRoute route, HeadlessOptions options, paging::PagedDatabase database)
    : route_(std::move(route)), options_(std::move(options)), manifest_(std::move(database.manifest)),
      pager_(std::make_unique<paging::Pager>(std::move(database.layout), std::move(database.loader),
                                             pager_options(route_.config, options_))),
      wall_start_(std::chrono::steady_clock::now()) {}

// The pilot's eye looking along the body x axis, up along -z (NED Euler angles, z-y-x).
paging::ViewCamera HeadlessFlight::camera(const AircraftState& s) const {
  const double cy = std::cos(s.yaw), sy = std::sin(s.yaw), cp = std::cos(s.pitch), sp = std::sin(s.pitch);
  const double cr = std::cos(s.roll), sr = std::sin(s.roll);
  const paging::Vec3 x_ned{cy * cp, sy * cp, -sp};
  const paging::Vec3 z_ned{cy * sp * cr + sy * sr, sy * sp * cr - cy * sr, cp * cr};
  const auto db = [](const paging::Vec3& n) { return paging::Vec3{n.y, n.x, -n.z}; };
  const flight::AppConfig& c = route_.config;
  paging::ViewCamera camera;
  camera.position_m = s.position_db;
  camera.forward = db(x_ned).normalized();
  camera.up = (db(z_ned) * -1).normalized();
  camera.vertical_fov_rad = c.view.initial == flight::ViewMode::kCockpit ? c.view.cockpit_vertical_fov : c.view.vertical_fov;
  camera.aspect = static_cast<double>(c.window.width_px) / c.window.height_px;
  camera.viewport_height_px = c.window.height_px;
  camera.far_m = far_plane(c.weather);
  return camera;
}

void HeadlessFlight::frame(bool fly, int phase) {
  const double dt = options_.frame_step_s;
  if (fly) {
    motion_->advance(dt);
    flown_s_ += dt;
  }
  clock_s_ += dt;
  pace();
  const AircraftState s = motion_->state();
  const paging::ViewCamera now = camera(s);
  // As the viewer does (terrain_layer.cpp): one predicted camera every 2 s of the horizon, at most 10.
  const double horizon = route_.config.paging.prediction_horizon_s;
  const int samples = std::clamp(static_cast<int>(horizon / 2), 0, 10);
  std::vector<paging::ViewCamera> predicted;
  if (samples > 0) predicted = paging::predict_cameras(now, s.velocity_db, s.turn_rate, horizon, samples);
  pager_->update({clock_s_, now, predicted});
  free_pages_.tick();
  const bool due = options_.record_every_s <= 0 || clock_s_ - last_record_s_ >= options_.record_every_s - 1e-9;
  if (phase > 0 && due) {
    record(s, phase);
    last_record_s_ = clock_s_;
  }
}

void HeadlessFlight::pace() const {
  if (options_.deterministic || !(options_.speed > 0)) return;
  const auto due = wall_start_ + std::chrono::duration_cast<std::chrono::steady_clock::duration>(
                                     std::chrono::duration<double>(clock_s_ / options_.speed));
  std::this_thread::sleep_until(due);
}

bool HeadlessFlight::settle(double limit_s, int phase) {
  const double until = clock_s_ + limit_s;
  int quiet = 0;
  while (clock_s_ < until) {
    frame(false, phase);
    const paging::PagerStats& st = pager_->stats();
    quiet = pager_->view_complete() && st.in_flight == 0 && st.tiles_compiling == 0 ? quiet + 1 : 0;
    if (quiet >= 3) return true;
  }
  return false;
}

bool HeadlessFlight::route_done() {
  if (motion_->finished()) return true;
  const double limit = route_.duration_s.value_or(kMaxRouteDuration_s);
  return flown_s_ + 1e-9 >= limit;
}

void HeadlessFlight::start_route() {
  failed_before_route_ += pager_->stats().requests_failed;
  pager_->reset_statistics();
  route_start_s_ = clock_s_;
  latencies_seen_ = 0;
  last_record_s_ = -1e300;
  distance_m_ = 0;
  last_position_ = motion_->state().position_db;
  records_.clear();
  drawn_ever_.clear();
}

void HeadlessFlight::record(const AircraftState& s, int phase) {
  const paging::PagerStats& st = pager_->stats();
  if (last_position_) distance_m_ += (s.position_db - *last_position_).length();
  last_position_ = s.position_db;
  FrameRecord r;
  r.phase = phase;
  r.time_s = clock_s_ - route_start_s_;
  r.distance_m = distance_m_;
  r.east_m = s.position_db.x;
  r.north_m = s.position_db.y;
  r.altitude_m = s.position_db.z;
  const auto ground = pager_->heights()->height_at(s.position_db.x, s.position_db.y);
  r.height_agl_m = ground ? s.position_db.z - ground->ground.height_m : std::nan("");
  r.tiles_resident = st.tiles_resident;
  r.tiles_drawn = st.tiles_drawn;
  for (const formats::TileKey& key : pager_->drawn()) {
    r.finest_drawn_level = std::max(r.finest_drawn_level, static_cast<int>(key.level));
    drawn_ever_.insert(key);
  }
  r.resident_bytes = st.resident_bytes();
  r.cpu_bytes = st.cpu_bytes;
  r.gpu_bytes = st.gpu_bytes;
  r.rss_bytes = flight::resident_set_bytes();
  peak_rss_bytes_ = std::max(peak_rss_bytes_, r.rss_bytes);
  r.queued_now = st.queued[static_cast<int>(paging::Urgency::kNeededNow)];
  r.queued_predicted = st.queued[static_cast<int>(paging::Urgency::kPredicted)];
  r.queued_background = st.queued[static_cast<int>(paging::Urgency::kBackground)];
  r.in_flight = st.in_flight;
  r.issued = st.requests_issued;
  r.completed = st.requests_completed;
  r.cancelled = st.requests_cancelled;
  r.failed = st.requests_failed;
  r.evictions = st.evictions;
  r.late_tiles = st.late_tiles;
  r.loads_before = latencies_seen_;
  for (; latencies_seen_ < st.load_latency_s.size(); ++latencies_seen_) {
    ++r.loads_ready;
    r.latency_max_s = std::max(r.latency_max_s, st.load_latency_s[latencies_seen_]);
  }
  r.selection_ms = st.selection_time_s * 1000;
  r.update_ms = st.update_time_s * 1000;
  r.open_files = flight::open_file_count();
  r.heap_bytes = flight::heap_in_use_bytes();
  r.recorder_bytes = (records_.capacity() + 1) * sizeof(FrameRecord) + st.load_latency_s.capacity() * sizeof(double);
  records_.push_back(r);
}

}  // namespace fvss::measure
