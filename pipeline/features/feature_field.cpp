#include "pipeline/features/feature_field.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>
#include <string>
#include <unordered_map>

#include "pipeline/features/feature_groups.h"

namespace fvss::pipeline {
namespace {

// Laid over each other in this order (see the top of the header).
int precedence(FeatureClass c) {
  switch (c) {
    case FeatureClass::kShore: return 0;
    case FeatureClass::kWater: return 1;
    case FeatureClass::kRiver: return 1;
    case FeatureClass::kApron: return 2;
    case FeatureClass::kTaxiway: return 3;
    case FeatureClass::kRunway: return 4;
  }
  return 0;
}

// Stable: features of one class keep the file's order (the later laid over the earlier).
std::vector<Feature> in_precedence_order(std::vector<Feature> features) {
  std::stable_sort(features.begin(), features.end(),
                   [](const Feature& a, const Feature& b) { return precedence(a.kind) < precedence(b.kind); });
  return features;
}

bool airfield(FeatureClass c) { return c == FeatureClass::kRunway || c == FeatureClass::kTaxiway || c == FeatureClass::kApron; }

// A river's centreline points no farther apart than this, so that its level follows the valley.
constexpr double kRiverStep_m = 250;

FrameBox box_of(const Feature& f, double margin_m) {
  FrameBox b{std::numeric_limits<double>::infinity(), std::numeric_limits<double>::infinity(),
             -std::numeric_limits<double>::infinity(), -std::numeric_limits<double>::infinity()};
  auto add = [&](const formats::FramePoint& p) {
    b.min_x_m = std::min(b.min_x_m, p.x_m - margin_m);
    b.min_y_m = std::min(b.min_y_m, p.y_m - margin_m);
    b.max_x_m = std::max(b.max_x_m, p.x_m + margin_m);
    b.max_y_m = std::max(b.max_y_m, p.y_m + margin_m);
  };
  for (const Ring& r : f.polygon)
    for (const auto& p : r) add(p);
  for (const auto& p : f.line) add(p);
  return b;
}

double ring_area_m2(const Ring& r) {
  double twice = 0;
  for (std::size_t i = 0, j = r.size() - 1; i < r.size(); j = i++) twice += r[j].x_m * r[i].y_m - r[i].x_m * r[j].y_m;
  return twice / 2;  // > 0 for an outer ring, < 0 for a hole (the reader orients them so)
}

// The posts of a box, as a block (the box clamped to the grid's placement).
struct PostWindow {
  std::int64_t c0 = 0, r0 = 0, c1 = -1, r1 = -1;
  int columns() const { return static_cast<int>(c1 - c0 + 1); }
  int rows() const { return static_cast<int>(r1 - r0 + 1); }
};

// Clipped to the stored grid: beyond it reads are clamped to its edge (sample_grid.h), and a
// feature hanging over the edge must not change the edge's posts from outside.
PostWindow window_of(const FrameBox& b, const GridPlacement& g) {
  auto index = [&](double offset_m, bool up) {
    const double k = offset_m / g.spacing_m;
    return static_cast<std::int64_t>(std::clamp(up ? std::ceil(k) : std::floor(k), -1.0, 9.0e15));
  };
  return {std::max<std::int64_t>(index(b.min_x_m - g.origin_x_m, true), 0),
          std::max<std::int64_t>(index(b.min_y_m - g.origin_y_m, true), 0),
          std::min<std::int64_t>(index(b.max_x_m - g.origin_x_m, false), g.columns - 1),
          std::min<std::int64_t>(index(b.max_y_m - g.origin_y_m, false), g.rows - 1)};
}

Result<SampleBlock> read_window(const SampleGrid& grid, PostWindow w) {
  if (w.c1 < w.c0 || w.r1 < w.r0) return SampleBlock{w.c0, w.r0, 0, 0, {}};
  if (static_cast<double>(w.columns()) * w.rows() > 4.0e8)
    return Error{"a feature spans " + std::to_string(w.columns()) + " x " + std::to_string(w.rows()) +
                 " posts: too large to level (split it)"};
  return read_block(grid, w.c0, w.r0, w.columns(), w.rows());
}

// A feature's level where it has none of its own (see the top of the header).
Result<double> level_under(const Feature& f, const SampleGrid& terrain, const GridPlacement& g) {
  const FeatureSurface outline(f, 0, 0);
  const bool shore = !airfield(f.kind);
  auto block = read_window(terrain, window_of(box_of(f, shore ? g.spacing_m : 0), g));
  if (!block) return block.take_error();
  double sum = 0, lowest = std::numeric_limits<double>::infinity();
  std::uint64_t count = 0;
  for (std::int64_t r = block->first_row; r < block->first_row + block->rows; ++r)
    for (std::int64_t c = block->first_column; c < block->first_column + block->columns; ++c) {
      const formats::FramePoint p = g.at(c, r);
      const double d = outline.distance_to_edge(p);
      const bool inside = outline.contains(p, d);
      const double z = block->at(c, r);
      if (!shore && inside) {
        sum += z;
        ++count;
      }
      if (shore && !inside && d <= g.spacing_m) lowest = std::min(lowest, z);
    }
  if (!shore && count > 0) return sum / static_cast<double>(count);
  if (shore && std::isfinite(lowest)) return lowest;
  // Smaller than a post cell: the terrain at its first point.
  const formats::FramePoint p = f.polygon.empty() ? f.line.front() : f.polygon.front().front();
  return terrain_height_m(terrain, g, p);
}

// A river line's level at points every kRiverStep_m along it: its lowest post within its half
// width (and a spacing), then held from the higher end down, so that the water never climbs.
Result<std::vector<ProfilePoint>> river_centreline(const Feature& f, const SampleGrid& terrain, const GridPlacement& g) {
  std::vector<formats::FramePoint> points;
  for (std::size_t i = 0; i < f.line.size(); ++i) {
    if (i == 0) {
      points.push_back(f.line[0]);
      continue;
    }
    const auto& a = f.line[i - 1];
    const auto& b = f.line[i];
    const int steps = std::max(1, static_cast<int>(std::ceil(std::hypot(b.x_m - a.x_m, b.y_m - a.y_m) / kRiverStep_m)));
    for (int k = 1; k <= steps; ++k) {
      const double t = static_cast<double>(k) / steps;
      points.push_back({a.x_m + t * (b.x_m - a.x_m), a.y_m + t * (b.y_m - a.y_m)});
    }
  }
  const double reach_m = f.width_m.value_or(0) / 2 + g.spacing_m;
  std::vector<ProfilePoint> out;
  for (const auto& p : points) {
    auto block = read_window(terrain, window_of({p.x_m - reach_m, p.y_m - reach_m, p.x_m + reach_m, p.y_m + reach_m}, g));
    if (!block) return block.take_error();
    double lowest = std::numeric_limits<double>::infinity();
    for (std::int64_t r = block->first_row; r < block->first_row + block->rows; ++r)
      for (std::int64_t c = block->first_column; c < block->first_column + block->columns; ++c) {
        const formats::FramePoint q = g.at(c, r);
        if (std::hypot(q.x_m - p.x_m, q.y_m - p.y_m) <= reach_m) lowest = std::min(lowest, static_cast<double>(block->at(c, r)));
      }
    if (!std::isfinite(lowest)) {
      auto z = terrain_height_m(terrain, g, p);
      if (!z) return z.take_error();
      lowest = *z;
    }
    out.push_back({p, lowest});
  }
  const bool falls = out.front().elevation_m >= out.back().elevation_m;  // the higher end is upstream
  if (!falls) std::reverse(out.begin(), out.end());
  for (std::size_t i = 1; i < out.size(); ++i) out[i].elevation_m = std::min(out[i].elevation_m, out[i - 1].elevation_m);
  return out;
}

}  // namespace

Result<double> terrain_height_m(const SampleGrid& terrain, const GridPlacement& g, const formats::FramePoint& p) {
  const double fu = (p.x_m - g.origin_x_m) / g.spacing_m, fv = (p.y_m - g.origin_y_m) / g.spacing_m;
  const std::int64_t c = std::max<std::int64_t>(0, static_cast<std::int64_t>(std::floor(fu)));
  const std::int64_t r = std::max<std::int64_t>(0, static_cast<std::int64_t>(std::floor(fv)));
  auto block = read_block(terrain, c, r, 2, 2);
  if (!block) return block.take_error();
  const double tu = std::clamp(fu - static_cast<double>(c), 0.0, 1.0), tv = std::clamp(fv - static_cast<double>(r), 0.0, 1.0);
  const double south = block->at(c, r) + tu * (block->at(c + 1, r) - block->at(c, r));
  const double north = block->at(c, r + 1) + tu * (block->at(c + 1, r + 1) - block->at(c, r + 1));
  return south + tv * (north - south);
}

namespace {

// A feature's given heights moved as a whole to the terrain's level under it (see the header);
// returns the shift. Its own level: its elevation, or its profile's mean height.
Result<double> fit_to_terrain(Feature& f, const SampleGrid& terrain, const GridPlacement& g) {
  auto level = level_under(f, terrain, g);
  if (!level) return level.take_error();
  double own = f.elevation_m.value_or(0);
  if (!f.elevation_m) {
    own = 0;
    for (const ProfilePoint& p : f.profile) own += p.elevation_m;
    own /= static_cast<double>(f.profile.size());
  }
  const double shift = *level - own;
  if (f.elevation_m) *f.elevation_m += shift;
  for (ProfilePoint& p : f.profile) p.elevation_m += shift;
  return shift;
}

}  // namespace

namespace {

// What one feature needs from the terrain before its surface can be made: computed for every
// feature at once (each reads the terrain and changes only its own feature).
struct FeatureLevels {
  std::optional<Error> error;
  double shift_m = 0;                      // fit_to_terrain's move
  std::vector<ProfilePoint> centreline;    // a river line's
  std::optional<double> level_m;           // a polygon's without heights of its own
};

FeatureLevels levels_of(Feature& f, const SampleGrid& terrain, const GridPlacement& placement, FeatureHeights heights) {
  FeatureLevels out;
  const bool given = f.elevation_m || f.profile.size() >= 2;
  if (heights == FeatureHeights::kFitToTerrain && given && f.kind != FeatureClass::kShore && f.kind != FeatureClass::kRiver) {
    auto shift = fit_to_terrain(f, terrain, placement);
    if (!shift) return {shift.take_error(), 0, {}, {}};
    out.shift_m = *shift;
  }
  if (f.kind == FeatureClass::kRiver && f.line.size() >= 2) {
    auto centreline = river_centreline(f, terrain, placement);
    if (!centreline) return {centreline.take_error(), 0, {}, {}};
    out.centreline = std::move(*centreline);
  } else if (!(f.kind == FeatureClass::kShore || f.elevation_m || f.profile.size() >= 2)) {
    auto level = level_under(f, terrain, placement);
    if (!level) return {level.take_error(), 0, {}, {}};
    out.level_m = *level;
  }
  return out;
}

}  // namespace

Result<FeatureField> FeatureField::make(const FeatureSet& set, const SampleGrid& terrain, const GridPlacement& placement,
                                        double band_m, FeatureHeights heights) {
  if (!(band_m >= 0) || !std::isfinite(band_m)) return Error{"the feature band must be 0 m or more"};
  FeatureField field;
  field.band_m_ = band_m;
  field.features_ = in_precedence_order(set.features);
  std::vector<FeatureLevels> levels(field.features_.size());
  on_every_core(levels.size(), [&](std::size_t k) { levels[k] = levels_of(field.features_[k], terrain, placement, heights); });
  for (std::size_t k = 0; k < field.features_.size(); ++k) {  // the first feature at fault, whatever the threads
    const Feature& f = field.features_[k];
    FeatureLevels& l = levels[k];
    if (l.error) return Error{set.source + ": feature '" + f.name + "': " + l.error->message};
    field.change_.max_shift_m = std::max(field.change_.max_shift_m, std::abs(l.shift_m));
    if (f.kind == FeatureClass::kRiver && f.line.size() >= 2) field.surfaces_.emplace_back(f, l.centreline, band_m);
    else field.surfaces_.emplace_back(f, l.level_m.value_or(0.0), band_m);
    field.reach_.push_back(box_of(f, f.polygon.empty() ? 0 : band_m));
    for (std::size_t r = 0; r < f.polygon.size(); ++r) field.change_.area_m2 += ring_area_m2(f.polygon[r]);
  }
  field.change_.features = field.features_.size();
  field.index();
  if (Status st = field.rasterise(terrain, placement); !st) return Error{set.source + ": " + st.error()};
  return field;
}

namespace {

// Where one row of posts meets a polygon feature: the spans inside it (even-odd over all its
// rings, so holes are outside) and the stretches within the band of an edge, each widened by
// the band, so a post in neither is beyond the band for certain and a post in a span but not
// near an edge is inside for certain. This keeps the exact distance (over every edge) to the
// few posts along the outline: a 40 km river's box holds a million posts, its outline 20,000.
struct RowCover {
  std::vector<double> crossings;                   // sorted: inside between pairs
  std::vector<std::pair<double, double>> bands;    // sorted by start, merged
  bool inside(double x) const {
    return (std::upper_bound(crossings.begin(), crossings.end(), x) - crossings.begin()) % 2 == 1;
  }
  bool near(double x) const {
    auto it = std::upper_bound(bands.begin(), bands.end(), std::pair<double, double>{x, INFINITY});
    return it != bands.begin() && std::prev(it)->second >= x;
  }
};

RowCover row_cover(const Feature& f, double y, double band_m) {
  RowCover out;
  const double reach = band_m + 1e-6;  // a post on an edge is near it, whatever the band
  for (const Ring& ring : f.polygon)
    for (std::size_t i = 0, j = ring.size() - 1; i < ring.size(); j = i++) {
      const formats::FramePoint &a = ring[j], &b = ring[i];
      if ((a.y_m > y) != (b.y_m > y)) out.crossings.push_back(a.x_m + (y - a.y_m) * (b.x_m - a.x_m) / (b.y_m - a.y_m));
      if (y < std::min(a.y_m, b.y_m) - reach || y > std::max(a.y_m, b.y_m) + reach) continue;
      // The part of the edge within `reach` of the row, widened by `reach` each way.
      double t0 = 0, t1 = 1;
      if (a.y_m != b.y_m) {
        t0 = std::clamp((y - reach - a.y_m) / (b.y_m - a.y_m), 0.0, 1.0);
        t1 = std::clamp((y + reach - a.y_m) / (b.y_m - a.y_m), 0.0, 1.0);
      }
      const double x0 = a.x_m + t0 * (b.x_m - a.x_m), x1 = a.x_m + t1 * (b.x_m - a.x_m);
      out.bands.push_back({std::min(x0, x1) - reach, std::max(x0, x1) + reach});
    }
  std::sort(out.crossings.begin(), out.crossings.end());
  std::sort(out.bands.begin(), out.bands.end());
  std::vector<std::pair<double, double>> merged;
  for (const auto& b : out.bands) {
    if (!merged.empty() && b.first <= merged.back().second) merged.back().second = std::max(merged.back().second, b.second);
    else merged.push_back(b);
  }
  out.bands = std::move(merged);
  return out;
}

// The columns of a row worth visiting, within [first, last]: those of the stretches near an
// edge and the spans inside, a column to spare each side (every post is still judged by the
// cover itself). A long feature's box holds many more posts than its outline and inside.
std::vector<std::pair<std::int64_t, std::int64_t>> columns_to_visit(const RowCover& cover, const GridPlacement& g,
                                                                   std::int64_t first, std::int64_t last) {
  std::vector<std::pair<double, double>> spans = cover.bands;
  const std::vector<double>& x = cover.crossings;
  for (std::size_t i = 0; i < x.size(); i += 2) spans.push_back({x[i], i + 1 < x.size() ? x[i + 1] : INFINITY});
  std::sort(spans.begin(), spans.end());
  std::vector<std::pair<std::int64_t, std::int64_t>> out;
  for (const auto& [x0, x1] : spans) {
    const double k0 = std::floor((x0 - g.origin_x_m) / g.spacing_m) - 1, k1 = std::ceil((x1 - g.origin_x_m) / g.spacing_m) + 1;
    std::int64_t c0 = std::max(first, static_cast<std::int64_t>(std::clamp(k0, -1.0, 9.0e15)));
    const std::int64_t c1 = std::min(last, static_cast<std::int64_t>(std::clamp(k1, -1.0, 9.0e15)));
    if (!out.empty()) c0 = std::max(c0, out.back().second + 1);
    if (c0 > c1) continue;
    if (!out.empty() && c0 == out.back().second + 1) out.back().second = c1;
    else out.push_back({c0, c1});
  }
  return out;
}

using ChangedPosts = std::unordered_map<std::int64_t, std::pair<float, float>>;  // post r * columns + c -> (terrain, now)

// One feature over what the features before it made of the posts in its reach.
Status rasterise_one(const FeatureSurface& s, const FrameBox& reach, double band_m, const SampleGrid& terrain,
                     const GridPlacement& g, ChangedPosts& changed) {
  auto block = read_window(terrain, window_of(reach, g));
  if (!block) return block.take_error();
  for (std::int64_t r = block->first_row; r < block->first_row + block->rows; ++r) {
    const RowCover cover = row_cover(s.feature(), g.at(0, r).y_m, band_m);
    for (const auto& [c0, c1] : columns_to_visit(cover, g, block->first_column, block->first_column + block->columns - 1))
      for (std::int64_t c = c0; c <= c1; ++c) {
        const formats::FramePoint p = g.at(c, r);
        const bool near = cover.near(p.x_m), inside = cover.inside(p.x_m);
        if (!near && !inside) continue;  // beyond the band
        if (near) {
          const double d = s.distance_to_edge(p);
          if (d >= band_m && !s.contains(p, d)) continue;
        }
        auto [at, fresh] = changed.try_emplace(r * g.columns + c, block->at(c, r), block->at(c, r));
        // Near an edge the exact blend; well inside, the rule (what surface_m gives there).
        at->second.second = static_cast<float>(near ? s.surface_m(p, at->second.second) : s.rule_m(p));
      }
  }
  return Ok{};
}

}  // namespace

// Every post in some feature's reach, in precedence order, each feature over what the ones
// before it made. Posts beyond the grid's edge are left out: reads clamp to the edge, and a
// feature there must not change the edge's posts twice. Features whose reaches do not meet
// change no post in common, so such groups are done on every core, each in precedence order.
// The posts are hashed (a tree of the benchmark's 190,000 cost half of this step), then put in
// row order once.
Status FeatureField::rasterise(const SampleGrid& terrain, const GridPlacement& g) {
  std::vector<FrameBox> boxes = reach_;
  for (std::size_t k = 0; k < boxes.size(); ++k)
    if (surfaces_[k].feature().polygon.empty()) boxes[k] = {1, 1, 0, 0};  // no surface: in no group
  const std::vector<std::vector<int>> groups = groups_of(boxes, 0);
  std::vector<ChangedPosts> changed(groups.size());
  std::vector<Status> status(surfaces_.size(), Ok{});  // by feature: the first at fault is reported
  on_every_core(groups.size(), [&](std::size_t i) {
    for (int k : groups[i]) {
      const auto u = static_cast<std::size_t>(k);
      if (!(status[u] = rasterise_one(surfaces_[u], reach_[u], band_m_, terrain, g, changed[i]))) return;
    }
  });
  for (Status& st : status)
    if (!st) return st;
  std::vector<std::pair<std::int64_t, std::pair<float, float>>> all;
  for (const ChangedPosts& c : changed) all.insert(all.end(), c.begin(), c.end());
  std::sort(all.begin(), all.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
  posts_.clear();
  posts_.reserve(all.size());
  change_.min_height_m = std::numeric_limits<double>::infinity();
  change_.max_height_m = -std::numeric_limits<double>::infinity();
  for (const auto& [post, z] : all) {
    posts_.push_back({post / g.columns, post % g.columns, z.second});
    change_.max_cut_m = std::max(change_.max_cut_m, static_cast<double>(z.first) - z.second);
    change_.max_fill_m = std::max(change_.max_fill_m, static_cast<double>(z.second) - z.first);
    change_.min_height_m = std::min(change_.min_height_m, static_cast<double>(z.second));
    change_.max_height_m = std::max(change_.max_height_m, static_cast<double>(z.second));
  }
  change_.posts = posts_.size();
  if (posts_.empty()) change_.min_height_m = change_.max_height_m = 0;
  row_first_.clear();
  if (!posts_.empty()) {
    first_row_ = posts_.front().row;
    row_first_.assign(static_cast<std::size_t>(posts_.back().row - first_row_ + 2), 0);
    for (const ChangedPost& p : posts_) ++row_first_[static_cast<std::size_t>(p.row - first_row_ + 1)];
    for (std::size_t r = 1; r < row_first_.size(); ++r) row_first_[r] += row_first_[r - 1];
  }
  return Ok{};
}

std::pair<std::size_t, std::size_t> FeatureField::changed_in_row(std::int64_t row) const {
  if (row_first_.empty() || row < first_row_ || row - first_row_ + 1 >= static_cast<std::int64_t>(row_first_.size()))
    return {0, 0};
  const auto r = static_cast<std::size_t>(row - first_row_);
  return {row_first_[r], row_first_[r + 1]};
}

FeatureField FeatureField::outlines(const FeatureSet& set, double band_m) {
  FeatureField field;
  field.band_m_ = band_m;
  field.features_ = in_precedence_order(set.features);
  for (const Feature& f : field.features_) {
    field.surfaces_.emplace_back(f, 0.0, band_m);
    field.reach_.push_back(box_of(f, f.polygon.empty() ? 0 : band_m));
  }
  field.change_.features = field.features_.size();
  field.index();
  return field;
}

// Buckets of about the features' typical size, at most ~1M of them.
void FeatureField::index() {
  if (reach_.empty()) return;
  all_ = reach_.front();
  double typical = 0;
  for (const FrameBox& b : reach_) {
    all_ = {std::min(all_.min_x_m, b.min_x_m), std::min(all_.min_y_m, b.min_y_m), std::max(all_.max_x_m, b.max_x_m),
            std::max(all_.max_y_m, b.max_y_m)};
    typical += std::max(b.max_x_m - b.min_x_m, b.max_y_m - b.min_y_m);
  }
  typical /= static_cast<double>(reach_.size());
  const double span = std::max(all_.max_x_m - all_.min_x_m, all_.max_y_m - all_.min_y_m);
  bucket_m_ = std::max({typical, span / 1000, 1.0});
  buckets_x_ = static_cast<std::int64_t>((all_.max_x_m - all_.min_x_m) / bucket_m_) + 1;
  buckets_y_ = static_cast<std::int64_t>((all_.max_y_m - all_.min_y_m) / bucket_m_) + 1;
  buckets_.assign(static_cast<std::size_t>(buckets_x_ * buckets_y_), {});
  for (std::size_t k = 0; k < reach_.size(); ++k) {
    const FrameBox& b = reach_[k];
    const auto x0 = static_cast<std::int64_t>((b.min_x_m - all_.min_x_m) / bucket_m_);
    const auto x1 = static_cast<std::int64_t>((b.max_x_m - all_.min_x_m) / bucket_m_);
    const auto y0 = static_cast<std::int64_t>((b.min_y_m - all_.min_y_m) / bucket_m_);
    const auto y1 = static_cast<std::int64_t>((b.max_y_m - all_.min_y_m) / bucket_m_);
    for (std::int64_t y = y0; y <= y1; ++y)
      for (std::int64_t x = x0; x <= x1; ++x) buckets_[static_cast<std::size_t>(y * buckets_x_ + x)].push_back(static_cast<int>(k));
  }
}

std::vector<int> FeatureField::features_meeting(const FrameBox& box) const {
  std::vector<int> out;
  if (buckets_.empty() || !box.meets(all_)) return out;
  auto clamp_x = [&](double x) { return std::clamp<std::int64_t>(static_cast<std::int64_t>((x - all_.min_x_m) / bucket_m_), 0, buckets_x_ - 1); };
  auto clamp_y = [&](double y) { return std::clamp<std::int64_t>(static_cast<std::int64_t>((y - all_.min_y_m) / bucket_m_), 0, buckets_y_ - 1); };
  for (std::int64_t y = clamp_y(box.min_y_m); y <= clamp_y(box.max_y_m); ++y)
    for (std::int64_t x = clamp_x(box.min_x_m); x <= clamp_x(box.max_x_m); ++x)
      for (int k : buckets_[static_cast<std::size_t>(y * buckets_x_ + x)])
        if (reach_[static_cast<std::size_t>(k)].meets(box)) out.push_back(k);
  std::sort(out.begin(), out.end());  // precedence order, each once
  out.erase(std::unique(out.begin(), out.end()), out.end());
  return out;
}

double FeatureField::height_m(const formats::FramePoint& p, double terrain_m, const std::vector<int>& meeting) const {
  double z = terrain_m;
  const FrameBox at{p.x_m, p.y_m, p.x_m, p.y_m};
  for (int k : meeting)
    if (reach_[static_cast<std::size_t>(k)].meets(at)) z = surfaces_[static_cast<std::size_t>(k)].surface_m(p, z);
  return z;
}

double FeatureField::height_m(const formats::FramePoint& p, double terrain_m) const {
  return height_m(p, terrain_m, features_meeting({p.x_m, p.y_m, p.x_m, p.y_m}));
}

bool FeatureField::reaches(const formats::FramePoint& p, const std::vector<int>& meeting) const {
  const FrameBox at{p.x_m, p.y_m, p.x_m, p.y_m};
  for (int k : meeting) {
    if (!reach_[static_cast<std::size_t>(k)].meets(at)) continue;
    const FeatureSurface& s = surfaces_[static_cast<std::size_t>(k)];
    if (s.feature().polygon.empty()) continue;
    const double d = s.distance_to_edge(p);
    if (d < band_m_ || s.contains(p, d)) return true;
  }
  return false;
}

bool FeatureField::reaches(const formats::FramePoint& p) const {
  if (buckets_.empty() || !FrameBox{p.x_m, p.y_m, p.x_m, p.y_m}.meets(all_)) return false;
  const auto x = std::clamp<std::int64_t>(static_cast<std::int64_t>((p.x_m - all_.min_x_m) / bucket_m_), 0, buckets_x_ - 1);
  const auto y = std::clamp<std::int64_t>(static_cast<std::int64_t>((p.y_m - all_.min_y_m) / bucket_m_), 0, buckets_y_ - 1);
  return reaches(p, buckets_[static_cast<std::size_t>(y * buckets_x_ + x)]);
}

Status FeaturedGrid::read(SampleBlock& block) const {
  if (Status s = terrain_.read(block); !s) return s;
  const auto& posts = field_.changed_posts();
  for (int r = 0; r < block.rows; ++r) {
    const std::int64_t row = block.first_row + r, end_column = block.first_column + block.columns;
    const auto [first, end] = field_.changed_in_row(row);
    const auto row_end = posts.begin() + static_cast<std::ptrdiff_t>(end);
    auto it = std::lower_bound(posts.begin() + static_cast<std::ptrdiff_t>(first), row_end, block.first_column,
                               [](const FeatureField::ChangedPost& p, std::int64_t column) { return p.column < column; });
    for (; it != row_end && it->column < end_column; ++it)
      block.heights_m[static_cast<std::size_t>(r) * static_cast<std::size_t>(block.columns) +
                      static_cast<std::size_t>(it->column - block.first_column)] = it->z;
  }
  return Ok{};
}

}  // namespace fvss::pipeline
