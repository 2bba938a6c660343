#include "pipeline/model/mesh_stats.h"

#include <meshoptimizer.h>

#include <cstdio>

#include "formats/model_codec.h"

namespace fvss::pipeline {

namespace {

std::vector<float> positions_of(const formats::ModelMesh& mesh) {
  std::vector<float> out;
  out.reserve(mesh.vertices.size() * 3);
  for (const auto& v : mesh.vertices)
    for (float c : formats::vertex_position(mesh, v)) out.push_back(c);
  return out;
}

}  // namespace

MeshStats measure_meshes(const std::vector<const formats::ModelMesh*>& meshes) {
  MeshStats stats;
  double transformed = 0, shaded = 0, covered = 0, fetched = 0, buffer = 0;
  for (const formats::ModelMesh* mesh : meshes) {
    const std::size_t triangles = mesh->indices.size() / 3, vertices = mesh->vertices.size();
    stats.triangles += triangles;
    stats.vertices += vertices;
    stats.draw_calls += 1;
    stats.gpu_bytes += vertices * kDrawnVertexBytes + mesh->indices.size() * (vertices <= 65536 ? 2 : 4);
    if (triangles == 0) continue;
    const auto cache = meshopt_analyzeVertexCache(mesh->indices.data(), mesh->indices.size(), vertices, 16, 0, 0);
    transformed += cache.vertices_transformed;
    const auto positions = positions_of(*mesh);
    const auto overdraw =
        meshopt_analyzeOverdraw(mesh->indices.data(), mesh->indices.size(), positions.data(), vertices, 12);
    shaded += overdraw.pixels_shaded;
    covered += overdraw.pixels_covered;
    const auto fetch = meshopt_analyzeVertexFetch(mesh->indices.data(), mesh->indices.size(), vertices, kDrawnVertexBytes);
    fetched += fetch.bytes_fetched;
    buffer += static_cast<double>(vertices) * kDrawnVertexBytes;
  }
  stats.acmr = stats.triangles ? transformed / stats.triangles : 0;
  stats.overdraw = covered > 0 ? shaded / covered : 0;
  stats.overfetch = buffer > 0 ? fetched / buffer : 0;
  return stats;
}

std::string describe_change(const std::string& step, const MeshStats& b, const MeshStats& a) {
  char text[400];
  std::snprintf(text, sizeof text,
                "%-34s triangles %7zu -> %7zu  vertices %7zu -> %7zu  draw calls %4zu -> %4zu  bytes %9zu -> %9zu  "
                "ACMR %.3f -> %.3f  overdraw %.3f -> %.3f  overfetch %.3f -> %.3f",
                step.c_str(), b.triangles, a.triangles, b.vertices, a.vertices, b.draw_calls, a.draw_calls, b.gpu_bytes,
                a.gpu_bytes, b.acmr, a.acmr, b.overdraw, a.overdraw, b.overfetch, a.overfetch);
  return text;
}

}  // namespace fvss::pipeline
