// SurfaceDistance's hierarchy prunes only what cannot be nearer: its distance is the very
// number a scan of every triangle gives. The scan here builds one SurfaceDistance per
// triangle (a single-triangle mesh has nothing to prune) and takes the minimum, so both use
// the same point-triangle kernel and must agree bit for bit.
#include <gtest/gtest.h>

#include <random>

#include "pipeline/model/kitty_hawk.h"
#include "pipeline/model/mesh_cleanup.h"
#include "pipeline/model/mesh_distance.h"
#include "pipeline/model/model_optimiser.h"

using namespace fvss;
using P = std::array<double, 3>;

namespace {

struct Mesh {
  std::vector<float> positions;
  std::vector<std::uint32_t> indices;
};

double scanned_distance(const std::vector<pipeline::SurfaceDistance>& triangles, const P& p) {
  double best = std::numeric_limits<double>::infinity();
  for (const auto& t : triangles) best = std::min(best, t.distance(p));
  return best;
}

std::vector<pipeline::SurfaceDistance> one_per_triangle(const Mesh& mesh) {
  std::vector<pipeline::SurfaceDistance> triangles;
  for (std::size_t t = 0; t + 2 < mesh.indices.size(); t += 3)
    triangles.emplace_back(mesh.positions, std::span(mesh.indices).subspan(t, 3));
  return triangles;
}

// Points on, near and far from the mesh: its vertices, jittered vertices, and uniform points
// in its bounding box grown by its size on every side.
std::vector<P> probes(const Mesh& mesh, std::mt19937& rng, int count) {
  P lo{1e300, 1e300, 1e300}, hi{-1e300, -1e300, -1e300};
  for (std::size_t i = 0; i < mesh.positions.size(); ++i) {
    lo[i % 3] = std::min<double>(lo[i % 3], mesh.positions[i]);
    hi[i % 3] = std::max<double>(hi[i % 3], mesh.positions[i]);
  }
  const double size = std::max({hi[0] - lo[0], hi[1] - lo[1], hi[2] - lo[2]});
  std::uniform_int_distribution<std::size_t> vertex(0, mesh.positions.size() / 3 - 1);
  std::normal_distribution<double> jitter(0, 0.01 * size);
  std::vector<P> points;
  for (int k = 0; k < count; ++k) {
    const std::size_t v = vertex(rng);
    const P on{mesh.positions[3 * v], mesh.positions[3 * v + 1], mesh.positions[3 * v + 2]};
    points.push_back(on);
    points.push_back({on[0] + jitter(rng), on[1] + jitter(rng), on[2] + jitter(rng)});
    P far;
    for (int a = 0; a < 3; ++a) far[a] = std::uniform_real_distribution<double>(lo[a] - size, hi[a] + size)(rng);
    points.push_back(far);
  }
  return points;
}

void expect_exact(const Mesh& mesh, std::mt19937& rng, int count, const char* what) {
  const pipeline::SurfaceDistance fast(mesh.positions, mesh.indices);
  const auto triangles = one_per_triangle(mesh);
  for (const P& p : probes(mesh, rng, count))
    ASSERT_EQ(fast.distance(p), scanned_distance(triangles, p)) << what << " at " << p[0] << " " << p[1] << " " << p[2];
}

}  // namespace

TEST(SurfaceDistance, EqualsAScanOfEveryTriangleOnTheAircraftsLevels) {
  const auto optimised = pipeline::optimise_model(pipeline::make_kitty_hawk());
  ASSERT_TRUE(optimised.ok()) << optimised.error();
  std::mt19937 rng(7);
  int meshes = 0;
  for (const auto& mesh : optimised->model.meshes) {
    if (mesh.indices.size() < 30) continue;
    expect_exact({pipeline::dequantised_positions(mesh), mesh.indices}, rng, 60, "aircraft mesh");
    ++meshes;
  }
  EXPECT_GT(meshes, 10);
}

TEST(SurfaceDistance, EqualsAScanOnSoupsWithSlivers) {
  std::mt19937 rng(11);
  std::uniform_real_distribution<float> coord(-5, 5);
  Mesh soup;
  for (int t = 0; t < 600; ++t) {
    const auto base = static_cast<std::uint32_t>(soup.positions.size() / 3);
    const float x = coord(rng), y = coord(rng), z = coord(rng);
    // Ordinary, sliver (nearly collinear) and point-like triangles, and exact repeats.
    const float s = t % 3 == 0 ? 1.f : t % 3 == 1 ? 1e-4f : 1e-7f;
    soup.positions.insert(soup.positions.end(), {x, y, z, x + coord(rng) * 0.2f, y + coord(rng) * s, z,
                                                 x, y + coord(rng) * 0.2f, z + coord(rng) * s});
    soup.indices.insert(soup.indices.end(), {base, base + 1, base + 2});
    if (t % 50 == 0) soup.indices.insert(soup.indices.end(), {base, base + 1, base + 2});
  }
  expect_exact(soup, rng, 300, "soup");
  // A flat grid: many triangles tie for the nearest.
  Mesh grid;
  for (std::uint32_t j = 0; j < 20; ++j)
    for (std::uint32_t i = 0; i < 20; ++i) grid.positions.insert(grid.positions.end(), {float(i), float(j), 0.f});
  for (std::uint32_t j = 0; j + 1 < 20; ++j)
    for (std::uint32_t i = 0; i + 1 < 20; ++i) {
      const std::uint32_t v = j * 20 + i;
      grid.indices.insert(grid.indices.end(), {v, v + 1, v + 21, v, v + 21, v + 20});
    }
  expect_exact(grid, rng, 300, "grid");
}

TEST(SurfaceDistance, AMeshWithoutTrianglesIsInfinitelyFar) {
  const std::vector<float> positions{0, 0, 0};
  const pipeline::SurfaceDistance empty(positions, {});
  EXPECT_EQ(empty.distance({0, 0, 0}), std::numeric_limits<double>::infinity());
}
