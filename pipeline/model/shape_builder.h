// Primitive shapes for the generated models (the default aircraft, buildings, trees): lofts of
// cross-sections, solids of revolution, boxes and extruded outlines, written into a SourceMesh
// with outward normals and texture coordinates. Each call appends to the mesh; seams get their
// own vertices (a hard edge keeps its two normals), which the optimiser's merge step counts.
#pragma once

#include <functional>
#include <vector>

#include "pipeline/model/source_model.h"

namespace fvss::pipeline::shapes {

// A closed cross-section: points around a loop in the (y, z) plane, counter-clockwise seen from
// +x (from the front). Sections are placed at stations along x.
struct Section {
  float x = 0;
  std::vector<std::array<float, 2>> loop;  // (y, z)
};

// Skins rings of equal size (closed loops of 3D points) into a tube with smooth normals; kFan
// caps convex end loops, kPairedStrip caps thin shells whose point k faces point n - 1 - k.
enum class Cap { kNone, kFan, kPairedStrip };
void skin(SourceMesh& mesh, const std::vector<std::vector<Vec3f>>& rings, Cap caps);

// A superellipse loop of `points` points centred at (cy, cz), half-widths (a, b), exponent n
// (2: ellipse, larger: squarer).
std::vector<std::array<float, 2>> superellipse(float cy, float cz, float a, float b, float n, int points);

// Skins consecutive sections (all with the same point count) into a tube; caps the first and
// last section with a fan when `cap_ends`. Smooth normals around and along the tube.
void loft(SourceMesh& mesh, const std::vector<Section>& sections, bool cap_ends);

// A lifting surface: airfoil sections (NACA 4-digit thickness, `thickness` of chord) from root
// to tip. Each station: leading-edge point, chord, and the chord fraction range [c0, c1] kept
// (so control surfaces are separate pieces of the same airfoil). `span_axis` is the unit
// direction from root to tip in the (y, z) plane for wings or z for fins. Capped at both ends.
struct WingStation {
  Vec3f leading_edge{};
  float chord = 1;
};
void lifting_surface(SourceMesh& mesh, const std::vector<WingStation>& stations, float thickness, float c0, float c1,
                     bool vertical);

// A solid of revolution about the x axis: profile (x, radius) from front to back, `segments`
// around; radius 0 closes the end in a point.
void revolve_x(SourceMesh& mesh, const std::vector<std::array<float, 2>>& profile, int segments,
               const Vec3f& centre = {0, 0, 0});

// A cylinder between two points (struts, tyres), capped.
void cylinder(SourceMesh& mesh, const Vec3f& a, const Vec3f& b, float radius, int segments);

// An axis-aligned box from min to max corner, flat shaded, uv in metres (for tiling textures).
void box(SourceMesh& mesh, const Vec3f& min, const Vec3f& max);

// A vertical prism: a counter-clockwise convex outline (x, y) from z0 to z1, walls and (when
// `top`) a flat top, no bottom; flat shaded; uv of walls in metres along the wall and up, of
// the top in (x, y).
void prism(SourceMesh& mesh, const std::vector<std::array<float, 2>>& outline, float z0, float z1, bool top = true);

// A gable roof over the rectangle [x0, x1] x [y0, y1] at eave height z0, ridge along x at z1.
void gable_roof(SourceMesh& mesh, float x0, float x1, float y0, float y1, float z0, float z1);

// Applies `f` to every vertex position appended since `first_vertex` (normals rotate with the
// transform's linear part: pass the same rotation through `normal_f`).
void transform_from(SourceMesh& mesh, std::size_t first_vertex, const std::function<Vec3f(const Vec3f&)>& position_f,
                    const std::function<Vec3f(const Vec3f&)>& normal_f);

}  // namespace fvss::pipeline::shapes
