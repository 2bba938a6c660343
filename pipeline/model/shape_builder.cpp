#include "pipeline/model/shape_builder.h"

#include <cassert>
#include <cmath>
#include <numbers>

namespace fvss::pipeline::shapes {

namespace {

constexpr float kPi = std::numbers::pi_v<float>;

Vec3f sub(const Vec3f& a, const Vec3f& b) { return {a[0] - b[0], a[1] - b[1], a[2] - b[2]}; }
Vec3f add(const Vec3f& a, const Vec3f& b) { return {a[0] + b[0], a[1] + b[1], a[2] + b[2]}; }
Vec3f scale(const Vec3f& a, float s) { return {a[0] * s, a[1] * s, a[2] * s}; }
float dot(const Vec3f& a, const Vec3f& b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }
Vec3f cross(const Vec3f& a, const Vec3f& b) {
  return {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
}
Vec3f normalised(const Vec3f& a) {
  const float length = std::sqrt(dot(a, a));
  return length > 0 ? scale(a, 1 / length) : Vec3f{0, 0, 1};
}

std::uint32_t add_vertex(SourceMesh& mesh, const Vec3f& p, const Vec3f& n, std::array<float, 2> uv) {
  mesh.vertices.push_back({p, n, uv});
  return static_cast<std::uint32_t>(mesh.vertices.size() - 1);
}

// Appends triangle (a, b, c) wound so its normal points along `outward`.
void add_facing(SourceMesh& mesh, std::uint32_t a, std::uint32_t b, std::uint32_t c, const Vec3f& outward) {
  const Vec3f& pa = mesh.vertices[a].position;
  const Vec3f n = cross(sub(mesh.vertices[b].position, pa), sub(mesh.vertices[c].position, pa));
  if (dot(n, outward) < 0) std::swap(b, c);
  mesh.indices.insert(mesh.indices.end(), {a, b, c});
}

Vec3f centroid(const std::vector<Vec3f>& ring) {
  Vec3f c{0, 0, 0};
  for (const Vec3f& p : ring) c = add(c, p);
  return scale(c, 1.f / ring.size());
}

// A flat fan over a ring, facing `outward`.
void cap(SourceMesh& mesh, const std::vector<Vec3f>& ring, const Vec3f& outward) {
  const Vec3f n = normalised(outward);
  const std::uint32_t centre = add_vertex(mesh, centroid(ring), n, {0.5f, 0.5f});
  const std::uint32_t first = static_cast<std::uint32_t>(mesh.vertices.size());
  for (const Vec3f& p : ring) add_vertex(mesh, p, n, {0.5f, 0.5f});
  for (std::size_t k = 0; k < ring.size(); ++k)
    add_facing(mesh, centre, first + static_cast<std::uint32_t>(k),
               first + static_cast<std::uint32_t>((k + 1) % ring.size()), n);
}

// The loop's area vector (Newell's method): normal to its plane, by the right-hand rule of its
// point order, as long as its enclosed area.
Vec3f area_vector(const std::vector<Vec3f>& ring) {
  Vec3f a{0, 0, 0};
  for (std::size_t k = 0; k < ring.size(); ++k) a = add(a, cross(ring[k], ring[(k + 1) % ring.size()]));
  return scale(a, 0.5f);
}

// A cap of a loop whose point k faces point n - 1 - k (a thin shell: outer arc, then inner arc
// back): a strip between the two halves, facing `outward`.
void paired_cap(SourceMesh& mesh, const std::vector<Vec3f>& ring, const Vec3f& outward) {
  const Vec3f n = normalised(outward);
  const std::uint32_t first = static_cast<std::uint32_t>(mesh.vertices.size());
  for (const Vec3f& p : ring) add_vertex(mesh, p, n, {0.5f, 0.5f});
  const std::size_t count = ring.size();
  for (std::size_t k = 0; k + 1 < count / 2; ++k) {
    const auto a = first + static_cast<std::uint32_t>(k), b = first + static_cast<std::uint32_t>(k + 1);
    const auto c = first + static_cast<std::uint32_t>(count - 2 - k), d = first + static_cast<std::uint32_t>(count - 1 - k);
    add_facing(mesh, a, b, c, n);
    add_facing(mesh, a, c, d, n);
  }
}

}  // namespace

// Skins rings of equal size (closed loops) into a smooth tube. The winding follows from each
// loop's orientation and the direction to the next ring (locally, so concave loops work too):
// the surface's normal is T x S for loop tangent T and progression S, outward when S goes the
// way of the loop's area vector.
void skin(SourceMesh& mesh, const std::vector<std::vector<Vec3f>>& rings, Cap caps) {
  assert(rings.size() >= 2);
  const std::size_t n = rings[0].size();
  const std::uint32_t base = static_cast<std::uint32_t>(mesh.vertices.size());
  // One extra column so the texture seam has its own vertices.
  for (std::size_t s = 0; s < rings.size(); ++s)
    for (std::size_t k = 0; k <= n; ++k)
      add_vertex(mesh, rings[s][k % n], {0, 0, 0},
                 {static_cast<float>(k) / n, static_cast<float>(s) / (rings.size() - 1)});
  auto at = [&](std::size_t s, std::size_t k) { return base + static_cast<std::uint32_t>(s * (n + 1) + k); };
  const std::size_t first_index = mesh.indices.size();
  for (std::size_t s = 0; s + 1 < rings.size(); ++s) {
    // Both rings' areas: an end that closes in a point has none of its own. Per strip, so a
    // sweep that closes on itself (a tyre) is wound right all the way round.
    const Vec3f orientation = add(area_vector(rings[s]), area_vector(rings[s + 1]));
    const bool flip = dot(sub(centroid(rings[s + 1]), centroid(rings[s])), orientation) < 0;
    for (std::size_t k = 0; k < n; ++k) {
      const std::uint32_t a = at(s, k), b = at(s, k + 1), c = at(s + 1, k + 1), d = at(s + 1, k);
      if (flip)
        mesh.indices.insert(mesh.indices.end(), {a, c, b, a, d, c});
      else
        mesh.indices.insert(mesh.indices.end(), {a, b, c, a, c, d});
    }
  }
  std::vector<Vec3f> accumulated(rings.size() * (n + 1), Vec3f{0, 0, 0});
  for (std::size_t i = first_index; i < mesh.indices.size(); i += 3) {
    const Vec3f& a = mesh.vertices[mesh.indices[i]].position;
    const Vec3f face = cross(sub(mesh.vertices[mesh.indices[i + 1]].position, a),
                             sub(mesh.vertices[mesh.indices[i + 2]].position, a));
    for (int corner = 0; corner < 3; ++corner) {
      Vec3f& sum = accumulated[mesh.indices[i + corner] - base];
      sum = add(sum, face);
    }
  }
  // The seam column shares its neighbour's normal so the tube stays smooth across it.
  for (std::size_t s = 0; s < rings.size(); ++s) {
    const Vec3f seam = add(accumulated[s * (n + 1)], accumulated[s * (n + 1) + n]);
    accumulated[s * (n + 1)] = accumulated[s * (n + 1) + n] = seam;
  }
  for (std::size_t i = 0; i < accumulated.size(); ++i) mesh.vertices[base + i].normal = normalised(accumulated[i]);
  if (caps == Cap::kNone) return;
  const Vec3f front = sub(centroid(rings.front()), centroid(rings[1]));
  const Vec3f back = sub(centroid(rings.back()), centroid(rings[rings.size() - 2]));
  if (caps == Cap::kFan) {
    cap(mesh, rings.front(), front);
    cap(mesh, rings.back(), back);
  } else {
    paired_cap(mesh, rings.front(), front);
    paired_cap(mesh, rings.back(), back);
  }
}

namespace {

// NACA 4-digit half thickness (closed trailing edge) and camber line at chord fraction x.
float naca_thickness(float x, float t) {
  return 5 * t * (0.2969f * std::sqrt(x) - 0.1260f * x - 0.3516f * x * x + 0.2843f * x * x * x - 0.1036f * x * x * x * x);
}
float naca_camber(float x, float m, float p) {
  if (m == 0) return 0;
  return x < p ? m / (p * p) * (2 * p * x - x * x) : m / ((1 - p) * (1 - p)) * ((1 - 2 * p) + 2 * p * x - x * x);
}

// The airfoil loop between chord fractions c0 and c1: (chord fraction, thickness offset).
std::vector<std::array<float, 2>> airfoil_loop(float thickness, float camber, float c0, float c1, int points) {
  std::vector<std::array<float, 2>> loop;
  auto station = [&](int i) {  // cosine spacing: dense at the leading edge
    const float f = 0.5f * (1 - std::cos(kPi * i / points));
    return c0 + (c1 - c0) * f;
  };
  for (int i = points; i >= 0; --i) {  // upper surface, trailing to leading
    const float x = station(i);
    loop.push_back({x, naca_camber(x, camber, 0.4f) + naca_thickness(x, thickness)});
  }
  for (int i = (c0 > 0 ? 0 : 1); i <= points - (c1 < 1 ? 0 : 1); ++i) {  // lower surface, leading to trailing
    const float x = station(i);
    loop.push_back({x, naca_camber(x, camber, 0.4f) - naca_thickness(x, thickness)});
  }
  return loop;
}

}  // namespace

std::vector<std::array<float, 2>> superellipse(float cy, float cz, float a, float b, float n, int points) {
  std::vector<std::array<float, 2>> loop;
  for (int k = 0; k < points; ++k) {
    const float t = 2 * kPi * k / points;
    const float c = std::cos(t), s = std::sin(t);
    const float y = a * std::copysign(std::pow(std::abs(c), 2 / n), c);
    const float z = b * std::copysign(std::pow(std::abs(s), 2 / n), s);
    loop.push_back({cy + y, cz + z});
  }
  return loop;
}

void loft(SourceMesh& mesh, const std::vector<Section>& sections, bool cap_ends) {
  std::vector<std::vector<Vec3f>> rings;
  for (const Section& section : sections) {
    std::vector<Vec3f> ring;
    for (const auto& p : section.loop) ring.push_back({section.x, p[0], p[1]});
    rings.push_back(std::move(ring));
  }
  skin(mesh, rings, cap_ends ? Cap::kFan : Cap::kNone);
}

void lifting_surface(SourceMesh& mesh, const std::vector<WingStation>& stations, float thickness, float c0, float c1,
                     bool vertical) {
  const auto loop = airfoil_loop(thickness, vertical ? 0.f : 0.02f, c0, c1, 14);
  std::vector<std::vector<Vec3f>> rings;
  for (const WingStation& station : stations) {
    std::vector<Vec3f> ring;
    for (const auto& p : loop) {
      const Vec3f offset = vertical ? Vec3f{-p[0] * station.chord, p[1] * station.chord, 0}
                                    : Vec3f{-p[0] * station.chord, 0, p[1] * station.chord};
      ring.push_back(add(station.leading_edge, offset));
    }
    rings.push_back(std::move(ring));
  }
  skin(mesh, rings, Cap::kFan);
}

void revolve_x(SourceMesh& mesh, const std::vector<std::array<float, 2>>& profile, int segments, const Vec3f& centre) {
  std::vector<Section> sections;
  for (const auto& p : profile) sections.push_back({centre[0] + p[0], superellipse(centre[1], centre[2], p[1], p[1], 2, segments)});
  loft(mesh, sections, true);
}

void cylinder(SourceMesh& mesh, const Vec3f& a, const Vec3f& b, float radius, int segments) {
  const Vec3f axis = normalised(sub(b, a));
  const Vec3f helper = std::abs(axis[0]) < 0.9f ? Vec3f{1, 0, 0} : Vec3f{0, 1, 0};
  const Vec3f u = normalised(cross(axis, helper)), v = cross(axis, u);
  std::vector<std::vector<Vec3f>> rings(2);
  for (int k = 0; k < segments; ++k) {
    const float t = 2 * kPi * k / segments;
    const Vec3f offset = add(scale(u, radius * std::cos(t)), scale(v, radius * std::sin(t)));
    rings[0].push_back(add(a, offset));
    rings[1].push_back(add(b, offset));
  }
  skin(mesh, rings, Cap::kFan);
}

namespace {

void quad(SourceMesh& mesh, const Vec3f& a, const Vec3f& b, const Vec3f& c, const Vec3f& d, const Vec3f& normal,
          std::array<float, 2> size_m) {
  const std::uint32_t i0 = add_vertex(mesh, a, normal, {0, 0});
  const std::uint32_t i1 = add_vertex(mesh, b, normal, {size_m[0], 0});
  const std::uint32_t i2 = add_vertex(mesh, c, normal, {size_m[0], size_m[1]});
  const std::uint32_t i3 = add_vertex(mesh, d, normal, {0, size_m[1]});
  add_facing(mesh, i0, i1, i2, normal);
  add_facing(mesh, i0, i2, i3, normal);
}

}  // namespace

void box(SourceMesh& mesh, const Vec3f& lo, const Vec3f& hi) {
  const float dx = hi[0] - lo[0], dy = hi[1] - lo[1], dz = hi[2] - lo[2];
  quad(mesh, {hi[0], lo[1], lo[2]}, {hi[0], hi[1], lo[2]}, {hi[0], hi[1], hi[2]}, {hi[0], lo[1], hi[2]}, {1, 0, 0}, {dy, dz});
  quad(mesh, {lo[0], hi[1], lo[2]}, {lo[0], lo[1], lo[2]}, {lo[0], lo[1], hi[2]}, {lo[0], hi[1], hi[2]}, {-1, 0, 0}, {dy, dz});
  quad(mesh, {hi[0], hi[1], lo[2]}, {lo[0], hi[1], lo[2]}, {lo[0], hi[1], hi[2]}, {hi[0], hi[1], hi[2]}, {0, 1, 0}, {dx, dz});
  quad(mesh, {lo[0], lo[1], lo[2]}, {hi[0], lo[1], lo[2]}, {hi[0], lo[1], hi[2]}, {lo[0], lo[1], hi[2]}, {0, -1, 0}, {dx, dz});
  quad(mesh, {lo[0], lo[1], hi[2]}, {hi[0], lo[1], hi[2]}, {hi[0], hi[1], hi[2]}, {lo[0], hi[1], hi[2]}, {0, 0, 1}, {dx, dy});
  quad(mesh, {lo[0], hi[1], lo[2]}, {hi[0], hi[1], lo[2]}, {hi[0], lo[1], lo[2]}, {lo[0], lo[1], lo[2]}, {0, 0, -1}, {dx, dy});
}

void prism(SourceMesh& mesh, const std::vector<std::array<float, 2>>& outline, float z0, float z1, bool top) {
  const std::size_t n = outline.size();
  for (std::size_t k = 0; k < n; ++k) {
    const auto& a = outline[k];
    const auto& b = outline[(k + 1) % n];
    const float length = std::hypot(b[0] - a[0], b[1] - a[1]);
    const Vec3f normal = normalised({b[1] - a[1], a[0] - b[0], 0});  // right of a->b: outside a CCW outline
    quad(mesh, {a[0], a[1], z0}, {b[0], b[1], z0}, {b[0], b[1], z1}, {a[0], a[1], z1}, normal, {length, z1 - z0});
  }
  if (!top) return;
  const std::uint32_t first = static_cast<std::uint32_t>(mesh.vertices.size());
  for (const auto& p : outline) add_vertex(mesh, {p[0], p[1], z1}, {0, 0, 1}, {p[0], p[1]});
  for (std::size_t k = 1; k + 1 < n; ++k)
    add_facing(mesh, first, first + static_cast<std::uint32_t>(k), first + static_cast<std::uint32_t>(k + 1), {0, 0, 1});
}

void gable_roof(SourceMesh& mesh, float x0, float x1, float y0, float y1, float z0, float z1) {
  const float ym = (y0 + y1) / 2, half = (y1 - y0) / 2, rise = z1 - z0;
  const float slant = std::hypot(half, rise);
  const Vec3f south = normalised({0, -rise, half}), north = normalised({0, rise, half});
  quad(mesh, {x0, y0, z0}, {x1, y0, z0}, {x1, ym, z1}, {x0, ym, z1}, south, {x1 - x0, slant});
  quad(mesh, {x1, y1, z0}, {x0, y1, z0}, {x0, ym, z1}, {x1, ym, z1}, north, {x1 - x0, slant});
  for (float x : {x0, x1}) {
    const Vec3f normal{x == x1 ? 1.f : -1.f, 0, 0};
    const std::uint32_t a = add_vertex(mesh, {x, y0, z0}, normal, {0, 0});
    const std::uint32_t b = add_vertex(mesh, {x, y1, z0}, normal, {y1 - y0, 0});
    const std::uint32_t c = add_vertex(mesh, {x, ym, z1}, normal, {half, rise});
    add_facing(mesh, a, b, c, normal);
  }
}

void transform_from(SourceMesh& mesh, std::size_t first_vertex, const std::function<Vec3f(const Vec3f&)>& position_f,
                    const std::function<Vec3f(const Vec3f&)>& normal_f) {
  for (std::size_t i = first_vertex; i < mesh.vertices.size(); ++i) {
    mesh.vertices[i].position = position_f(mesh.vertices[i].position);
    mesh.vertices[i].normal = normalised(normal_f(mesh.vertices[i].normal));
  }
}

}  // namespace fvss::pipeline::shapes
