#include "pipeline/ingest/mosaic_surface.h"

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

}  // namespace

Result<HeightGrid> MosaicSurface::sample(const GridWindow& window) const {
  if (Status st = check_window(window); !st) return st.take_error();
  const std::size_t posts = static_cast<std::size_t>(window.columns) * window.rows;
  HeightGrid grid{window, std::vector<float>(posts, 0.0f)};
  // Per post: the best source so far (a valid one ends the search; then a filled one; then the
  // nearest one beyond which the post lies).
  std::vector<PostState> best_state(posts, PostState::kOutside);
  std::vector<float> best_outside(posts, INFINITY);
  std::vector<unsigned char> placed(posts, 0);
  SourcePosts from;
  std::size_t unresolved = posts;
  for (const auto& source : sources_) {
    if (Status st = source->sample(window, from); !st) return st.take_error();
    for (std::size_t k = 0; k < posts; ++k) {
      if (best_state[k] == PostState::kValid) continue;
      const PostState s = from.state[k];
      const bool better = s > best_state[k] || (s == PostState::kOutside && best_state[k] == PostState::kOutside &&
                                                from.outside_m[k] < best_outside[k]);
      if (!better) continue;
      grid.heights_m[k] = from.height_m[k];
      best_state[k] = s;
      best_outside[k] = from.outside_m[k];
      placed[k] = 1;
      if (s == PostState::kValid) --unresolved;
    }
    if (unresolved == 0) break;
  }
  for (std::size_t k = 0; k < posts; ++k)
    if (!placed[k] || !std::isfinite(grid.heights_m[k]))
      return Error{"a post of the window cannot be placed in any source's coordinate system"};
  return grid;
}

}  // namespace fvss::pipeline
