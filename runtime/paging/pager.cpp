#include "runtime/paging/pager.h"

#include <algorithm>
#include <cassert>
#include <chrono>
#include <cstdio>
#include <unordered_set>

#include "formats/tile_key.h"

namespace fvss::paging {
namespace {

double seconds_since(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

}  // namespace

Pager::Pager(QuadtreeLayout layout, std::shared_ptr<TileLoader> loader, PagerOptions options)
    : layout_(std::move(layout)), loader_(std::move(loader)), options_(std::move(options)),
      heights_(std::make_shared<TerrainHeightQuery>(layout_)) {
  assert(loader_ && options_.workers >= 1);
  if (!options_.warn) options_.warn = [](const std::string& line) { std::fprintf(stderr, "%s\n", line.c_str()); };
  LoadJob job = [this](const formats::TileKey& key) { return load_checked(key); };
  executor_ = options_.deterministic
                  ? make_modelled_executor(queue_, std::move(job), *options_.deterministic, options_.workers)
                  : make_threaded_executor(queue_, std::move(job), options_.workers);
  stats_.budget_bytes = options_.budget_bytes;
}

Pager::~Pager() = default;

const LoadedTile* Pager::tile(const formats::TileKey& key) const {
  const Resident* resident = residents_.find(key);
  return resident ? &resident->loaded : nullptr;
}

// On a worker thread: the layout is immutable and the loader thread-safe.
Result<LoadedTile> Pager::load_checked(const formats::TileKey& key) const {
  Result<LoadedTile> loaded = loader_->load(key);
  if (!loaded) return loaded;
  assert(loaded->tile && "a loader that succeeds returns a tile");
  const Status fits = layout_.check_tile(key, *loaded->tile);
  if (!fits) return Error{formats::tile_path(key) + ": " + fits.error()};
  if (options_.build_payload) loaded->payload = options_.build_payload(*loaded->tile);
  loaded->ground = std::make_shared<const formats::TileHeightField>(*loaded->tile);
  loaded->memory = tile_memory(*loaded->tile);
  loaded->header = std::make_shared<const formats::TileHeader>(*loaded->tile);
  loaded->tile.reset();
  return loaded;
}

Status Pager::load_ground_under(double x_m, double y_m) {
  std::string last;
  for (int level = layout_.finest_level(); level >= 0; --level) {
    const auto key = layout_.key_at(x_m, y_m, level);
    if (!key) return Error{"no tile covers the point (" + std::to_string(x_m) + ", " + std::to_string(y_m) + ") m"};
    auto loaded = load_checked(*key);
    if (loaded) {
      heights_->insert(*key, loaded->ground);
      return Ok{};
    }
    last = loaded.error();
  }
  return Error{last};
}

void Pager::update(const PagingFrame& frame) {
  const auto start = std::chrono::steady_clock::now();
  ++frame_;
  admitted_.clear();
  evicted_.clear();
  for (LoadCompletion& completion : executor_->collect(frame.time_s)) deliver(std::move(completion), frame.time_s);
  promote_ready(frame.time_s);
  select(frame);
  if (options_.policy == PagerPolicy::kReactive) expire_reactive(frame.time_s);
  sync_queue(frame.time_s);
  fill_stats();
  stats_.update_time_s = seconds_since(start);
}

void Pager::report_slow_load(const LoadCompletion& completion) {
  const formats::TileKey& key = completion.request.key;
  if (completion.load_time_s <= options_.slow_load_s || !reported_slow_.insert(key).second) return;
  char seconds[32];
  std::snprintf(seconds, sizeof seconds, "%.1f", completion.load_time_s);
  options_.warn("warning: tile " + formats::tile_path(key) + ": reading it took " + seconds +
                " s (slow storage; the coarser tile stayed on screen meanwhile)");
}

void Pager::deliver(LoadCompletion completion, double now_s) {
  const formats::TileKey key = completion.request.key;
  queue_.finish(key);
  if (!completion.result) {
    ++stats_.requests_failed;
    if (residents_.mark_failed(key))
      options_.warn("warning: tile " + completion.result.error() + " (the coarser tile stays on screen)");
    return;
  }
  report_slow_load(completion);
  assert(!residents_.find(key) && "the queue never holds a resident tile");
  const auto wanted = wanted_.find(key);
  const Use use = wanted == wanted_.end() ? Use::kUnused : use_of(wanted->second.urgency);
  // Stale: the views moved on, or the parent it hangs below was given up meanwhile.
  if (use == Use::kUnused || (key.level > 0 && !residents_.find(key.parent()))) {
    ++stats_.requests_cancelled;
    return;
  }
  LoadedTile loaded = std::move(completion.result).value();
  const std::uint64_t bytes = loaded.memory.total();
  if (!make_room(bytes, use)) {
    ++stats_.dropped_over_budget;
    return;
  }
  Resident resident;
  resident.children = child_keys(*loaded.header).value();  // checked by load_checked
  const formats::TileHeader& t = *loaded.header;
  resident.view = {t.min_height_m, t.max_height_m, t.measured_error_m, {}, static_cast<float>(t.post_spacing_m())};
  resident.requested_s = completion.request.issued_s;
  resident.use = use;
  resident.last_used_s = now_s;
  resident.last_used_frame = frame_;
  heights_->insert(key, loaded.ground);
  stats_.bytes_read += loaded.bytes_read;
  stats_.load_time_s.push_back(completion.load_time_s);
  ++stats_.requests_completed;
  ++tiles_admitted_;
  mean_tile_bytes_ += (static_cast<double>(bytes) - mean_tile_bytes_) / static_cast<double>(tiles_admitted_);
  resident.loaded = std::move(loaded);
  residents_.insert(key, std::move(resident));
  admitted_.push_back(key);
  compiling_.push_back(key);
  stats_.peak_bytes = std::max(stats_.peak_bytes, residents_.bytes());
}

// Evicts what is used less than the incoming tile until it fits. The one tile of overshoot the
// budget allows goes to a tile the current view needs: without it the view stays coarse.
bool Pager::make_room(std::uint64_t bytes, Use use) {
  const std::uint64_t budget = options_.budget_bytes;
  while (residents_.bytes() + bytes > budget) {
    const auto victim = residents_.eviction_candidate(use);
    if (!victim) break;
    evict(*victim);
  }
  if (residents_.bytes() + bytes <= budget) return true;
  return use == Use::kNeededNow && residents_.bytes() <= budget;
}

void Pager::evict(const formats::TileKey& key) {
  heights_->erase(key);
  residents_.erase(key);
  compiling_.erase(std::remove(compiling_.begin(), compiling_.end(), key), compiling_.end());
  evicted_.push_back(key);
  ++stats_.evictions;
}

void Pager::promote_ready(double now_s) {
  std::erase_if(compiling_, [&](const formats::TileKey& key) {
    Resident& resident = *residents_.find(key);
    if (resident.loaded.payload && !resident.loaded.payload->ready()) return false;
    resident.ready = true;
    stats_.load_latency_s.push_back(now_s - resident.requested_s);
    return true;
  });
}

void Pager::select(const PagingFrame& frame) {
  const auto start = std::chrono::steady_clock::now();
  wanted_.clear();
  residents_.clear_uses();
  const SelectionOptions& options = options_.selection;
  const Selection now = select_tiles(layout_, residents_, frame.camera, view_frustum(frame.camera), options);
  drawn_ = now.drawn;
  want(now.wanted, Urgency::kNeededNow);
  mark_in_use(now.in_use, Use::kNeededNow, frame.time_s);
  if (options_.policy == PagerPolicy::kPredictive) {
    for (const ViewCamera& camera : frame.predicted) {
      const Selection ahead = select_tiles(layout_, residents_, camera, view_frustum(camera), options);
      want(ahead.wanted, Urgency::kPredicted);
      mark_in_use(ahead.in_use, Use::kPredicted, frame.time_s);
    }
    const Frustum around_volume = box_around(frame.camera.position_m, options_.background_radius_m);
    const Selection around = select_tiles(layout_, residents_, frame.camera, around_volume, options);
    want(around.wanted, Urgency::kBackground);
    mark_in_use(around.in_use, Use::kBackground, frame.time_s);
  }
  // A loaded tile still compiling is protected as much as it is wanted.
  for (const auto& [key, wanted] : wanted_)
    if (Resident* resident = residents_.find(key)) resident->use = std::max(resident->use, use_of(wanted.urgency));
  track_late(now.wanted, frame.time_s);
  stats_.selection_time_s = seconds_since(start);
}

void Pager::want(std::span<const WantedTile> tiles, Urgency urgency) {
  for (const WantedTile& tile : tiles) {
    const auto [it, inserted] = wanted_.try_emplace(tile.key, Wanted{urgency, tile.pixel_error});
    if (inserted) continue;
    Wanted& w = it->second;
    if (urgency < w.urgency)
      w = {urgency, tile.pixel_error};
    else if (urgency == w.urgency)
      w.score = std::max(w.score, tile.pixel_error);
  }
}

void Pager::mark_in_use(std::span<const formats::TileKey> keys, Use use, double now_s) {
  for (const formats::TileKey& key : keys) {
    Resident& resident = *residents_.find(key);
    resident.use = std::max(resident.use, use);
    resident.last_used_s = now_s;
    resident.last_used_frame = frame_;
  }
}

void Pager::expire_reactive(double now_s) {
  while (residents_.size() > kReactiveMaxResidentTiles) {
    const auto victim = residents_.expired_candidate(frame_ - 1, now_s - kReactiveExpiryDelayS);
    if (!victim) break;
    evict(*victim);
  }
}

void Pager::sync_queue(double now_s) {
  std::vector<WantedLoad> loads;
  loads.reserve(wanted_.size());
  for (const auto& [key, wanted] : wanted_)
    if (!residents_.find(key)) loads.push_back({key, wanted.urgency, wanted.score});
  const RequestQueue::SyncCounts counts = queue_.sync(loads, now_s);
  stats_.requests_issued += counts.issued;
  stats_.requests_cancelled += counts.cancelled;
  // Only as many loads go to the workers as the budget could take when they arrive: reading a
  // tile only to drop it is wasted work. The estimate is the mean tile so far; a tile the view
  // needs may still take the one tile of overshoot when nothing else is on its way.
  if (tiles_admitted_ == 0) return;
  const double budget = static_cast<double>(options_.budget_bytes);
  const double in_flight = static_cast<double>(queue_.in_flight());
  for (int u = 0; u < kUrgencyCount; ++u) {
    const Urgency urgency = static_cast<Urgency>(u);
    const double kept = static_cast<double>(residents_.bytes() - residents_.bytes_used_below(use_of(urgency)));
    const double room = budget - kept - in_flight * mean_tile_bytes_;
    std::size_t count = room > 0 ? static_cast<std::size_t>(room / mean_tile_bytes_) : 0;
    if (urgency == Urgency::kNeededNow && count == 0 && kept <= budget && in_flight == 0) count = 1;
    queue_.set_dispatch_limit(urgency, count);
  }
}

void Pager::track_late(std::span<const WantedTile> late, double now_s) {
  std::unordered_set<formats::TileKey, TileKeyHash> late_now;
  for (const WantedTile& tile : late) {
    late_now.insert(tile.key);
    if (late_since_s_.try_emplace(tile.key, now_s).second) ++stats_.late_episodes;
  }
  for (auto it = late_since_s_.begin(); it != late_since_s_.end();) {
    if (late_now.count(it->first)) {
      ++it;
      continue;
    }
    const double duration = now_s - it->second;
    stats_.late_time_total_s += duration;
    stats_.late_time_max_s = std::max(stats_.late_time_max_s, duration);
    it = late_since_s_.erase(it);
  }
  stats_.late_tiles = late.size();
}

void Pager::fill_stats() {
  stats_.tiles_resident = residents_.size();
  stats_.tiles_compiling = compiling_.size();
  stats_.tiles_drawn = drawn_.size();
  stats_.cpu_bytes = residents_.cpu_bytes();
  stats_.gpu_bytes = residents_.gpu_bytes();
  for (int u = 0; u < kUrgencyCount; ++u) stats_.queued[u] = queue_.queued(static_cast<Urgency>(u));
  stats_.in_flight = queue_.in_flight();
}

void Pager::reset_statistics() {
  PagerStats fresh;
  fresh.budget_bytes = options_.budget_bytes;
  stats_ = fresh;
  late_since_s_.clear();
  fill_stats();
  stats_.peak_bytes = residents_.bytes();
}

bool Pager::view_complete() const { return stats_.late_tiles == 0; }

bool Pager::idle() const {
  return stats_.late_tiles == 0 && compiling_.empty() && queue_.in_flight() == 0 &&
         stats_.queued[0] + stats_.queued[1] + stats_.queued[2] == 0;
}

}  // namespace fvss::paging
