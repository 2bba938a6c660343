#include "pipeline/model/mesh_cleanup.h"

#include <meshoptimizer.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <set>
#include <tuple>

#include "formats/model_codec.h"
#include "formats/vertex_attributes.h"

namespace fvss::pipeline {

namespace {

constexpr float kMinStep = 1e-7f;

std::uint16_t quantise(float value, float offset, float step) {
  return static_cast<std::uint16_t>(std::clamp(std::lround((value - offset) / step), 0L, 65535L));
}

}  // namespace

formats::ModelMesh quantise_mesh(const SourceMesh& source) {
  formats::ModelMesh mesh;
  mesh.material = source.material;
  mesh.indices = source.indices;
  std::array<float, 3> lo{}, hi{};
  std::array<float, 2> uv_lo{}, uv_hi{};
  lo.fill(std::numeric_limits<float>::max());
  hi.fill(std::numeric_limits<float>::lowest());
  uv_lo.fill(std::numeric_limits<float>::max());
  uv_hi.fill(std::numeric_limits<float>::lowest());
  for (const SourceVertex& v : source.vertices) {
    for (int a = 0; a < 3; ++a) lo[a] = std::min(lo[a], v.position[a]), hi[a] = std::max(hi[a], v.position[a]);
    for (int a = 0; a < 2; ++a) uv_lo[a] = std::min(uv_lo[a], v.uv[a]), uv_hi[a] = std::max(uv_hi[a], v.uv[a]);
  }
  if (source.vertices.empty()) lo = hi = {0, 0, 0}, uv_lo = uv_hi = {0, 0};
  for (int a = 0; a < 3; ++a) {
    mesh.position_offset_m[a] = lo[a];
    mesh.position_step_m[a] = std::max((hi[a] - lo[a]) / 65535.f, kMinStep);
  }
  for (int a = 0; a < 2; ++a) {
    mesh.uv_offset[a] = uv_lo[a];
    mesh.uv_step[a] = std::max((uv_hi[a] - uv_lo[a]) / 65535.f, kMinStep);
  }
  for (const SourceVertex& v : source.vertices) {
    formats::ModelVertex q;
    for (int a = 0; a < 3; ++a) q.position_q[a] = quantise(v.position[a], mesh.position_offset_m[a], mesh.position_step_m[a]);
    const bool usable = std::isfinite(v.normal[0]) && (v.normal[0] != 0 || v.normal[1] != 0 || v.normal[2] != 0);
    const Vec3f n = usable ? v.normal : Vec3f{0, 0, 1};
    q.normal_oct = formats::encode_oct_normal(n[0], n[1], n[2]);
    for (int a = 0; a < 2; ++a) q.uv_q[a] = quantise(v.uv[a], mesh.uv_offset[a], mesh.uv_step[a]);
    mesh.vertices.push_back(q);
  }
  return mesh;
}

std::vector<float> dequantised_positions(const formats::ModelMesh& mesh) {
  std::vector<float> out;
  out.reserve(mesh.vertices.size() * 3);
  for (const auto& v : mesh.vertices)
    for (float c : formats::vertex_position(mesh, v)) out.push_back(c);
  return out;
}

void merge_duplicate_vertices(formats::ModelMesh& mesh) {
  if (mesh.vertices.empty()) return;
  std::vector<unsigned> remap(mesh.vertices.size());
  const std::size_t unique = meshopt_generateVertexRemap(remap.data(), mesh.indices.data(), mesh.indices.size(),
                                                         mesh.vertices.data(), mesh.vertices.size(),
                                                         sizeof(formats::ModelVertex));
  std::vector<formats::ModelVertex> vertices(unique);
  meshopt_remapVertexBuffer(vertices.data(), mesh.vertices.data(), mesh.vertices.size(), sizeof(formats::ModelVertex),
                            remap.data());
  meshopt_remapIndexBuffer(mesh.indices.data(), mesh.indices.data(), mesh.indices.size(), remap.data());
  mesh.vertices = std::move(vertices);
}

void remove_degenerate_and_redundant_triangles(formats::ModelMesh& mesh) {
  std::set<std::tuple<std::uint32_t, std::uint32_t, std::uint32_t>> seen;
  std::vector<std::uint32_t> kept;
  kept.reserve(mesh.indices.size());
  for (std::size_t t = 0; t + 2 < mesh.indices.size(); t += 3) {
    const std::uint32_t a = mesh.indices[t], b = mesh.indices[t + 1], c = mesh.indices[t + 2];
    if (a == b || b == c || a == c) continue;
    // Collinear on the quantisation grid: the cross product vanishes (to rounding of the
    // per-axis steps, 1e-9 of the edges' product).
    double p[3][3];
    for (int k = 0; k < 3; ++k) {
      const auto& v = mesh.vertices[mesh.indices[t + k]].position_q;
      for (int axis = 0; axis < 3; ++axis) p[k][axis] = static_cast<double>(v[axis]) * mesh.position_step_m[axis];
    }
    const double u[3] = {p[1][0] - p[0][0], p[1][1] - p[0][1], p[1][2] - p[0][2]};
    const double w[3] = {p[2][0] - p[0][0], p[2][1] - p[0][1], p[2][2] - p[0][2]};
    const double cx = u[1] * w[2] - u[2] * w[1], cy = u[2] * w[0] - u[0] * w[2], cz = u[0] * w[1] - u[1] * w[0];
    const double edges = std::sqrt((u[0] * u[0] + u[1] * u[1] + u[2] * u[2]) * (w[0] * w[0] + w[1] * w[1] + w[2] * w[2]));
    const bool zero_area = std::sqrt(cx * cx + cy * cy + cz * cz) <= 1e-9 * edges;
    if (zero_area) continue;
    // The same corners in the same cyclic order, whichever corner starts it.
    std::array<std::uint32_t, 3> key{a, b, c};
    std::rotate(key.begin(), std::min_element(key.begin(), key.end()), key.end());
    if (!seen.insert({key[0], key[1], key[2]}).second) continue;
    kept.insert(kept.end(), {a, b, c});
  }
  mesh.indices = std::move(kept);
}

void optimise_vertex_cache(formats::ModelMesh& mesh) {
  meshopt_optimizeVertexCache(mesh.indices.data(), mesh.indices.data(), mesh.indices.size(), mesh.vertices.size());
}

void optimise_overdraw(formats::ModelMesh& mesh) {
  const auto positions = dequantised_positions(mesh);
  meshopt_optimizeOverdraw(mesh.indices.data(), mesh.indices.data(), mesh.indices.size(), positions.data(),
                           mesh.vertices.size(), 12, 1.05f);
}

void optimise_vertex_fetch(formats::ModelMesh& mesh) {
  std::vector<formats::ModelVertex> vertices(mesh.vertices.size());
  const std::size_t used = meshopt_optimizeVertexFetch(vertices.data(), mesh.indices.data(), mesh.indices.size(),
                                                       mesh.vertices.data(), mesh.vertices.size(),
                                                       sizeof(formats::ModelVertex));
  vertices.resize(used);
  mesh.vertices = std::move(vertices);
}

}  // namespace fvss::pipeline
