#include "pipeline/ingest/mosaic_surface.h"

#include <algorithm>
#include <cmath>
#include <string>

namespace fvss::pipeline {
namespace {

Status check_window(const GridWindow& w) {
  if (w.columns < 1 || w.rows < 1) return Error{"a grid window needs at least one post"};
  if (!(std::isfinite(w.spacing_m) && w.spacing_m > 0)) return Error{"a grid window needs a positive post spacing"};
  if (!(std::isfinite(w.min_x_m) && std::isfinite(w.min_y_m))) return Error{"a grid window needs a finite origin"};
  if (static_cast<long long>(w.columns) * w.rows > kMaxWindowPosts)
    return Error{"a grid window of " + std::to_string(w.columns) + " x " + std::to_string(w.rows) +
                 " posts is too large: ask for it in pieces"};
  return Ok{};
}

Result<HeightGrid> finished(HeightGrid grid) {
  for (float h : grid.heights_m)
    if (!std::isfinite(h)) return Error{"a post of the window cannot be placed in any source's coordinate system"};
  return grid;
}

}  // namespace

Result<HeightGrid> MosaicSurface::sample(const GridWindow& window) const { return combine(window, nullptr); }

Result<HeightGrid> MosaicSurface::sample_covered(const GridWindow& window, std::vector<std::uint8_t>& covered) const {
  return combine(window, &covered);
}

Result<HeightGrid> MosaicSurface::combine(const GridWindow& window, std::vector<std::uint8_t>* covered) const {
  if (Status st = check_window(window); !st) return st.take_error();
  const std::size_t posts = static_cast<std::size_t>(window.columns) * window.rows;
  HeightGrid grid{window, std::vector<float>(posts)};
  if (sources_.size() == 1) {  // one source: every post is its, whatever its state
    if (covered) covered->resize(posts);
    if (Status st = sources_.front()->sample(window, {grid.heights_m.data(), nullptr, nullptr,
                                                      covered ? covered->data() : nullptr});
        !st)
      return st.take_error();
    return finished(std::move(grid));
  }
  // Per post: the best source so far (a valid one ends the search; then a filled one; then the
  // nearest one beyond which the post lies).
  std::vector<PostState> best_state(posts, PostState::kOutside), state(posts);
  std::vector<float> best_outside(posts, INFINITY), outside(posts), height(posts);
  std::fill(grid.heights_m.begin(), grid.heights_m.end(), NAN);
  std::size_t unresolved = posts;
  for (const auto& source : sources_) {
    if (Status st = source->sample(window, {height.data(), state.data(), outside.data()}); !st) return st.take_error();
    for (std::size_t k = 0; k < posts; ++k) {
      if (best_state[k] == PostState::kValid || std::isnan(height[k])) continue;
      const PostState s = state[k];
      const bool better = s > best_state[k] || std::isnan(grid.heights_m[k]) ||
                          (s == PostState::kOutside && best_state[k] == PostState::kOutside && outside[k] < best_outside[k]);
      if (!better) continue;
      grid.heights_m[k] = height[k];
      best_state[k] = s;
      best_outside[k] = outside[k];
      if (s == PostState::kValid) --unresolved;
    }
    if (unresolved == 0) break;
  }
  if (covered) {
    covered->resize(posts);
    for (std::size_t k = 0; k < posts; ++k) (*covered)[k] = best_state[k] != PostState::kOutside;
  }
  return finished(std::move(grid));
}

}  // namespace fvss::pipeline
