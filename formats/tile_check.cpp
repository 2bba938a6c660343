#include "formats/tile_check.h"

#include <bit>
#include <cmath>
#include <cstdio>
#include <string>

#include "formats/path_safety.h"

namespace fvss::formats {

bool is_core_section_type(std::uint32_t type) {
  return type == kSectionVertices || type == kSectionSurfaceIndices || type == kSectionSkirtIndices;
}

std::string section_type_name(std::uint32_t type) {
  std::string name;
  for (int i = 0; i < 4; ++i) {
    const char c = static_cast<char>((type >> (8 * i)) & 0xff);
    if (c < 0x21 || c > 0x7e) {
      char hex[16];
      std::snprintf(hex, sizeof hex, "0x%08x", type);
      return hex;
    }
    name += c;
  }
  return name;
}

namespace {

Status check_header_fields(const Tile& tile) {
  if (!tile.key.is_valid())
    return Error{"tile key " + std::to_string(tile.key.level) + "/" + std::to_string(tile.key.x) + "/" +
                 std::to_string(tile.key.y) + " is outside the quadtree"};
  if (!std::isfinite(tile.origin_x_m) || !std::isfinite(tile.origin_y_m)) return Error{"tile origin is not finite"};
  if (!(std::isfinite(tile.sample_spacing_m) && tile.sample_spacing_m > 0))
    return Error{"sample spacing is not a positive finite number"};
  if (tile.post_step == 0 || !std::has_single_bit(tile.post_step))
    return Error{"post step " + std::to_string(tile.post_step) + " is not a power of two"};
  if (tile.posts_per_side < 2) return Error{"posts per side " + std::to_string(tile.posts_per_side) + " is below 2"};
  if (!(std::isfinite(tile.error_budget_m) && tile.error_budget_m >= 0))
    return Error{"error budget is not a finite number >= 0"};
  if (!(std::isfinite(tile.measured_error_m) && tile.measured_error_m >= 0))
    return Error{"measured error is not a finite number >= 0"};
  if (!(std::isfinite(tile.min_height_m) && std::isfinite(tile.max_height_m) &&
        tile.min_height_m <= tile.max_height_m))
    return Error{"height range is not finite and ordered"};
  if (!std::isfinite(tile.mesh.height_offset_m)) return Error{"height offset is not finite"};
  if (!(std::isfinite(tile.mesh.height_step_m) && tile.mesh.height_step_m > 0))
    return Error{"height step is not a positive finite number"};
  return Ok{};
}

Status check_indices(const TileMesh& mesh) {
  if (mesh.vertices.size() > kMaxTileVertices)
    return Error{std::to_string(mesh.vertices.size()) + " vertices, more than a tile may have (" +
                 std::to_string(kMaxTileVertices) + ")"};
  if (mesh.indices.size() > kMaxTileIndices)
    return Error{std::to_string(mesh.indices.size()) + " indices, more than a tile may have (" +
                 std::to_string(kMaxTileIndices) + ")"};
  if (mesh.surface_vertex_count > mesh.vertices.size())
    return Error{"surface vertex count " + std::to_string(mesh.surface_vertex_count) + " exceeds vertex count " +
                 std::to_string(mesh.vertices.size())};
  if (mesh.surface_index_count > mesh.indices.size())
    return Error{"surface index count " + std::to_string(mesh.surface_index_count) + " exceeds index count " +
                 std::to_string(mesh.indices.size())};
  if (mesh.surface_index_count % 3 != 0 || mesh.indices.size() % 3 != 0)
    return Error{"index counts are not whole triangles"};
  for (std::size_t i = 0; i < mesh.indices.size(); ++i) {
    const bool surface = i < mesh.surface_index_count;
    const std::size_t limit = surface ? mesh.surface_vertex_count : mesh.vertices.size();
    if (mesh.indices[i] >= limit)
      return Error{std::string(surface ? "surface" : "skirt") + " index " + std::to_string(i) + " = " +
                   std::to_string(mesh.indices[i]) + " is out of range (" + std::to_string(limit) +
                   (surface ? " surface vertices)" : " vertices)")};
  }
  return Ok{};
}

Status check_vertices(const Tile& tile) {
  const std::uint64_t extent = std::uint64_t{tile.posts_per_side - 1u} * tile.post_step;
  for (std::size_t i = 0; i < tile.mesh.vertices.size(); ++i) {
    const MeshVertex& vertex = tile.mesh.vertices[i];
    if (vertex.u > extent || vertex.v > extent)
      return Error{"vertex " + std::to_string(i) + " u/v (" + std::to_string(vertex.u) + ", " +
                   std::to_string(vertex.v) + ") is outside the tile (0.." + std::to_string(extent) + ")"};
  }
  return Ok{};
}

Status check_references(const Tile& tile) {
  if (tile.child_paths.size() > kMaxChildPaths)
    return Error{std::to_string(tile.child_paths.size()) + " child paths (at most 4)"};
  for (const std::string& path : tile.child_paths)
    if (Status status = check_reference_path(path); !status) return Error{"child " + status.error()};
  if (tile.extra_sections.size() > kMaxExtraSections)
    return Error{std::to_string(tile.extra_sections.size()) + " extra sections (at most 4096)"};
  std::size_t extra_bytes = 0;
  for (const TileSection& section : tile.extra_sections) {
    if (is_core_section_type(section.type))
      return Error{"extra section uses the core type " + section_type_name(section.type)};
    extra_bytes += section.bytes.size();
  }
  if (extra_bytes > kMaxExtraSectionBytes)
    return Error{"extra sections hold " + std::to_string(extra_bytes) + " bytes (at most 128 MiB)"};
  return Ok{};
}

}  // namespace

Status check_tile(const Tile& tile) {
  if (Status status = check_header_fields(tile); !status) return status;
  if (Status status = check_vertices(tile); !status) return status;
  if (Status status = check_indices(tile.mesh); !status) return status;
  return check_references(tile);
}

Status check_surface_coverage(const Tile& tile) {
  // Doubled areas need up to 2 * 64 bits: (2^32)^2 per triangle, summed over millions.
  __extension__ using Wide = __int128;
  const auto& vertices = tile.mesh.vertices;
  const auto& indices = tile.mesh.indices;
  Wide covered = 0;
  for (std::size_t t = 0; t + 2 < tile.mesh.surface_index_count; t += 3) {
    const MeshVertex &a = vertices[indices[t]], &b = vertices[indices[t + 1]], &c = vertices[indices[t + 2]];
    const Wide area2 = Wide{std::int64_t{b.u} - a.u} * (std::int64_t{c.v} - a.v) -
                       Wide{std::int64_t{c.u} - a.u} * (std::int64_t{b.v} - a.v);
    if (area2 < 0) return Error{"surface triangle " + std::to_string(t / 3) + " is clockwise seen from above (folded)"};
    covered += area2;
  }
  const Wide extent = Wide{tile.posts_per_side - 1} * tile.post_step;
  if (covered != 2 * extent * extent) {
    const auto half = [](Wide doubled) {
      return std::to_string(static_cast<unsigned long long>(doubled / 2)) + (doubled % 2 ? ".5" : "");
    };
    return Error{"surface triangles cover " + half(covered) + " of the tile's " + half(2 * extent * extent) +
                 " square samples: a hole or an overlap"};
  }
  return Ok{};
}

}  // namespace fvss::formats
