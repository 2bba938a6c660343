// Distances between triangle meshes, for the error bound of a level of detail. The recorded
// error of a simplified mesh is a proven upper bound of the two-sided Hausdorff distance: the
// distance to a surface is 1-Lipschitz, so over a triangle it exceeds its largest corner value
// by at most the triangle's circumradius-like reach (longest edge / sqrt(3)); triangles are
// split until that bound is within a tolerance of the largest distance found.
#pragma once

#include <array>
#include <cstdint>
#include <span>
#include <vector>

namespace fvss::pipeline {

// A triangle mesh (x, y, z float positions, triangle list) with a bounding-volume hierarchy
// over its triangles, for nearest-surface queries. Exact: the distance is the minimum over
// every triangle (subtrees are pruned only when their box is beyond the best found).
class SurfaceDistance {
 public:
  SurfaceDistance(std::span<const float> positions, std::span<const std::uint32_t> indices);
  // Distance from p to the nearest point of any triangle; +inf for a mesh without triangles.
  double distance(const std::array<double, 3>& p) const;
  // The same number, starting from triangle `near` (any value; the nearest found is left in
  // it): queries along a path pass it on and prune far more.
  double distance(const std::array<double, 3>& p, std::uint32_t& near) const;

 private:
  struct Node {
    std::array<double, 3> lo{}, hi{};
    std::uint32_t first = 0;  // leaf: its first triangle; inner: its left child (the right is next)
    std::uint32_t count = 0;  // triangles of a leaf; 0 for an inner node
  };
  std::vector<std::array<double, 3>> corners_;  // 3 per triangle, in leaf order
  std::vector<std::array<double, 3>> boxes_;    // each triangle's box (low, high corners)
  std::vector<Node> nodes_;
};

// Upper bound of the distance from every point of mesh `from` to mesh `to`. It exceeds
// max(largest distance found, floor_m) by at most `tolerance_m`: a caller that only needs the
// bound above a known value (the largest error of other meshes of the same level) passes it
// as the floor and the search refines nothing below it.
double directed_distance_bound(std::span<const float> from_positions, std::span<const std::uint32_t> from_indices,
                               const SurfaceDistance& to, double tolerance_m, double floor_m = 0);

// The two-sided bound between two meshes.
double hausdorff_bound(std::span<const float> a_positions, std::span<const std::uint32_t> a_indices,
                       std::span<const float> b_positions, std::span<const std::uint32_t> b_indices, double tolerance_m,
                       double floor_m = 0);

}  // namespace fvss::pipeline
