#include "pipeline/features/feature_surface.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>

namespace fvss::pipeline {
namespace {

// Crossing number of a ring for p (even-odd), with points on an edge counted by the caller.
bool inside_ring(const Ring& r, const formats::FramePoint& p) {
  bool in = false;
  for (std::size_t i = 0, j = r.size() - 1; i < r.size(); j = i++) {
    const auto& a = r[i];
    const auto& b = r[j];
    if (crosses(a, b, p.y_m) && p.x_m < crossing_x(a, b, p.y_m)) in = !in;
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
  axis_ = {first, last};
  axis_s_ = {0.0, length};
  const double ux = (last.x_m - first.x_m) / length, uy = (last.y_m - first.y_m) / length;
  std::vector<std::size_t> order(feature.profile.size());
  std::iota(order.begin(), order.end(), 0);
  std::vector<double> s(order.size());
  for (std::size_t i = 0; i < order.size(); ++i) {
    const auto& q = feature.profile[i].at;
    s[i] = (q.x_m - first.x_m) * ux + (q.y_m - first.y_m) * uy;
  }
  std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return s[a] < s[b]; });
  for (std::size_t i : order) {
    profile_s_.push_back(s[i]);
    profile_h_.push_back(feature.profile[i].elevation_m);
  }
}

FeatureSurface::FeatureSurface(const Feature& feature, const std::vector<ProfilePoint>& centreline, double band_m)
    : feature_(feature), level_m_(centreline.empty() ? 0.0 : centreline.front().elevation_m), band_m_(band_m) {
  double s = 0;
  for (std::size_t i = 0; i < centreline.size(); ++i) {
    if (i > 0) s += std::hypot(centreline[i].at.x_m - centreline[i - 1].at.x_m, centreline[i].at.y_m - centreline[i - 1].at.y_m);
    if (i > 0 && !(s > axis_s_.back())) continue;  // a repeated point adds nothing
    axis_.push_back(centreline[i].at);
    axis_s_.push_back(s);
    profile_s_.push_back(s);
    profile_h_.push_back(centreline[i].elevation_m);
  }
  if (axis_.size() < 2) {
    axis_.clear();
    axis_s_.clear();
    profile_s_.clear();
    profile_h_.clear();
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

// Squared distances, edges whose box lies farther than the best so far skipped: one square root
// a call, and about one full test an edge near the point.
double FeatureSurface::distance_to_edge(const formats::FramePoint& p) const {
  double best2 = std::numeric_limits<double>::infinity(), best = best2;
  for (const Ring& r : feature_.polygon)
    for (std::size_t i = 0, j = r.size() - 1; i < r.size(); j = i++) {
      const formats::FramePoint &a = r[j], &b = r[i];
      if (p.x_m < std::min(a.x_m, b.x_m) - best || p.x_m > std::max(a.x_m, b.x_m) + best ||
          p.y_m < std::min(a.y_m, b.y_m) - best || p.y_m > std::max(a.y_m, b.y_m) + best)
        continue;
      const double dx = b.x_m - a.x_m, dy = b.y_m - a.y_m, length2 = dx * dx + dy * dy;
      const double t = length2 > 0 ? std::clamp(((p.x_m - a.x_m) * dx + (p.y_m - a.y_m) * dy) / length2, 0.0, 1.0) : 0.0;
      const double ex = p.x_m - (a.x_m + t * dx), ey = p.y_m - (a.y_m + t * dy);
      if (const double d2 = ex * ex + ey * ey; d2 < best2) {
        best2 = d2;
        best = std::sqrt(d2);
      }
    }
  return best;
}

bool FeatureSurface::inside(const formats::FramePoint& p) const {
  if (feature_.polygon.empty() || !inside_ring(feature_.polygon[0], p)) return false;
  for (std::size_t h = 1; h < feature_.polygon.size(); ++h)
    if (inside_ring(feature_.polygon[h], p)) return false;
  return true;
}

// A line's (two axis points): the projection on it, extended. A polyline's: the nearest point's.
double FeatureSurface::axis_position_m(const formats::FramePoint& p) const {
  if (axis_.size() == 2) {
    const double length = axis_s_[1];
    return ((p.x_m - axis_[0].x_m) * (axis_[1].x_m - axis_[0].x_m) + (p.y_m - axis_[0].y_m) * (axis_[1].y_m - axis_[0].y_m)) /
           length;
  }
  double best_d2 = std::numeric_limits<double>::infinity(), best_s = 0;
  for (std::size_t i = 1; i < axis_.size(); ++i) {
    const auto& a = axis_[i - 1];
    const auto& b = axis_[i];
    const double dx = b.x_m - a.x_m, dy = b.y_m - a.y_m, length = axis_s_[i] - axis_s_[i - 1];
    const double t = std::clamp(((p.x_m - a.x_m) * dx + (p.y_m - a.y_m) * dy) / (length * length), 0.0, 1.0);
    const double ex = p.x_m - (a.x_m + t * dx), ey = p.y_m - (a.y_m + t * dy);
    if (const double d2 = ex * ex + ey * ey; d2 < best_d2) {
      best_d2 = d2;
      best_s = axis_s_[i - 1] + t * length;
    }
  }
  return best_s;
}

double FeatureSurface::rule_m(const formats::FramePoint& p) const {
  if (profile_s_.empty()) return level_m_;
  const double s = axis_position_m(p);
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
