// The pager's core, without OpenSceneGraph: each update it takes the loads that finished, keeps
// the resident tiles under the hard budget, selects the tiles to draw for the camera, and
// rewrites the request queue from what the current view, the predicted path and the
// surroundings want. The viewer wraps it (runtime/terrain/terrain_scene.h); a headless run
// uses it as it is. All calls but heights() come from one thread (the viewer's update traversal).
#pragma once

#include <memory>
#include <span>
#include <unordered_map>
#include <unordered_set>
#include <vector>

#include "runtime/paging/height_query.h"
#include "runtime/paging/load_executor.h"
#include "runtime/paging/pager_options.h"
#include "runtime/paging/pager_stats.h"
#include "runtime/paging/quadtree_layout.h"
#include "runtime/paging/request_queue.h"
#include "runtime/paging/resident_set.h"
#include "runtime/paging/tile_loader.h"
#include "runtime/paging/view.h"

namespace fvss::paging {

struct PagingFrame {
  double time_s = 0;  // the pager's clock: wall time in the viewer, simulated time headless
  ViewCamera camera;
  // Cameras along the aircraft's predicted path (prediction.h); the predictive policy prefetches
  // what they will need, the reactive policy ignores them.
  std::span<const ViewCamera> predicted;
};

class Pager {
 public:
  Pager(QuadtreeLayout layout, std::shared_ptr<TileLoader> loader, PagerOptions options);
  ~Pager();
  Pager(const Pager&) = delete;
  Pager& operator=(const Pager&) = delete;

  void update(const PagingFrame& frame);

  // The tiles to draw, a cut through the quadtree covering the view.
  const std::vector<formats::TileKey>& drawn() const { return drawn_; }
  // Tiles the last update admitted (not yet ready): the renderer prepares their GL objects.
  const std::vector<formats::TileKey>& admitted() const { return admitted_; }
  // Tiles the last update evicted: the renderer lets go of them.
  const std::vector<formats::TileKey>& evicted() const { return evicted_; }
  // A resident tile, ready or not; nullptr when not resident.
  const LoadedTile* tile(const formats::TileKey& key) const;

  const PagerStats& stats() const { return stats_; }
  void reset_statistics();
  // The current view has every tile it needs at the required error (failed tiles aside).
  bool view_complete() const;
  // view_complete(), and nothing is queued, loading or compiling.
  bool idle() const;
  // Safe to use from any thread, for as long as the holder likes.
  std::shared_ptr<const TerrainHeightQuery> heights() const { return heights_; }
  const QuadtreeLayout& layout() const { return layout_; }
  const PagerOptions& options() const { return options_; }
  // Loads the finest tile there is under (x, y) now, on the caller's thread, into the height
  // query only (neither drawn nor charged to the budget): a flight that starts at rest on the
  // ground needs the surface under its wheels before the first frame has paged anything. The
  // pager's own load of that tile replaces it later. Fails with the last tile's error.
  Status load_ground_under(double x_m, double y_m);

 private:
  struct Wanted {
    Urgency urgency;
    double score;
  };

  Result<LoadedTile> load_checked(const formats::TileKey& key) const;
  void deliver(LoadCompletion completion, double now_s);
  void report_slow_load(const LoadCompletion& completion);
  bool make_room(std::uint64_t bytes, Use use);
  void evict(const formats::TileKey& key);
  void promote_ready(double now_s);
  void select(const PagingFrame& frame);
  void want(std::span<const WantedTile> tiles, Urgency urgency);
  void mark_in_use(std::span<const formats::TileKey> keys, Use use, double now_s);
  void expire_reactive(double now_s);
  void sync_queue(double now_s);
  void track_late(std::span<const WantedTile> late, double now_s);
  void fill_stats();

  QuadtreeLayout layout_;
  std::shared_ptr<TileLoader> loader_;
  PagerOptions options_;
  RequestQueue queue_;
  ResidentSet residents_;
  std::shared_ptr<TerrainHeightQuery> heights_;
  std::unordered_map<formats::TileKey, Wanted, TileKeyHash> wanted_;
  std::unordered_map<formats::TileKey, double, TileKeyHash> late_since_s_;
  std::unordered_set<formats::TileKey, TileKeyHash> reported_slow_;  // once per tile
  std::vector<formats::TileKey> drawn_, admitted_, evicted_;
  std::vector<formats::TileKey> compiling_;  // resident, payload not ready yet
  std::uint64_t frame_ = 0;
  double mean_tile_bytes_ = 0;
  std::uint64_t tiles_admitted_ = 0;
  PagerStats stats_;
  std::unique_ptr<LoadExecutor> executor_;  // last: its workers stop before the rest goes
};

}  // namespace fvss::paging
