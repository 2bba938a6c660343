#include "pipeline/features/feature_surface.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>

namespace fvss::pipeline {
namespace {

double segment_distance(const formats::FramePoint& p, const formats::FramePoint& a, const formats::FramePoint& b) {
  const double dx = b.x_m - a.x_m, dy = b.y_m - a.y_m;
  const double length2 = dx * dx + dy * dy;
  double t = length2 > 0 ? ((p.x_m - a.x_m) * dx + (p.y_m - a.y_m) * dy) / length2 : 0.0;
  t = std::clamp(t, 0.0, 1.0);
  return std::hypot(p.x_m - (a.x_m + t * dx), p.y_m - (a.y_m + t * dy));
}

// Crossing number of a ring for p (even-odd), with points on an edge counted by the caller.
bool inside_ring(const Ring& r, const formats::FramePoint& p) {
  bool in = false;
  for (std::size_t i = 0, j = r.size() - 1; i < r.size(); j = i++) {
    const auto& a = r[i];
    const auto& b = r[j];
    if ((a.y_m > p.y_m) != (b.y_m > p.y_m) &&
        p.x_m < (b.x_m - a.x_m) * (p.y_m - a.y_m) / (b.y_m - a.y_m) + a.x_m)
      in = !in;
  }
  return in;
}

}  // namespace

FeatureSurface::FeatureSurface(const Feature& feature, double level_m, double band_m)
    : feature_(feature), level_m_(feature.elevation_m.value_or(level_m)), band_m_(band_m) {
  if (feature.profile.size() < 2) return;
  const auto& first = feature.profile.front().at;
  const auto& last = feature.profile.back().at;
  const double length = std::hypot(last.x_m - first.x_m, last.y_m - first.y_m);
  if (!(length > 0)) return;
  axis_origin_ = first;
  axis_x_ = (last.x_m - first.x_m) / length;
  axis_y_ = (last.y_m - first.y_m) / length;
  std::vector<std::size_t> order(feature.profile.size());
  std::iota(order.begin(), order.end(), 0);
  std::vector<double> s(order.size());
  for (std::size_t i = 0; i < order.size(); ++i) {
    const auto& q = feature.profile[i].at;
    s[i] = (q.x_m - first.x_m) * axis_x_ + (q.y_m - first.y_m) * axis_y_;
  }
  std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return s[a] < s[b]; });
  for (std::size_t i : order) {
    profile_s_.push_back(s[i]);
    profile_h_.push_back(feature.profile[i].elevation_m);
  }
}

bool FeatureSurface::contains(const formats::FramePoint& p) const { return contains(p, distance_to_edge(p)); }

bool FeatureSurface::contains(const formats::FramePoint& p, double distance_to_edge_m) const {
  if (feature_.polygon.empty()) return false;
  if (distance_to_edge_m == 0) return true;
  if (!inside_ring(feature_.polygon[0], p)) return false;
  for (std::size_t h = 1; h < feature_.polygon.size(); ++h)
    if (inside_ring(feature_.polygon[h], p)) return false;
  return true;
}

double FeatureSurface::distance_to_edge(const formats::FramePoint& p) const {
  double best = std::numeric_limits<double>::infinity();
  for (const Ring& r : feature_.polygon)
    for (std::size_t i = 0, j = r.size() - 1; i < r.size(); j = i++) best = std::min(best, segment_distance(p, r[j], r[i]));
  return best;
}

double FeatureSurface::rule_m(const formats::FramePoint& p) const {
  if (profile_s_.empty()) return level_m_;
  const double s = (p.x_m - axis_origin_.x_m) * axis_x_ + (p.y_m - axis_origin_.y_m) * axis_y_;
  if (s <= profile_s_.front()) return profile_h_.front();
  if (s >= profile_s_.back()) return profile_h_.back();
  const std::size_t i = static_cast<std::size_t>(std::upper_bound(profile_s_.begin(), profile_s_.end(), s) -
                                                 profile_s_.begin()) - 1;
  const double t = (s - profile_s_[i]) / (profile_s_[i + 1] - profile_s_[i]);
  return profile_h_[i] + t * (profile_h_[i + 1] - profile_h_[i]);
}

double FeatureSurface::surface_m(const formats::FramePoint& p, double terrain_m) const {
  const double d = distance_to_edge(p);
  if (contains(p, d)) return rule_m(p);
  if (!(band_m_ > 0) || d >= band_m_) return terrain_m;
  const double u = d / band_m_;
  const double w = u * u * (3 - 2 * u);  // smoothstep: 0 and 1 with zero slope at both ends
  const double rule = rule_m(p);
  return rule + w * (terrain_m - rule);
}

}  // namespace fvss::pipeline
