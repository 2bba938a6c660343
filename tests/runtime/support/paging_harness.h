// A pager over an analytic database, with its warnings captured and a simulated clock, and the
// cameras the paging tests fly.
#pragma once

#include <chrono>
#include <cmath>
#include <map>
#include <memory>
#include <string>
#include <thread>
#include <vector>

#include "runtime/paging/pager.h"
#include "tests/runtime/support/analytic_database.h"

namespace fvss::test {

// The paging tests' database: 7 levels of analytic hills over 20.48 km, 5461 tiles of 17 x 17 posts.
inline const AnalyticDatabase& hills_database() {
  static const AnalyticDatabase database = [] {
    AnalyticSpec spec;
    spec.levels = 7;
    spec.root_size_m = 20480;
    spec.height_m = hills_m;
    return AnalyticDatabase(spec);
  }();
  return database;
}

// Every tile of a database resident: what a pager with everything loaded would draw.
struct AllResident final : paging::TileLookup {
  std::map<formats::TileKey, std::vector<formats::TileKey>> children;  // what the spans below view
  std::map<formats::TileKey, paging::ReadyTile> tiles;

  explicit AllResident(const AnalyticDatabase& db) {
    for (const auto& [key, tile] : db.tiles()) {
      children[key] = paging::child_keys(tile).value();
      tiles[key] = {tile.min_height_m, tile.max_height_m, tile.measured_error_m, children[key]};
    }
  }
  AllResident(const AllResident&) = delete;  // the spans point into `children`
  const paging::ReadyTile* ready(const formats::TileKey& k) const override { return &tiles.at(k); }
  bool failed(const formats::TileKey&) const override { return false; }
};

// Updates a pager with a fixed camera until the view is complete and nothing is loading or
// compiling (prefetch the budget holds back may stay queued).
// Threaded pagers get a millisecond between updates and up to two minutes of wall time: the
// test machines are shared and loaded, and this bounds a hang, it measures nothing.
inline bool settle_pager(paging::Pager& pager, const paging::ViewCamera& camera, double& time_s, bool threaded,
                         int max_frames = 20000) {
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::minutes(2);
  for (int i = 0; threaded ? std::chrono::steady_clock::now() < deadline : i < max_frames; ++i) {
    if (threaded) std::this_thread::sleep_for(std::chrono::milliseconds(1));
    pager.update({time_s += 1.0 / 60, camera, {}});
    const paging::PagerStats& stats = pager.stats();
    if (pager.view_complete() && stats.in_flight == 0 && stats.tiles_compiling == 0) return true;
  }
  return false;
}

struct PagerRig {
  std::shared_ptr<AnalyticLoader> loader;
  std::shared_ptr<std::vector<std::string>> warnings = std::make_shared<std::vector<std::string>>();
  std::unique_ptr<paging::Pager> pager;
  double time_s = 0;
  bool threaded = false;

  // Advances the clock by dt_s and updates; threaded rigs give the workers a moment.
  void step(const paging::ViewCamera& camera, double dt_s = 1.0 / 60, std::span<const paging::ViewCamera> predicted = {}) {
    if (threaded) std::this_thread::sleep_for(std::chrono::microseconds(500));
    time_s += dt_s;
    pager->update({time_s, camera, predicted});
  }
  bool settle(const paging::ViewCamera& camera) { return settle_pager(*pager, camera, time_s, threaded); }
};

// The loader is configured (missing / corrupt keys) through `setup` before the pager starts.
template <class Setup>
PagerRig make_rig(const AnalyticDatabase& db, paging::PagerOptions options, Setup setup) {
  PagerRig rig;
  rig.loader = std::make_shared<AnalyticLoader>(db);
  setup(*rig.loader);
  options.warn = [warnings = rig.warnings](const std::string& line) { warnings->push_back(line); };
  rig.threaded = !options.deterministic;
  rig.pager = std::make_unique<paging::Pager>(paging::QuadtreeLayout::from_manifest(db.manifest()).value(),
                                              rig.loader, std::move(options));
  return rig;
}

inline PagerRig make_rig(const AnalyticDatabase& db, paging::PagerOptions options) {
  return make_rig(db, std::move(options), [](AnalyticLoader&) {});
}

// A pilot's view `agl_m` above the analytic terrain at (x, y), heading `heading_rad` (0 = east,
// counter-clockwise), looking `pitch_down_rad` below the horizon.
inline paging::ViewCamera pilot_view(const AnalyticDatabase& db, double x, double y, double agl_m,
                                     double heading_rad, double pitch_down_rad = 0.15) {
  const paging::Vec3 eye{x, y, db.spec().height_m(x, y) + agl_m};
  const paging::Vec3 forward{std::cos(heading_rad) * std::cos(pitch_down_rad),
                             std::sin(heading_rad) * std::cos(pitch_down_rad), -std::sin(pitch_down_rad)};
  paging::ViewCamera camera = paging::look_along(eye, forward, {0, 0, 1}, 50 * M_PI / 180, 16.0 / 9, 720);
  camera.far_m = 30000;
  return camera;
}

}  // namespace fvss::test
