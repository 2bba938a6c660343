// Double-precision vectors, boxes and planes of the database frame (metres, x east, y north,
// z up): what level selection and culling compute with, without OpenSceneGraph.
#pragma once

#include <array>
#include <cmath>

namespace fvss::paging {

struct Vec3 {
  double x = 0, y = 0, z = 0;

  Vec3 operator+(const Vec3& o) const { return {x + o.x, y + o.y, z + o.z}; }
  Vec3 operator-(const Vec3& o) const { return {x - o.x, y - o.y, z - o.z}; }
  Vec3 operator*(double s) const { return {x * s, y * s, z * s}; }
  double dot(const Vec3& o) const { return x * o.x + y * o.y + z * o.z; }
  Vec3 cross(const Vec3& o) const { return {y * o.z - z * o.y, z * o.x - x * o.z, x * o.y - y * o.x}; }
  double length() const { return std::sqrt(dot(*this)); }
  // Precondition: length() > 0.
  Vec3 normalized() const { return *this * (1.0 / length()); }
};

struct Aabb {
  Vec3 min, max;

  // 0 inside the box.
  double distance_to(const Vec3& p) const {
    const auto gap = [](double v, double lo, double hi) { return v < lo ? lo - v : (v > hi ? v - hi : 0.0); };
    const Vec3 d{gap(p.x, min.x, max.x), gap(p.y, min.y, max.y), gap(p.z, min.z, max.z)};
    return d.length();
  }
};

// The half-space dot(normal, p) + offset >= 0.
struct Plane {
  Vec3 normal;
  double offset = 0;

  double signed_distance(const Vec3& p) const { return normal.dot(p) + offset; }
};

// A convex volume bounded by six inward-facing planes (a view frustum, or a box around the
// aircraft). The test is conservative: a box is rejected only when it lies wholly outside one
// plane, so nothing visible is ever culled.
struct Frustum {
  std::array<Plane, 6> planes;

  bool intersects(const Aabb& box) const {
    for (const Plane& plane : planes) {
      const Vec3 farthest{plane.normal.x >= 0 ? box.max.x : box.min.x,
                          plane.normal.y >= 0 ? box.max.y : box.min.y,
                          plane.normal.z >= 0 ? box.max.z : box.min.z};
      if (plane.signed_distance(farthest) < 0) return false;
    }
    return true;
  }
};

}  // namespace fvss::paging
