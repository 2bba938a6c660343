#include "pipeline/check/tile_audit.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <set>

#include "formats/tile_key.h"
#include "formats/vertex_attributes.h"
#include "pipeline/assembly/tile_builder.h"
#include "pipeline/mesh/error_measure.h"

namespace fvss::pipeline {
namespace {

void check_geometry(const formats::Tile& t, const QuadtreePlan& plan, std::vector<std::string>& out) {
  const auto& k = t.key;
  const double budget = plan.error_budget_m(k.level);
  if (t.origin_x_m != plan.tile_origin_x_m(k) || t.origin_y_m != plan.tile_origin_y_m(k))
    out.push_back("origin differs from the plan's");
  if (t.sample_spacing_m != plan.vertex_unit_m()) out.push_back("vertex lattice spacing differs from the manifest's");
  if (t.post_step != static_cast<std::uint64_t>(plan.post_units(k.level)) || t.posts_per_side != kPostsPerSide)
    out.push_back("post grid differs from its level's");
  if (t.error_budget_m != static_cast<float>(budget)) out.push_back("error budget differs from its level's");
  if (!(t.measured_error_m <= t.error_budget_m))
    out.push_back("recorded error " + std::to_string(t.measured_error_m) + " m exceeds its budget " +
                  std::to_string(t.error_budget_m) + " m");
}

void check_tiling(const formats::Tile& t, std::vector<std::string>& out) {
  const auto& m = t.mesh;
  const std::int64_t size = static_cast<std::int64_t>(t.post_step) * (t.posts_per_side - 1);
  std::int64_t area2 = 0;
  for (std::uint32_t i = 0; i + 2 < m.surface_index_count + 0u; i += 3) {
    const auto &a = m.vertices[m.indices[i]], &b = m.vertices[m.indices[i + 1]], &c = m.vertices[m.indices[i + 2]];
    const std::int64_t o = (std::int64_t{b.u} - a.u) * (std::int64_t{c.v} - a.v) - (std::int64_t{b.v} - a.v) * (std::int64_t{c.u} - a.u);
    if (o <= 0) {
      out.push_back("surface triangle " + std::to_string(i / 3) + " is degenerate or clockwise");
      return;
    }
    area2 += o;
  }
  if (area2 != 2 * size * size) out.push_back("surface triangles do not cover the tile's square exactly");
}

BorderLine border_line(const formats::TileMesh& m, bool along_u, std::uint32_t fixed, bool on_u) {
  BorderLine line;
  for (std::uint32_t k = 0; k < m.surface_vertex_count; ++k) {
    const auto& v = m.vertices[k];
    if ((on_u ? v.u : v.v) != fixed) continue;
    line.push_back({along_u ? v.u : v.v, formats::vertex_height_m(m, v)});
  }
  std::sort(line.begin(), line.end());
  return line;
}

// Every pair of consecutive border vertices must have both skirt triangles of its quad (either
// diagonal), hanging at least the required depth below the surface.
void check_skirts(const formats::Tile& t, const QuadtreePlan& plan, const TileAudit& a, std::vector<std::string>& out) {
  const auto& m = t.mesh;
  const double required = skirt_depth_needed_m(plan, t.key.level) - m.height_step_m;
  std::map<std::pair<std::uint32_t, std::uint32_t>, std::uint32_t> surface_at, skirt_at;
  for (std::uint32_t k = 0; k < m.vertices.size(); ++k)
    (k < m.surface_vertex_count ? surface_at : skirt_at)[{m.vertices[k].u, m.vertices[k].v}] = k;
  std::set<std::array<std::uint32_t, 3>> skirt;
  for (std::size_t i = m.surface_index_count; i + 2 < m.indices.size(); i += 3) {
    std::array<std::uint32_t, 3> tri{m.indices[i], m.indices[i + 1], m.indices[i + 2]};
    std::sort(tri.begin(), tri.end());
    skirt.insert(tri);
  }
  auto has = [&](std::uint32_t x, std::uint32_t y, std::uint32_t z) {
    std::array<std::uint32_t, 3> tri{x, y, z};
    std::sort(tri.begin(), tri.end());
    return skirt.count(tri) > 0;
  };
  const std::uint32_t size = t.post_step * (t.posts_per_side - 1u);
  auto edge = [&](const BorderLine& line, bool along_u, std::uint32_t fixed, const char* name) {
    for (std::size_t i = 0; i + 1 < line.size(); ++i) {
      std::uint32_t ids[2], lows[2];
      for (int e = 0; e < 2; ++e) {
        const std::uint32_t s = line[i + e].first;
        const std::pair<std::uint32_t, std::uint32_t> uv = along_u ? std::pair{s, fixed} : std::pair{fixed, s};
        ids[e] = surface_at.at(uv);
        const auto low = skirt_at.find(uv);
        if (low == skirt_at.end() || formats::vertex_height_m(m, m.vertices[ids[e]]) - formats::vertex_height_m(m, m.vertices[low->second]) < required) {
          out.push_back(std::string("no skirt of the required depth under the ") + name + " border at " + std::to_string(s));
          return;
        }
        lows[e] = low->second;
      }
      const bool quad = (has(ids[0], lows[0], lows[1]) && has(ids[0], lows[1], ids[1])) ||
                        (has(ids[0], lows[0], ids[1]) && has(lows[0], lows[1], ids[1]));
      if (!quad) {
        out.push_back(std::string("skirt missing under the ") + name + " border between " + std::to_string(line[i].first) +
                      " and " + std::to_string(line[i + 1].first));
        return;
      }
    }
  };
  edge(a.south, true, 0, "south");
  edge(a.east, false, size, "east");
  edge(a.north, true, size, "north");
  edge(a.west, false, 0, "west");
}

}  // namespace

TileAudit audit_tile(const formats::Tile& t, const QuadtreePlan& plan, const SampleGrid* sources) {
  TileAudit a;
  check_geometry(t, plan, a.failures);
  check_tiling(t, a.failures);
  const std::uint32_t size = t.post_step * (t.posts_per_side - 1u);
  a.south = border_line(t.mesh, true, 0, false);
  a.north = border_line(t.mesh, true, size, false);
  a.west = border_line(t.mesh, false, 0, true);
  a.east = border_line(t.mesh, false, size, true);
  a.triangles = t.mesh.surface_index_count / 3;
  if (a.failures.empty()) check_skirts(t, plan, a, a.failures);
  if (!sources || !a.failures.empty()) return a;
  std::vector<mesh::TinPoint> points;
  for (std::uint32_t k = 0; k < t.mesh.surface_vertex_count; ++k) {
    const auto& v = t.mesh.vertices[k];
    points.push_back({static_cast<std::int32_t>(v.u), static_cast<std::int32_t>(v.v), formats::vertex_height_m(t.mesh, v)});
  }
  const std::vector<std::int32_t> triangles(t.mesh.indices.begin(), t.mesh.indices.begin() + t.mesh.surface_index_count);
  const mesh::TileSamples samples{plan.first_column(t.key), plan.first_row(t.key),
                                  static_cast<std::int32_t>(plan.tile_samples(t.key.level)), plan.vertex_units};
  auto error = mesh::measure_mesh_error(*sources, samples, points, triangles);
  if (!error) {
    a.failures.push_back("cannot re-measure: " + error.error());
    return a;
  }
  a.remeasured_error_m = error->max_error_m;
  return a;
}

}  // namespace fvss::pipeline
