#include "pipeline/check/feature_audit.h"

#include <algorithm>
#include <cstdio>
#include <map>
#include <set>

namespace fvss::pipeline {
namespace {

struct Lattice {
  std::int64_t u = 0, v = 0;
  auto operator<=>(const Lattice&) const = default;
};

std::string describe(const Lattice& a, const Lattice& b, const char* why) {
  char text[160];
  std::snprintf(text, sizeof text, "feature outline (%lld, %lld)-(%lld, %lld) in lattice units %s",
                static_cast<long long>(a.u), static_cast<long long>(a.v), static_cast<long long>(b.u),
                static_cast<long long>(b.v), why);
  return text;
}

}  // namespace

std::vector<std::string> outline_failures(const formats::Tile& tile, const FeatureGraph& graph, const QuadtreePlan& plan) {
  std::vector<std::string> out;
  const TileFeatures* in = graph.tile(tile.key.x, tile.key.y);
  if (!in || tile.key.level != plan.finest_level) return out;
  const std::int64_t T = plan.tile_units(tile.key.level), u0 = tile.key.x * T, v0 = tile.key.y * T;
  const auto& vertices = tile.mesh.vertices;
  const std::uint32_t surface = tile.mesh.surface_vertex_count;
  std::set<std::pair<std::uint32_t, std::uint32_t>> edges;
  for (std::uint32_t i = 0; i + 2 < tile.mesh.surface_index_count; i += 3)
    for (int k = 0; k < 3; ++k) {
      const std::uint32_t a = tile.mesh.indices[i + k], b = tile.mesh.indices[i + (k + 1) % 3];
      edges.insert({std::min(a, b), std::max(a, b)});
    }
  std::map<Lattice, std::uint32_t> at;
  for (std::uint32_t i = 0; i < surface && i < vertices.size(); ++i) at.emplace(Lattice{vertices[i].u, vertices[i].v}, i);
  for (const auto& [ia, ib] : in->segments) {
    const GraphPoint &pa = graph.points()[static_cast<std::size_t>(ia)], &pb = graph.points()[static_cast<std::size_t>(ib)];
    const Lattice a{pa.u - u0, pa.v - v0}, b{pb.u - u0, pb.v - v0};
    // The vertices on the segment, ordered along it.
    std::vector<std::pair<std::int64_t, std::uint32_t>> on;
    const std::int64_t du = b.u - a.u, dv = b.v - a.v;
    for (const auto& [p, index] : at) {
      const std::int64_t cross = du * (p.v - a.v) - dv * (p.u - a.u);
      const std::int64_t along = du * (p.u - a.u) + dv * (p.v - a.v);
      if (cross == 0 && along >= 0 && along <= du * du + dv * dv) on.push_back({along, index});
    }
    std::sort(on.begin(), on.end());
    if (on.size() < 2 || on.front().first != 0 || on.back().first != du * du + dv * dv) {
      out.push_back(describe(a, b, "does not end on mesh vertices"));
      continue;
    }
    for (std::size_t k = 1; k < on.size(); ++k)
      if (!edges.count({std::min(on[k - 1].second, on[k].second), std::max(on[k - 1].second, on[k].second)})) {
        out.push_back(describe(a, b, "is not made of mesh edges"));
        break;
      }
  }
  return out;
}

}  // namespace fvss::pipeline
