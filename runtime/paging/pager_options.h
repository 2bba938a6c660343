// How a pager pages: its policy, its hard memory budget, its level-selection threshold, and
// whether loads run on threads or in modelled time.
#pragma once

#include <cstddef>
#include <cstdint>
#include <functional>
#include <optional>
#include <string>

#include "runtime/paging/load_executor.h"
#include "runtime/paging/selection.h"
#include "runtime/paging/tile_loader.h"

namespace fvss::paging {

enum class PagerPolicy {
  // Tiles needed now, then along the predicted path, then all around the aircraft; a tile stays
  // resident until the budget needs its room.
  kPredictive,
  // What the camera sees, nothing more, like OpenSceneGraph's DatabasePager with its defaults:
  // requests for the current frame only, and tiles unused for a frame and 0.1 s expire once more
  // than 300 are resident (osgDB/DatabasePager.cpp: _targetMaximumNumberOfPageLOD = 300,
  // expiryTime = now - 0.1, expiryFrame = frame - 1).
  kReactive,
};

inline constexpr std::size_t kReactiveMaxResidentTiles = 300;
inline constexpr double kReactiveExpiryDelayS = 0.1;

struct PagerOptions {
  PagerPolicy policy = PagerPolicy::kPredictive;
  // Resident tiles' CPU + estimated GPU bytes (tile_memory.h) never exceed this by more than the
  // one tile the current view needs most.
  std::uint64_t budget_bytes = std::uint64_t{512} << 20;
  SelectionOptions selection;
  int workers = 2;
  std::optional<LoadModel> deterministic;  // set: loads complete in modelled time
  double background_radius_m = 5000;       // predictive: the box around the aircraft
  // One line per tile that cannot be loaded, and per tile whose load took longer than
  // slow_load_s (storage that stalls: the tile is late, its parent drawn meanwhile); by default
  // printed on stderr. 5 s: a loader starved of CPU by llvmpipe's rendering took 1.7 s for a
  // tile in a hand-flown session on 2 cores; that is the machine, not the storage.
  std::function<void(const std::string&)> warn;
  double slow_load_s = 5.0;
  // The renderer's part of a tile, built on the worker once the tile passed the pager's checks;
  // empty: no renderer (headless).
  PayloadBuilder build_payload;
};

}  // namespace fvss::paging
