// An incremental Delaunay triangulation of points on an integer grid inside a square
// [0, size] x [0, size]: the geometric core of the greedy-insertion simplifier.
//
// Half-edge arrays in the style of Delaunator: half-edge e belongs to triangle e / 3 and runs
// from vertex triangles[e] to triangles[next(e)]; opposite[e] is the twin half-edge or -1 on
// the square's boundary. Boundary edges are never flipped, so the border polylines a tile
// inserts first stay exactly as given (they are what makes neighbours share their borders).
// Constrained edges (a feature's boundary: pipeline/mesh/conform_tin.h) are never flipped
// either, so the triangulation is then constrained Delaunay, and stays so as points are
// inserted; a constrained edge a point falls on is split into two constrained halves.
// Predicates are exact (64/128-bit integers), so the result is the same on every machine.
#pragma once

#include <cstdint>
#include <vector>

namespace fvss::pipeline::mesh {

struct TinPoint {
  std::int32_t u = 0;
  std::int32_t v = 0;
  double z = 0;
};

class DelaunayTin {
 public:
  // Starts with the square's 4 corners as two triangles. Precondition: size >= 1.
  DelaunayTin(std::int32_t size, double z_sw, double z_se, double z_ne, double z_nw);
  // A triangulation made elsewhere (counter-clockwise triangles covering the square, the
  // square's 4 corners among the points): its edges are linked here, and those listed in
  // `constrained` (one flag per half-edge, 3 per triangle) are kept from flips.
  DelaunayTin(std::int32_t size, std::vector<TinPoint> points, std::vector<std::int32_t> triangles,
              const std::vector<char>& constrained);

  // Inserts a point on the square's boundary (a border vertex), strictly between two existing
  // boundary vertices. Returns its vertex index.
  int insert_on_boundary(const TinPoint& p);
  // Inserts a point lying in triangle t (inside or on one of its edges, not on a vertex).
  int insert_in_triangle(int t, const TinPoint& p);

  int triangle_count() const { return static_cast<int>(triangles_.size() / 3); }
  const std::vector<TinPoint>& points() const { return points_; }
  const std::vector<std::int32_t>& triangles() const { return triangles_; }
  const TinPoint& corner(int t, int k) const { return points_[triangles_[3 * t + k]]; }
  // Whether half-edge 3 t + k (corner k to corner k + 1 of triangle t) is a constrained edge.
  bool constrained(int t, int k) const { return constrained_[static_cast<std::size_t>(3 * t + k)] != 0; }
  std::int32_t size() const { return size_; }
  // Triangles created or changed since the last call (each once, ascending), then cleared.
  std::vector<int> take_changed();

 private:
  int add_point(const TinPoint& p);
  int add_triangle();
  void set_triangle(int t, int a, int b, int c);
  // Twins e with an edge outside the triangles being rebuilt, which keeps its flag.
  void link(int e, int twin);
  // Twins two edges of the triangles being rebuilt, flagged alike.
  void link_inner(int e, int twin, char constrained);
  void split_edge(int e, int p);
  void legalize(int e);
  void mark(int t);

  std::int32_t size_;
  std::vector<TinPoint> points_;
  std::vector<std::int32_t> triangles_;
  std::vector<std::int32_t> opposite_;
  std::vector<char> constrained_;  // per half-edge; a pair of twins flagged alike
  std::vector<int> changed_;
  std::vector<char> changed_flag_;
  std::vector<int> pending_;  // legalize's explicit stack
};

// Twice the signed area of (a, b, c): > 0 counter-clockwise.
inline std::int64_t orient(const TinPoint& a, const TinPoint& b, const TinPoint& c) {
  return std::int64_t{b.u - a.u} * (c.v - a.v) - std::int64_t{b.v - a.v} * (c.u - a.u);
}

}  // namespace fvss::pipeline::mesh
