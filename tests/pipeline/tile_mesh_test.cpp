// The meshing core: exact Delaunay insertion, border polylines, and tiles that hold their
// error budget against every finest sample they cover, on the finest and on coarse levels.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "formats/vertex_attributes.h"
#include "pipeline/assembly/sample_cache.h"
#include "pipeline/assembly/tile_builder.h"
#include "pipeline/assembly/tile_inputs.h"
#include "pipeline/mesh/border_polyline.h"
#include "pipeline/mesh/delaunay_tin.h"
#include "pipeline/mesh/error_measure.h"
#include "pipeline/mesh/greedy_mesher.h"
#include "pipeline/mesh/plane.h"
#include "pipeline/mesh/tile_verifier.h"
#include "tests/pipeline/analytic_surface.h"
#include "tests/support/shared_data.h"

namespace fvss::pipeline {
namespace {

using mesh::DelaunayTin;
using mesh::TinPoint;

// Delaunay: no vertex lies strictly inside any triangle's circumcircle (checked in long double,
// far from the integer coordinates' rounding).
bool is_delaunay(const DelaunayTin& tin) {
  for (int t = 0; t < tin.triangle_count(); ++t) {
    const TinPoint &a = tin.corner(t, 0), &b = tin.corner(t, 1), &c = tin.corner(t, 2);
    for (const TinPoint& d : tin.points()) {
      const long double adx = a.u - d.u, ady = a.v - d.v, bdx = b.u - d.u, bdy = b.v - d.v, cdx = c.u - d.u, cdy = c.v - d.v;
      const long double det = (adx * adx + ady * ady) * (bdx * cdy - cdx * bdy) +
                              (bdx * bdx + bdy * bdy) * (cdx * ady - adx * cdy) +
                              (cdx * cdx + cdy * cdy) * (adx * bdy - bdx * ady);
      if (det > 0.5L) return false;
    }
  }
  return true;
}

TEST(DelaunayTin, InsertionsKeepATriangulationOfTheSquareThatIsDelaunay) {
  DelaunayTin tin(64, 0, 0, 0, 0);
  tin.insert_on_boundary({20, 0, 0});
  tin.insert_on_boundary({64, 33, 0});
  std::uint32_t state = 12345;
  for (int k = 0; k < 200; ++k) {
    state = state * 1664525u + 1013904223u;
    const TinPoint p{static_cast<std::int32_t>(1 + (state >> 8) % 63), static_cast<std::int32_t>(1 + (state >> 20) % 63), 0};
    bool duplicate = false;
    for (const auto& q : tin.points()) duplicate |= q.u == p.u && q.v == p.v;
    if (duplicate) continue;
    for (int t = 0; t < tin.triangle_count(); ++t) {
      const auto &a = tin.corner(t, 0), &b = tin.corner(t, 1), &c = tin.corner(t, 2);
      if (mesh::orient(a, b, p) >= 0 && mesh::orient(b, c, p) >= 0 && mesh::orient(c, a, p) >= 0) {
        tin.insert_in_triangle(t, p);
        break;
      }
    }
  }
  std::int64_t area2 = 0;
  for (int t = 0; t < tin.triangle_count(); ++t) {
    const std::int64_t a = mesh::orient(tin.corner(t, 0), tin.corner(t, 1), tin.corner(t, 2));
    EXPECT_GT(a, 0) << "triangle " << t << " is degenerate or clockwise";
    area2 += a;
  }
  EXPECT_EQ(area2, 2 * 64 * 64) << "the triangles must tile the square exactly";
  EXPECT_TRUE(is_delaunay(tin));
}

TEST(BorderPolyline, KeepsEndpointsAndHoldsTheBudgetAfterQuantisation) {
  std::vector<float> z(513);
  for (std::size_t i = 0; i < z.size(); ++i) z[i] = static_cast<float>(100 * std::sin(i * 0.05) + 7 * std::sin(i * 0.013));
  const double budget = 0.5, step = 1.0 / 64;
  const auto r = mesh::simplify_border(z, budget, step);
  ASSERT_GE(r.kept.size(), 2u);
  EXPECT_EQ(r.kept.front(), 0);
  EXPECT_EQ(r.kept.back(), 512);
  EXPECT_LT(r.kept.size(), z.size() / 2) << "a smooth line must simplify";
  double worst = 0;
  for (std::size_t k = 0; k + 1 < r.kept.size(); ++k) {
    const int a = r.kept[k], b = r.kept[k + 1];
    const double za = mesh::quantise_height(z[a], step), zb = mesh::quantise_height(z[b], step);
    for (int i = a; i <= b; ++i) worst = std::max(worst, std::abs(z[i] - (za + (zb - za) * (i - a) / double(b - a))));
  }
  EXPECT_LE(worst, budget);
  EXPECT_DOUBLE_EQ(worst, r.max_error_m);
}

struct Fixture {
  test::AnalyticSurface surface;
  QuadtreePlan plan;
  std::optional<SampleCache> cache;
};

std::unique_ptr<Fixture> make_fixture(const std::string& name, double size_m, double spacing, double max_error) {
  auto f = std::unique_ptr<Fixture>(new Fixture{test::AnalyticSurface(size_m, size_m, spacing, test::rugged_terrain(800, 12, 7)), {}, {}});
  auto plan = make_plan(f->surface.info(), {std::nullopt, max_error});
  EXPECT_TRUE(plan.ok()) << plan.error();
  f->plan = *plan;
  WorkerPool pool(2);
  auto cache = SampleCache::create(f->surface, f->plan, (test::scratch_dir(name) / "samples.f32").string(), *single_process_cluster(), pool, nullptr);
  EXPECT_TRUE(cache.ok()) << cache.error();
  f->cache.emplace(std::move(*cache));
  return f;
}

// Independent re-measurement: every finest sample against the decoded-height mesh.
double brute_force_error(const SampleGrid& grid, const formats::Tile& tile, std::int64_t c0, std::int64_t r0) {
  const auto& m = tile.mesh;
  const std::int32_t size = static_cast<std::int32_t>(tile.post_step * (tile.posts_per_side - 1));
  auto block = read_block(grid, c0, r0, size + 1, size + 1);
  EXPECT_TRUE(block.ok());
  std::vector<TinPoint> pts;
  for (const auto& v : m.vertices)
    pts.push_back({static_cast<std::int32_t>(v.u), static_cast<std::int32_t>(v.v), formats::vertex_height_m(m, v)});
  double worst = 0;
  for (std::uint32_t k = 0; k < m.surface_index_count; k += 3) {
    const auto &a = pts[m.indices[k]], &b = pts[m.indices[k + 1]], &c = pts[m.indices[k + 2]];
    const long double area = mesh::orient(a, b, c);
    for (std::int32_t v = std::min({a.v, b.v, c.v}); v <= std::max({a.v, b.v, c.v}); ++v)
      for (std::int32_t u = std::min({a.u, b.u, c.u}); u <= std::max({a.u, b.u, c.u}); ++u) {
        const TinPoint p{u, v, 0};
        const long double wa = mesh::orient(b, c, p), wb = mesh::orient(c, a, p), wc = mesh::orient(a, b, p);
        if (wa < 0 || wb < 0 || wc < 0) continue;
        const long double z = (wa * a.z + wb * b.z + wc * c.z) / area;
        worst = std::max(worst, static_cast<double>(std::abs(block->at(c0 + u, r0 + v) - z)));
      }
  }
  return worst;
}

TEST(TileBuilder, EveryTileOfEveryLevelHoldsItsBudgetAgainstEveryFinestSample) {
  // 1024 x 1024 posts at 10 m: 2 levels below the root, 21 tiles.
  auto f = make_fixture("tile_builder_budget", 10230, 10, 1.0);
  ASSERT_EQ(f->plan.finest_level, 2);
  for (int level = 0; level <= f->plan.finest_level; ++level) {
    auto params = level_params(f->plan, level, f->cache->height_range().min_m, f->cache->height_range().max_m);
    ASSERT_TRUE(params.ok()) << params.error();
    for (const auto& key : f->plan.tiles_of_level(level)) {
      auto built = build_tile(f->plan, *params, *f->cache, key);
      ASSERT_TRUE(built.ok()) << built.error();
      const auto& tile = built->tile;
      EXPECT_LE(tile.measured_error_m, tile.error_budget_m);
      // The brute force uses long double barycentrics, the builder double planes: they agree
      // to far better than 1e-6 m on heights of a few hundred metres.
      const double truth = brute_force_error(*f->cache, tile, f->plan.first_column(key), f->plan.first_row(key));
      EXPECT_LE(truth, tile.error_budget_m + 1e-6) << "level " << level;
      EXPECT_NEAR(truth, tile.measured_error_m, 1e-4) << "level " << level;
      EXPECT_LT(tile.mesh.surface_index_count / 3, 2u * 256 * 256 / 4) << "the tile must simplify";
    }
  }
}

TEST(QuadtreePlan, DefaultSpacingIsTheSourcesNominalOneAndSavesALevelWhenTheFrameWidensTheData) {
  // UTM's scale factor 0.9996 against a local TM with k = 1: 30 m posts measure 30.012 m.
  EXPECT_EQ(default_spacing_m(30.012, 9956.5, 14144.5), 30.0);
  EXPECT_EQ(default_spacing_m(9.99712, 5000, 5000), 10.0);
  // 8192 intervals of 30 m turned 0.5% wider by the frame: at 30 m they need 2^6 tiles a side
  // (one level more); 30.16 m fits them in 2^5 and stays within the 1.75% tolerance.
  const double extent = 8192 * 30.0 * 1.005;
  const double fitted = default_spacing_m(30.0, extent, 1000);
  EXPECT_GT(fitted, 30.0);
  EXPECT_LE(fitted, 30.0 * kSpacingFitTolerance);
  EXPECT_LE(extent / fitted, 8192.0);
  // A data extent that needs more than the tolerance keeps its spacing and its level.
  EXPECT_EQ(default_spacing_m(30.0, 8192 * 30.0 * 1.05, 1000), 30.0);
}

// One tile side's locked border vertices, as the builder makes them.
std::vector<mesh::Sample> border_side(const std::vector<float>& line, double budget, double step, bool along_u,
                                      std::int32_t fixed) {
  const auto kept = mesh::simplify_border(line, budget - 1e-9, step).kept;
  std::vector<mesh::Sample> out;
  for (std::size_t k = 1; k + 1 < kept.size(); ++k)
    out.push_back(along_u ? mesh::Sample{kept[k], fixed, line[kept[k]]} : mesh::Sample{fixed, kept[k], line[kept[k]]});
  return out;
}

// The verifier skips cells whose bound cannot exceed the budget: each round it must flag
// exactly the triangles that a visit of every sample finds over budget, with the same error,
// and its final maximum must be that visit's maximum to the last bit (what the tile records).
TEST(TileVerifier, FlagsWhatAFullMeasurementFlagsAndFindsTheSameMaximumBitForBit) {
  auto f = make_fixture("tile_verifier_exact", 10230, 10, 1.0);
  for (int level = 0; level < f->plan.finest_level; ++level) {
    auto params = level_params(f->plan, level, f->cache->height_range().min_m, f->cache->height_range().max_m);
    ASSERT_TRUE(params.ok()) << params.error();
    const double budget = params->budget_m, step = params->height_step_m;
    const auto key = f->plan.tiles_of_level(level).front();
    const auto stride = static_cast<std::int32_t>(f->plan.post_step(level));
    const mesh::TileSamples samples{f->plan.first_column(key), f->plan.first_row(key),
                                    static_cast<std::int32_t>(f->plan.tile_samples(level))};
    auto in = read_tile_inputs(*f->cache, samples.first_column, samples.first_row, samples.size, stride, budget / 4);
    ASSERT_TRUE(in.ok()) << in.error();
    ASSERT_GT(in->cells.cells, 0);
    mesh::GreedyMesher mesher(in->candidates(),
                              {border_side(in->south_m, budget, step, true, 0), border_side(in->east_m, budget, step, false, samples.size),
                               border_side(in->north_m, budget, step, true, samples.size), border_side(in->west_m, budget, step, false, 0)},
                              step);
    mesher.add_extras(in->cell_extremes);
    mesh::TileVerifier verifier(*f->cache, samples, in->cells, {in->south_m, in->east_m, in->north_m, in->west_m}, mesher);
    mesher.refine(budget);
    int rounds = 0;
    for (;; ++rounds) {
      ASSERT_LT(rounds, 100) << "level " << level << ": verification does not converge";
      auto full = mesh::measure_mesh_error(*f->cache, samples, mesher.tin().points(), mesher.tin().triangles());
      ASSERT_TRUE(full.ok()) << full.error();
      auto flagged = verifier.violators(budget);
      ASSERT_TRUE(flagged.ok()) << flagged.error();
      std::vector<int> expected;
      for (std::size_t t = 0; t < full->triangle_error_m.size(); ++t)
        if (full->triangle_error_m[t] > budget) expected.push_back(static_cast<int>(t));
      std::vector<int> got;
      for (const auto& v : *flagged) {
        got.push_back(v.triangle);
        const TinPoint p{v.sample.u, v.sample.v, 0};
        const auto &a = mesher.tin().corner(v.triangle, 0), &b = mesher.tin().corner(v.triangle, 1), &c = mesher.tin().corner(v.triangle, 2);
        EXPECT_TRUE(mesh::orient(a, b, p) >= 0 && mesh::orient(b, c, p) >= 0 && mesh::orient(c, a, p) >= 0);
        const double e = std::abs(v.sample.z - mesh::plane_through(a, b, c).at(v.sample.u, v.sample.v));
        EXPECT_EQ(e, full->triangle_error_m[static_cast<std::size_t>(v.triangle)]) << "the flagged sample is the farthest";
      }
      std::sort(got.begin(), got.end());
      ASSERT_EQ(got, expected) << "level " << level << " round " << rounds;
      if (flagged->empty()) {
        auto max = verifier.max_error(budget);
        ASSERT_TRUE(max.ok()) << max.error();
        EXPECT_EQ(*max, full->max_error_m) << "level " << level;
        EXPECT_LE(*max, budget);
        break;
      }
      std::vector<mesh::Sample> extra;
      std::vector<int> containing;
      for (const auto& v : *flagged) {
        extra.push_back(v.sample);
        containing.push_back(v.triangle);
      }
      mesher.add_extras(extra, containing);
      ASSERT_GT(mesher.refine(budget), 0);
    }
    const auto total = static_cast<std::uint64_t>(samples.size + 1) * static_cast<std::uint64_t>(samples.size + 1);
    EXPECT_LT(verifier.samples_measured(), total) << "level " << level << ": the bound skipped no cell";
  }
}

}  // namespace
}  // namespace fvss::pipeline
