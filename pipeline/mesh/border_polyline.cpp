#include "pipeline/mesh/border_polyline.h"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <utility>

#include "pipeline/mesh/greedy_mesher.h"

namespace fvss::pipeline::mesh {
namespace {

struct Worst {
  int index = -1;
  double error = 0;
};

// The sample of (first, last) farthest from the chord between the two quantised endpoints,
// first found on ties; the endpoints themselves carry only their quantisation error.
Worst farthest(const std::vector<BorderPoint>& p, int first, int last, double step) {
  const double z0 = quantise_height(p[first].z, step), z1 = quantise_height(p[last].z, step);
  Worst worst;
  for (int i = first + 1; i < last; ++i) {
    const double t = (p[i].t - p[first].t) / (p[last].t - p[first].t);
    const double e = std::abs(static_cast<double>(p[i].z) - (z0 + (z1 - z0) * t));
    if (e > worst.error) worst = {i, e};
  }
  return worst;
}

}  // namespace

// Posts at t = 0, 1, 2, ...: the very arithmetic of the general case.
PolylineResult simplify_border(const std::vector<float>& samples_m, double budget_m, double height_step_m) {
  std::vector<BorderPoint> points(samples_m.size());
  for (std::size_t i = 0; i < points.size(); ++i) points[i] = {static_cast<double>(i), samples_m[i], static_cast<std::int32_t>(i)};
  return simplify_border(points, budget_m, height_step_m);
}

PolylineResult simplify_border(const std::vector<BorderPoint>& samples_m, double budget_m, double height_step_m) {
  assert(samples_m.size() >= 2);
  const int last = static_cast<int>(samples_m.size()) - 1;
  PolylineResult result;
  result.kept = {0, last};
  std::vector<std::pair<int, int>> pending{{0, last}};
  while (!pending.empty()) {
    const auto [a, b] = pending.back();
    pending.pop_back();
    const Worst w = farthest(samples_m, a, b, height_step_m);
    if (w.index < 0 || w.error <= budget_m) {
      result.max_error_m = std::max(result.max_error_m, w.error);
      continue;
    }
    result.kept.push_back(w.index);
    pending.push_back({a, w.index});
    pending.push_back({w.index, b});
  }
  for (int end : {0, last})
    result.max_error_m = std::max(result.max_error_m,
                                  std::abs(samples_m[end].z - quantise_height(samples_m[end].z, height_step_m)));
  std::sort(result.kept.begin(), result.kept.end());
  return result;
}

}  // namespace fvss::pipeline::mesh
