#include "pipeline/mesh/conform_tin.h"

#include <CGAL/Constrained_Delaunay_triangulation_2.h>
#include <CGAL/Constrained_triangulation_face_base_2.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Triangulation_vertex_base_with_info_2.h>

#include <cstdio>
#include <string>
#include <utility>

namespace fvss::pipeline::mesh {
namespace {

// Lattice coordinates are integers below 2^26: exact as doubles, and the predicates of the
// kernel are exact, so no construction is ever needed for non-crossing segments; the tag makes
// CGAL throw rather than construct an intersection point if two segments do cross.
using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using VertexBase = CGAL::Triangulation_vertex_base_with_info_2<int, Kernel>;
using FaceBase = CGAL::Constrained_triangulation_face_base_2<Kernel>;
using Structure = CGAL::Triangulation_data_structure_2<VertexBase, FaceBase>;
using Cdt = CGAL::Constrained_Delaunay_triangulation_2<Kernel, Structure,
                                                       CGAL::No_constraint_intersection_requiring_constructions_tag>;

Kernel::Point_2 point_of(const TinPoint& p) { return {static_cast<double>(p.u), static_cast<double>(p.v)}; }

// snprintf: GCC 12 warns falsely (-Wrestrict) on "(" + std::to_string(...).
std::string where(const TinPoint& p) {
  char text[48];
  std::snprintf(text, sizeof text, "(%d, %d)", p.u, p.v);
  return text;
}

}  // namespace

Result<DelaunayTin> conform_tin(const DelaunayTin& tin, const std::vector<LatticeSegment>& segments) {
  std::vector<TinPoint> points = tin.points();
  std::vector<std::pair<Kernel::Point_2, int>> located;
  located.reserve(points.size());
  for (std::size_t k = 0; k < points.size(); ++k) located.emplace_back(point_of(points[k]), static_cast<int>(k));
  Cdt cdt;
  cdt.insert(located.begin(), located.end());  // spatially sorted: the fast path
  auto vertex = [&](const TinPoint& p) -> Result<Cdt::Vertex_handle> {
    if (p.u < 0 || p.v < 0 || p.u > tin.size() || p.v > tin.size())
      return Error{"feature point " + where(p) + " lies outside the tile's lattice 0.." + std::to_string(tin.size())};
    const std::size_t before = cdt.number_of_vertices();
    Cdt::Vertex_handle h = cdt.insert(point_of(p));
    if (cdt.number_of_vertices() != before) {
      h->info() = static_cast<int>(points.size());
      points.push_back(p);
    }
    return h;
  };
  try {
    for (const LatticeSegment& s : segments) {
      auto a = vertex(s.a);
      if (!a) return a.take_error();
      auto b = vertex(s.b);
      if (!b) return b.take_error();
      if (*a != *b) cdt.insert_constraint(*a, *b);
    }
  } catch (const Cdt::Intersection_of_constraints_exception&) {
    return Error{"two feature segments cross between their endpoints in the tile (the feature graph should have "
                 "split them)"};
  }
  std::vector<std::int32_t> triangles;
  std::vector<char> constrained;
  triangles.reserve(6 * cdt.number_of_vertices());
  for (auto f = cdt.finite_faces_begin(); f != cdt.finite_faces_end(); ++f) {
    for (int i = 0; i < 3; ++i) triangles.push_back(f->vertex(i)->info());
    // CGAL's edge i is opposite vertex i, so it runs from vertex i + 1 to i + 2: our half-edge
    // k runs from corner k to k + 1, so edge i is our half-edge i + 1.
    char flags[3];
    for (int i = 0; i < 3; ++i) flags[(i + 1) % 3] = f->is_constrained(i) ? 1 : 0;
    constrained.insert(constrained.end(), flags, flags + 3);
  }
  return DelaunayTin(tin.size(), std::move(points), std::move(triangles), constrained);
}

}  // namespace fvss::pipeline::mesh
