#include "pipeline/assembly/tile_assembly.h"

#include <meshoptimizer.h>

#include <algorithm>
#include <array>
#include <cassert>
#include <cmath>
#include <numeric>

#include "formats/tile_codec.h"
#include "formats/vertex_attributes.h"

namespace fvss::pipeline {
namespace {

// Gradient of the source at post (i, j) by central differences over the level's post spacing.
void post_gradient(const TileInputs& in, std::int32_t i, std::int32_t j, double spacing, double& gx, double& gy) {
  gx = (static_cast<double>(in.post(i + 1, j)) - in.post(i - 1, j)) / (2 * spacing);
  gy = (static_cast<double>(in.post(i, j + 1)) - in.post(i, j - 1)) / (2 * spacing);
}

// At a vertex (u, v) on the lattice, `unit` lattice units a finest sample.
std::array<std::int8_t, 2> vertex_normal(const TileInputs& in, std::int32_t u, std::int32_t v, double spacing,
                                         std::int32_t unit) {
  const std::int32_t p = in.stride * unit, last = in.posts - 1;
  const std::int32_t i = std::min(u / p, last - (u % p != 0 ? 1 : 0)), j = std::min(v / p, last - (v % p != 0 ? 1 : 0));
  const double fu = static_cast<double>(u - i * p) / p, fv = static_cast<double>(v - j * p) / p;
  double gx = 0, gy = 0;
  const std::int32_t di[4] = {0, 1, 0, 1}, dj[4] = {0, 0, 1, 1};
  for (int k = 0; k < 4; ++k) {
    const double w = (di[k] ? fu : 1 - fu) * (dj[k] ? fv : 1 - fv);
    if (w == 0) continue;
    double x = 0, y = 0;
    post_gradient(in, std::min(i + di[k], last), std::min(j + dj[k], last), spacing, x, y);
    gx += w * x;
    gy += w * y;
  }
  const double len = std::sqrt(gx * gx + gy * gy + 1);
  return formats::encode_oct_normal(-gx / len, -gy / len, 1 / len);
}

// Border vertices in counter-clockwise order around the tile, each corner once.
std::vector<std::uint32_t> boundary_loop(const std::vector<formats::MeshVertex>& vertices, std::uint32_t size) {
  std::vector<std::uint32_t> south, east, north, west;
  for (std::uint32_t k = 0; k < vertices.size(); ++k) {
    const auto& p = vertices[k];
    if (p.v == 0 && p.u < size) south.push_back(k);
    if (p.u == size && p.v < size) east.push_back(k);
    if (p.v == size && p.u > 0) north.push_back(k);
    if (p.u == 0 && p.v > 0) west.push_back(k);
  }
  auto by = [&](auto key, bool ascending) {
    return [&vertices, key, ascending](std::uint32_t a, std::uint32_t b) {
      return ascending ? key(vertices[a]) < key(vertices[b]) : key(vertices[a]) > key(vertices[b]);
    };
  };
  auto u_of = [](const formats::MeshVertex& p) { return p.u; };
  auto v_of = [](const formats::MeshVertex& p) { return p.v; };
  std::sort(south.begin(), south.end(), by(u_of, true));
  std::sort(east.begin(), east.end(), by(v_of, true));
  std::sort(north.begin(), north.end(), by(u_of, false));
  std::sort(west.begin(), west.end(), by(v_of, false));
  std::vector<std::uint32_t> loop;
  for (auto* side : {&south, &east, &north, &west}) loop.insert(loop.end(), side->begin(), side->end());
  return loop;
}

void add_skirts(formats::TileMesh& mesh, std::uint32_t size, std::uint16_t depth_q) {
  const std::vector<std::uint32_t> loop = boundary_loop(mesh.vertices, size);
  const std::uint32_t first_skirt = static_cast<std::uint32_t>(mesh.vertices.size());
  for (std::uint32_t k : loop) {
    formats::MeshVertex low = mesh.vertices[k];
    low.height_q = static_cast<std::uint16_t>(low.height_q - depth_q);
    mesh.vertices.push_back(low);
  }
  const std::size_t n = loop.size();
  std::vector<std::uint32_t> skirt;
  for (std::size_t k = 0; k < n; ++k) {
    const std::uint32_t a = loop[k], b = loop[(k + 1) % n];
    const std::uint32_t a_low = first_skirt + static_cast<std::uint32_t>(k);
    const std::uint32_t b_low = first_skirt + static_cast<std::uint32_t>((k + 1) % n);
    skirt.insert(skirt.end(), {a, a_low, b_low, a, b_low, b});  // faces outward
  }
  std::vector<std::uint32_t> optimised(skirt.size());
  meshopt_optimizeVertexCache(optimised.data(), skirt.data(), skirt.size(), mesh.vertices.size());
  mesh.indices.insert(mesh.indices.end(), optimised.begin(), optimised.end());
}

}  // namespace

Result<formats::TileMesh> assemble_mesh(const mesh::DelaunayTin& tin, const TileInputs& inputs, const AssemblyParams& params) {
  formats::TileMesh out;
  const auto& points = tin.points();
  double z_min = points[0].z;
  for (const auto& p : points) z_min = std::min(z_min, p.z);
  const double step = params.height_step_m;
  out.height_step_m = step;
  out.height_offset_m = std::floor((z_min - params.skirt_depth_m) / step) * step;

  std::vector<std::uint32_t> indices(tin.triangles().begin(), tin.triangles().end());
  std::vector<std::uint32_t> cache_ordered(indices.size());
  meshopt_optimizeVertexCache(cache_ordered.data(), indices.data(), indices.size(), points.size());
  std::vector<std::uint32_t> remap(points.size());
  const std::size_t used = meshopt_optimizeVertexFetchRemap(remap.data(), cache_ordered.data(), cache_ordered.size(), points.size());
  assert(used == points.size());
  out.vertices.resize(used);
  for (std::size_t k = 0; k < points.size(); ++k) {
    const auto& p = points[k];
    formats::MeshVertex& v = out.vertices[remap[k]];
    v.u = static_cast<std::uint32_t>(p.u);
    v.v = static_cast<std::uint32_t>(p.v);
    const auto q = formats::quantise_vertex_height(out, p.z);
    if (!q) return Error{"heights outside the range the elevation surface declared"};
    v.height_q = *q;
    v.normal_oct = vertex_normal(inputs, p.u, p.v, params.post_spacing_m, params.vertex_units);
  }
  meshopt_remapIndexBuffer(indices.data(), cache_ordered.data(), cache_ordered.size(), remap.data());
  out.indices = std::move(indices);
  out.surface_vertex_count = static_cast<std::uint32_t>(out.vertices.size());
  out.surface_index_count = static_cast<std::uint32_t>(out.indices.size());
  add_skirts(out, static_cast<std::uint32_t>(inputs.size * params.vertex_units),
             static_cast<std::uint16_t>(std::nearbyint(params.skirt_depth_m / step)));
  // Each triangle starts at the corner the index codec expects: the file needs no rotation
  // stream (about 8% smaller, faster to decode); the drawn mesh is the same.
  formats::canonicalise_triangle_rotation(out);
  return out;
}

}  // namespace fvss::pipeline
