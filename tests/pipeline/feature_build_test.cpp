// Builds with vector features (fvss-db build --features), on an analytic rough terrain: what a
// runway, a lake and crossing runways must be in the database, measured in the tiles' own
// meshes against the features' rules computed here from the feature geometry (not from the
// build's feature code), and check proving the database sound.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <limits>
#include <numbers>
#include <optional>

#include "formats/database.h"
#include "formats/height_query.h"
#include "formats/model_codec.h"
#include "pipeline/assembly/build_driver.h"
#include "pipeline/check/db_check.h"
#include "pipeline/visual/feature_paint.h"
#include "pipeline/visual/runway_markings.h"
#include "tests/fdm/fdm_test_support.h"
#include "tests/pipeline/analytic_surface.h"
#include "tests/pipeline/db_files.h"
#include "tests/support/shared_data.h"

namespace fvss::pipeline {
namespace {

namespace fs = std::filesystem;
using formats::FramePoint;

// 5110 x 5110 m at 10 m posts: 2 x 2 finest tiles of 2560 m, their common corner at (2560, 2560).
test::AnalyticSurface rough_terrain() { return test::AnalyticSurface(5110, 5110, 10, test::rugged_terrain(300, 12, 11)); }

// A rectangle centred at c, `length` along the direction `heading` (radians from east), `width` across.
Ring rectangle(FramePoint c, double length, double width, double heading) {
  const double ux = std::cos(heading), uy = std::sin(heading);
  const double hl = length / 2, hw = width / 2;
  Ring r;
  for (auto [a, b] : {std::pair{-hl, -hw}, {hl, -hw}, {hl, hw}, {-hl, hw}})
    r.push_back({c.x_m + a * ux - b * uy, c.y_m + a * uy + b * ux});
  return r;  // counter-clockwise
}

Feature runway(FramePoint c, double length, double heading, double z0, double z1, const char* name) {
  Feature f;
  f.kind = FeatureClass::kRunway;
  f.name = name;
  f.polygon = {rectangle(c, length, 45, heading)};
  const double ux = std::cos(heading), uy = std::sin(heading);
  f.profile = {{{c.x_m - length / 2 * ux, c.y_m - length / 2 * uy}, z0}, {{c.x_m + length / 2 * ux, c.y_m + length / 2 * uy}, z1}};
  return f;
}

// The runway's rule, from its own numbers: linear along the axis between the thresholds.
double runway_rule(const Feature& f, FramePoint p) {
  const auto& a = f.profile.front();
  const auto& b = f.profile.back();
  const double dx = b.at.x_m - a.at.x_m, dy = b.at.y_m - a.at.y_m;
  const double t = std::clamp(((p.x_m - a.at.x_m) * dx + (p.y_m - a.at.y_m) * dy) / (dx * dx + dy * dy), 0.0, 1.0);
  return a.elevation_m + t * (b.elevation_m - a.elevation_m);
}

bool inside_convex(const Ring& r, FramePoint p, double margin_m) {
  for (std::size_t i = 0; i < r.size(); ++i) {
    const FramePoint &a = r[i], &b = r[(i + 1) % r.size()];
    const double ex = b.x_m - a.x_m, ey = b.y_m - a.y_m, len = std::hypot(ex, ey);
    if ((ex * (p.y_m - a.y_m) - ey * (p.x_m - a.x_m)) / len < margin_m) return false;
  }
  return true;
}

struct Built {
  fs::path dir;
  formats::Manifest manifest;
};

Result<Built> build(const std::string& name, const test::AnalyticSurface& surface, const FeatureSet& set, int threads = 2) {
  BuildOptions o;
  o.output_dir = (test::scratch_dir(name) / "db").string();
  o.plan.max_error_m = 0.5;
  o.threads = threads;
  o.progress = false;
  o.created_by = "feature_build_test";
  o.name = "features";
  o.features = &set;
  o.features_record.path = "synthetic.geojson";
  o.features_record.sha256 = std::string(64, 'a');
  o.feature_band_m = 40;
  auto report = build_database(surface, o);
  if (!report) return report.take_error();
  return Built{o.output_dir, report->manifest};
}

// The finest tiles' surface triangles in the frame.
struct Triangle {
  std::array<FramePoint, 3> p;
  std::array<double, 3> z;
};

std::vector<Triangle> finest_triangles(const Built& b) {
  auto db = formats::Database::open(b.dir);
  EXPECT_TRUE(db.ok()) << db.error();
  std::vector<Triangle> out;
  const int finest = static_cast<int>(b.manifest.levels.size()) - 1;
  for (std::uint32_t y = 0; y < 2; ++y)
    for (std::uint32_t x = 0; x < 2; ++x) {
      auto tile = db->read_tile({finest, x, y});
      EXPECT_TRUE(tile.ok()) << tile.error();
      if (!tile) continue;
      const auto& m = tile->mesh;
      for (std::uint32_t i = 0; i + 2 < m.surface_index_count; i += 3) {
        Triangle t;
        for (int k = 0; k < 3; ++k) {
          const auto& v = m.vertices[m.indices[i + k]];
          t.p[k] = {tile->origin_x_m + v.u * tile->sample_spacing_m, tile->origin_y_m + v.v * tile->sample_spacing_m};
          t.z[k] = m.height_offset_m + v.height_q * m.height_step_m;
        }
        out.push_back(t);
      }
    }
  return out;
}

std::optional<double> height_at(const std::vector<Triangle>& mesh, FramePoint q) {
  for (const Triangle& t : mesh) {
    const auto &a = t.p[0], &b = t.p[1], &c = t.p[2];
    const double d = (b.y_m - c.y_m) * (a.x_m - c.x_m) + (c.x_m - b.x_m) * (a.y_m - c.y_m);
    const double l0 = ((b.y_m - c.y_m) * (q.x_m - c.x_m) + (c.x_m - b.x_m) * (q.y_m - c.y_m)) / d;
    const double l1 = ((c.y_m - a.y_m) * (q.x_m - c.x_m) + (a.x_m - c.x_m) * (q.y_m - c.y_m)) / d;
    const double l2 = 1 - l0 - l1;
    if (l0 >= -1e-12 && l1 >= -1e-12 && l2 >= -1e-12) return l0 * t.z[0] + l1 * t.z[1] + l2 * t.z[2];
  }
  return std::nullopt;
}

// Whether the mesh has a chain of edges along a-b: at points every 0.5 m along it, the mesh's
// triangles on both sides meet there without any triangle straddling the line (an edge on the
// line means no triangle has corners strictly on both sides near it).
int straddling_triangles(const std::vector<Triangle>& mesh, FramePoint a, FramePoint b, double tolerance_m) {
  const double ex = b.x_m - a.x_m, ey = b.y_m - a.y_m, len = std::hypot(ex, ey);
  int count = 0;
  for (const Triangle& t : mesh) {
    bool above = false, below = false, along = false;
    for (const auto& p : t.p) {
      const double side = (ex * (p.y_m - a.y_m) - ey * (p.x_m - a.x_m)) / len;
      const double s = (ex * (p.x_m - a.x_m) + ey * (p.y_m - a.y_m)) / len;
      above |= side > tolerance_m;
      below |= side < -tolerance_m;
      along |= s > 1 && s < len - 1;
    }
    count += above && below && along;
  }
  return count;
}

CheckReport checked(const Built& b, const test::AnalyticSurface& surface, const FeatureSet& set) {
  CheckOptions check;
  check.sources = &surface;
  check.features = &set;
  auto result = check_database(b.dir.string(), check);
  EXPECT_TRUE(result.ok()) << result.error();
  return result ? *result : CheckReport{};
}

// A 1,500 m runway at 30 degrees across the corner the four finest tiles share, rising 6 m.
FeatureSet corner_runway() {
  FeatureSet set{"synthetic", {runway({2560, 2560}, 1500, 0.5236, 140, 146, "corner runway")}};
  return set;
}

TEST(FeatureBuild, RunwayOnRoughTerrainFollowsItsProfileWithinACentimetreWithExactEdges) {
  const auto surface = rough_terrain();
  const FeatureSet set = corner_runway();
  auto b = build("features_runway", surface, set);
  ASSERT_TRUE(b.ok()) << b.error();
  ASSERT_TRUE(b->manifest.features.has_value());
  EXPECT_GT(b->manifest.features->segments, 4u) << "the runway's 4 sides are split at the tile borders they cross";
  EXPECT_GT(b->manifest.features->max_cut_m + b->manifest.features->max_fill_m, 1.0) << "rough terrain was levelled";
  const auto mesh = finest_triangles(*b);
  const Feature& r = set.features[0];
  // Every point of the mesh inside the runway, on a 2 m grid over its bounding box.
  int inside = 0;
  double worst = 0;
  for (double y = 2560 - 800; y <= 2560 + 800; y += 2)
    for (double x = 2560 - 800; x <= 2560 + 800; x += 2) {
      const FramePoint p{x, y};
      if (!inside_convex(r.polygon[0], p, 0.05)) continue;  // a lattice unit (1 cm) off the edge: the rounding
      auto z = height_at(mesh, p);
      ASSERT_TRUE(z.has_value());
      worst = std::max(worst, std::abs(*z - runway_rule(r, p)));
      ++inside;
    }
  EXPECT_GT(inside, 15000);
  EXPECT_LE(worst, 0.01) << "a runway is flat across and follows its profile along";
  // Its sides are mesh edges: no triangle straddles them.
  for (std::size_t i = 0; i < 4; ++i)
    EXPECT_EQ(straddling_triangles(mesh, r.polygon[0][i], r.polygon[0][(i + 1) % 4], 0.03), 0) << "side " << i;
  // The band blends continuously into the terrain: just outside an edge the surface is the
  // edge's height, and across the band it never jumps.
  const FramePoint mid = {2560, 2560};
  const double nx = -std::sin(0.5236), ny = std::cos(0.5236);
  double previous = *height_at(mesh, mid);
  for (double d = 0.5; d <= 60; d += 0.5) {
    const double z = *height_at(mesh, {mid.x_m + d * nx, mid.y_m + d * ny});
    EXPECT_LE(std::abs(z - previous), 1.0) << "a step at " << d << " m from the centreline";
    previous = z;
  }
  const CheckReport report = checked(*b, surface, set);
  EXPECT_TRUE(report.ok()) << report.failures.front();
  EXPECT_EQ(report.borders_compared, 4u + 0u) << "the 4 finest borders (and none at the root)";
  EXPECT_GT(report.outline_segments_checked, 4u);
}

TEST(FeatureBuild, ALakeWithoutElevationIsFlatAtItsShoresLowestPost) {
  const auto surface = rough_terrain();
  Feature lake;
  lake.kind = FeatureClass::kWater;
  lake.name = "lake";
  for (int k = 0; k < 24; ++k) {
    const double a = 2 * M_PI * k / 24;
    lake.polygon.resize(1);
    lake.polygon[0].push_back({1300 + 400 * std::cos(a), 3700 + 250 * std::sin(a)});
  }
  const FeatureSet set{"synthetic", {lake}};
  auto b = build("features_lake", surface, set);
  ASSERT_TRUE(b.ok()) << b.error();
  // The shore's lowest post: the lowest post outside the outline within a spacing (10 m) of it,
  // from the terrain's formula.
  const auto height = test::rugged_terrain(300, 12, 11);
  const Ring& ring = set.features[0].polygon[0];
  auto distance = [&](FramePoint p) {
    double best = 1e9;
    for (std::size_t i = 0; i < ring.size(); ++i) {
      const auto &a = ring[i], &c = ring[(i + 1) % ring.size()];
      const double ex = c.x_m - a.x_m, ey = c.y_m - a.y_m;
      const double t = std::clamp(((p.x_m - a.x_m) * ex + (p.y_m - a.y_m) * ey) / (ex * ex + ey * ey), 0.0, 1.0);
      best = std::min(best, std::hypot(p.x_m - a.x_m - t * ex, p.y_m - a.y_m - t * ey));
    }
    return best;
  };
  double shore = std::numeric_limits<double>::infinity();
  for (double y = 3400; y <= 4000; y += 10)
    for (double x = 850; x <= 1750; x += 10)
      if (!inside_convex(ring, {x, y}, 0) && distance({x, y}) <= 10) shore = std::min(shore, static_cast<double>(static_cast<float>(height(x, y))));
  const auto mesh = finest_triangles(*b);
  double lo = 1e9, hi = -1e9;
  for (double y = 3460; y <= 3940; y += 3)
    for (double x = 910; x <= 1690; x += 3) {
      if (!inside_convex(ring, {x, y}, 0.05)) continue;
      const double z = *height_at(mesh, {x, y});
      lo = std::min(lo, z);
      hi = std::max(hi, z);
    }
  EXPECT_LE(hi - lo, 0.01) << "a lake is flat";
  EXPECT_NEAR(lo, shore, 0.01) << "at its shore's lowest post";
  const CheckReport report = checked(*b, surface, set);
  EXPECT_TRUE(report.ok()) << report.failures.front();
}

TEST(FeatureBuild, CrossingRunwaysAreBothFlatAndBothOutlinesAreEdges) {
  const auto surface = rough_terrain();
  FeatureSet set{"synthetic",
                 {runway({1800, 1800}, 1200, 0.3, 150, 150, "09/27"), runway({1800, 1800}, 1000, 1.6, 150, 150, "18/36")}};
  auto b = build("features_crossing", surface, set);
  ASSERT_TRUE(b.ok()) << b.error();
  const auto mesh = finest_triangles(*b);
  double worst = 0;
  for (double y = 1200; y <= 2400; y += 2)
    for (double x = 1200; x <= 2400; x += 2) {
      const FramePoint p{x, y};
      if (!inside_convex(set.features[0].polygon[0], p, 0.05) && !inside_convex(set.features[1].polygon[0], p, 0.05)) continue;
      worst = std::max(worst, std::abs(*height_at(mesh, p) - 150));
    }
  EXPECT_LE(worst, 0.01);
  for (const Feature& f : set.features)
    for (std::size_t i = 0; i < 4; ++i) {
      // Each side up to where the other runway covers it: the crossing runway's own edges cut
      // the middle, so check the outer parts (from each corner 300 m in).
      const FramePoint &a = f.polygon[0][i], &c = f.polygon[0][(i + 1) % 4];
      const double len = std::hypot(c.x_m - a.x_m, c.y_m - a.y_m);
      if (len < 100) {
        EXPECT_EQ(straddling_triangles(mesh, a, c, 0.03), 0) << f.name << " threshold " << i;
        continue;
      }
      const FramePoint a1{a.x_m + (c.x_m - a.x_m) * 300 / len, a.y_m + (c.y_m - a.y_m) * 300 / len};
      EXPECT_EQ(straddling_triangles(mesh, a, a1, 0.03), 0) << f.name << " side " << i;
    }
  const CheckReport report = checked(*b, surface, set);
  EXPECT_TRUE(report.ok()) << report.failures.front();
}

// The marked runway surface (runway_markings.h) of a 3,200 m runway named "06/24": its model
// round-trips through the model codec, lies along the runway at its rule, and its texture has
// ICAO's markings where Annex 14 puts them, measured here in metres along and across.
TEST(RunwayMarkings, TheDecalCarriesThresholdDesignatorsAndCentrelineWhereAnnex14PutsThem) {
  Feature f = runway({5000, 5000}, 3200, 0.3, 52, 60, "ZYTX 06/24");
  const FeatureSet set{"synthetic", {f}};
  const FeatureField field = FeatureField::outlines(set);
  const auto decals = runway_decals(field);
  ASSERT_EQ(decals.size(), 1u);
  const RunwayDecal& d = decals[0];
  EXPECT_EQ(d.path, "models/runway_0.fvm");
  EXPECT_NEAR(d.heading_rad, 0.3, 1e-9);
  EXPECT_NEAR(d.origin_z_m, 52, 1e-9) << "its first end at the first threshold's elevation";
  const formats::Model model = decal_model(d);
  auto decoded = formats::decode_model(formats::encode_model(model));
  ASSERT_TRUE(decoded.ok()) << decoded.error();
  EXPECT_EQ(*decoded, model);
  const auto& t = model.textures.at(0);
  ASSERT_EQ(t.width * t.height * 4, t.rgba.size());
  // Paint at (x along from the first end, y across, left positive)?
  auto painted = [&](double x, double y) {
    const auto j = static_cast<std::size_t>(x / 3200 * t.height), i = static_cast<std::size_t>((y + 22.5) / 45 * t.width);
    return t.rgba[4 * (j * t.width + i)] > 150;
  };
  EXPECT_TRUE(painted(20, 20.1)) << "the outermost threshold stripe";
  EXPECT_TRUE(painted(20, -20.1));
  EXPECT_FALSE(painted(20, 0)) << "the threshold's central gap";
  EXPECT_FALSE(painted(3, 10)) << "the first 6 m are bare";
  EXPECT_TRUE(painted(84, 0)) << "a centreline stripe (69-99 m)";
  EXPECT_FALSE(painted(109, 0)) << "its gap";
  // "06" at 48-57 m: the 0's middle is bare, the 6's middle bar painted (seven segments, 9 m tall).
  EXPECT_FALSE(painted(52.5, 2.25));
  EXPECT_TRUE(painted(52.5, -2.25));
  // "24" at the far end, as seen from there: the 4's upper-left stroke, the 2's has none.
  EXPECT_TRUE(painted(3200 - 55, 0.75 + 0.3)) << "the 4 (to the right of a pilot landing on 24, left of the axis)";
  EXPECT_TRUE(painted(410, 14)) << "the aiming point, 400 m in";
  EXPECT_TRUE(painted(1600, 22.2)) << "the side stripe";
  // The strip lies on the rule: 8 cm above it at both ends.
  const auto& mesh = d.model.meshes.at(0);
  const auto z_of = [&](const formats::ModelVertex& v) { return mesh.position_offset_m[2] + v.position_q[2] * mesh.position_step_m[2]; };
  EXPECT_NEAR(z_of(mesh.vertices.front()), 0.08, 0.001);
  EXPECT_NEAR(z_of(mesh.vertices.back()), 60 - 52 + 0.08, 0.001);
}

TEST(FeatureBuild, IsByteIdenticalWhateverTheThreadCount) {
  const auto surface = rough_terrain();
  FeatureSet set = corner_runway();
  set.features.push_back(runway({1800, 1800}, 1000, 1.6, 150, 150, "crossing"));
  auto one = build("features_threads_1", surface, set, 1);
  auto two = build("features_threads_2", surface, set, 2);
  ASSERT_TRUE(one.ok() && two.ok());
  const auto a = test::read_tree(one->dir), b = test::read_tree(two->dir);
  ASSERT_EQ(a.size(), b.size());
  for (const auto& [path, bytes] : a) {
    ASSERT_TRUE(b.count(path)) << path;
    EXPECT_TRUE(bytes == b.at(path)) << path << " differs between a 1-thread and a 2-thread build";
  }
}

TEST(FeatureBuild, CheckFailsADatabaseWhoseOutlinesAreNotItsMeshEdges) {
  const auto surface = rough_terrain();
  const FeatureSet set = corner_runway();
  auto b = build("features_moved", surface, set);
  ASSERT_TRUE(b.ok()) << b.error();
  FeatureSet moved = set;  // the same runway 5 m north: not the database's outlines
  for (auto& p : moved.features[0].polygon[0]) p.y_m += 5;
  for (auto& p : moved.features[0].profile) p.at.y_m += 5;
  CheckOptions check;
  check.features = &moved;
  auto result = check_database(b->dir.string(), check);
  ASSERT_TRUE(result.ok()) << result.error();
  ASSERT_FALSE(result->ok());
  EXPECT_NE(result->failures.front().find("feature outline"), std::string::npos) << result->failures.front();
}

// The flight model standing and rolling on the built runway, its wheels on the finest tiles'
// meshes through the height query every client uses (formats/height_query.h): at rest on the
// sloping runway no jitter and no sinking; the autopilot's take-off from the threshold lifts
// off before the runway's end.
class OnTheRunway : public ::testing::Test {
 protected:
  void SetUp() override {
    // One scratch directory a test: ctest runs them as parallel processes.
    auto b = build(std::string("features_fdm_") + ::testing::UnitTest::GetInstance()->current_test_info()->name(), surface_,
                   set_);
    ASSERT_TRUE(b.ok()) << b.error();
    auto db = formats::Database::open(b->dir);
    ASSERT_TRUE(db.ok()) << db.error();
    const int finest = static_cast<int>(b->manifest.levels.size()) - 1;
    for (std::uint32_t y = 0; y < 2; ++y)
      for (std::uint32_t x = 0; x < 2; ++x) {
        auto tile = db->read_tile({finest, x, y});
        ASSERT_TRUE(tile.ok()) << tile.error();
        fields_.emplace_back(*tile);
      }
  }
  // The simulation's local frame is the database frame's (north = y, east = x).
  fdm::SimulationOptions on_tiles() const {
    fdm::SimulationOptions o;
    o.terrain = [this](double north, double east) -> std::optional<double> {
      for (const auto& f : fields_)
        if (auto z = f.height_at(east, north)) return z;
      return std::nullopt;
    };
    return o;
  }
  const test::AnalyticSurface surface_ = rough_terrain();
  const FeatureSet set_ = corner_runway();
  std::vector<formats::TileHeightField> fields_;
};

TEST_F(OnTheRunway, AtRestThereIsNoJitterAndNoSinking) {
  auto sim = test::make_simulation(test::shipped_vehicle("kitty_hawk_500.json"), on_tiles());
  ASSERT_TRUE(sim);
  fdm::InitialCondition ic;
  ic.on_ground = true;
  ic.north = 2560 - 400 * std::sin(0.5236);  // 400 m down the runway from its middle, on the centreline
  ic.east = 2560 - 400 * std::cos(0.5236);
  ic.heading = M_PI / 2 - 0.5236;  // along the runway (heading from north)
  ic.controls.ignition = false;
  ic.controls.brake_left = ic.controls.brake_right = 1;
  ASSERT_TRUE(sim->reset(ic).ok());
  double lowest = 1e9, highest = -1e9;
  Eigen::Vector3d at_10s = Eigen::Vector3d::Zero();
  for (int i = 0; i < 120 * 60; ++i) {
    sim->step();
    const auto& o = sim->outputs();
    ASSERT_FALSE(o.crashed) << o.crash_detail;
    if (i == 120 * 10) at_10s = o.position_ned;
    if (i < 120 * 10) continue;
    lowest = std::min(lowest, o.altitude);
    highest = std::max(highest, o.altitude);
  }
  EXPECT_LT(highest - lowest, 0.001) << "no jitter and no sinking over 50 s";
  EXPECT_LT((sim->outputs().position_ned - at_10s).norm(), 0.01) << "the brakes hold it on the slope";
  // It stands on the runway's own level: the rule under it plus the gear's static height.
  const double rule = runway_rule(set_.features[0], {ic.east, ic.north});
  // The gear's static height by hand (tests/fdm/ground_test.cpp): 1.25 m less the main legs' 0.079 m.
  EXPECT_NEAR(sim->outputs().altitude - rule, 1.171, 0.01) << "the gear's static height above the runway";
}

TEST_F(OnTheRunway, TheTakeOffFromTheThresholdLiftsOffBeforeTheEnd) {
  auto sim = test::make_simulation(test::shipped_vehicle("kitty_hawk_500.json"), on_tiles());
  ASSERT_TRUE(sim);
  const double along_x = std::cos(0.5236), along_y = std::sin(0.5236);
  fdm::InitialCondition ic;
  ic.on_ground = true;
  ic.north = 2560 - 740 * along_y;  // 10 m in from the threshold
  ic.east = 2560 - 740 * along_x;
  ic.heading = M_PI / 2 - 0.5236;
  ic.controls.flaps = 1.0 / 3;
  ic.controls.brake_left = ic.controls.brake_right = 1;
  ASSERT_TRUE(sim->reset(ic).ok());
  const double rho = sim->outputs().air_density;
  const double stall = std::sqrt(2 * 1000 * fdm::kStandardGravity / (rho * 19.0 * (1.42 + 0.9 * 10 * M_PI / 180)));
  sim->autopilot().take_off({ic.north, ic.east, ic.heading, 1.15 * stall, 1.3 * stall, 0.35, 100}, {});
  double liftoff = -1;
  for (int i = 0; i < 120 * 60 && liftoff < 0; ++i) {
    sim->step();
    const auto& o = sim->outputs();
    ASSERT_FALSE(o.crashed) << o.crash_detail;
    if (!o.on_ground && o.height_agl && *o.height_agl > 2)
      liftoff = (o.position_ned.y() - ic.east) * along_x + (o.position_ned.x() - ic.north) * along_y;
  }
  ASSERT_GT(liftoff, 0) << "it never left the ground";
  EXPECT_LT(liftoff, 1490) << "lifted off " << liftoff << " m from the start of a 1,490 m run";
}

// The painted airfield (feature_paint.h): each texel blended by the share of its 4 x 4 samples
// that a feature covers, the feature of highest precedence where they overlap. Checked texel by
// texel against FeatureSurface::inside asked at every sample point: a lake with an island (a
// hole), an apron over its shore and a runway across both, at angles to the texel grid.
TEST(FeaturePaint, EachTexelIsBlendedByTheSamplesEachFeatureCoversAsThePointRuleSays) {
  auto ring = [](FramePoint c, double a, double b, double heading, int corners) {
    Ring r;
    for (int k = 0; k < corners; ++k) {
      const double t = 2 * std::numbers::pi * k / corners, x = a * std::cos(t), y = b * std::sin(t);
      r.push_back({c.x_m + x * std::cos(heading) - y * std::sin(heading), c.y_m + x * std::sin(heading) + y * std::cos(heading)});
    }
    return r;
  };
  Feature lake{FeatureClass::kWater, "lake", {ring({1000, 1000}, 600, 400, 0.2, 40)}, {}, 30.0, {}, {}};
  Ring island = ring({1100, 950}, 150, 120, 0.0, 24);
  std::reverse(island.begin(), island.end());  // a hole runs clockwise
  lake.polygon.push_back(island);
  Feature apron{FeatureClass::kApron, "apron", {ring({1500, 700}, 300, 200, 0.7, 4)}, {}, 40.0, {}, {}};
  const Feature strip = runway({1000, 900}, 1800, 0.35, 40, 40, "09/27");
  const FeatureField field = FeatureField::outlines(FeatureSet{"synthetic", {lake, apron, strip}});
  const TileFootprint tile{200, 200, 1600};
  RgbaImage image(129, 129);
  for (std::size_t t = 0; t < image.texels.size(); ++t) image.texels[t] = 200;
  paint_features(image, tile, field);

  const double spacing = texel_spacing_m(tile, image.width);
  int mixed = 0, in_hole = 0;
  for (std::uint32_t j = 0; j < image.height; ++j)
    for (std::uint32_t i = 0; i < image.width; ++i) {
      const double x = tile.origin_x_m + i * spacing, y = tile.origin_y_m + j * spacing;
      double expected[3] = {0, 0, 0};
      int covered = 0;
      for (int sy = 0; sy < 4; ++sy)
        for (int sx = 0; sx < 4; ++sx) {
          const FramePoint p{x + spacing * ((sx + 0.5) / 4 - 0.5), y + spacing * ((sy + 0.5) / 4 - 0.5)};
          for (int k = static_cast<int>(field.features().size()) - 1; k >= 0; --k)  // the highest precedence first
            if (field.surface(k).inside(p)) {
              const FeatureClass c = field.features()[static_cast<std::size_t>(k)].kind;
              const double rgb[3][3] = {{40, 72, 104}, {146, 146, 140}, {58, 60, 63}};  // water, apron, runway (feature_paint.cpp)
              const int row = c == FeatureClass::kWater ? 0 : c == FeatureClass::kApron ? 1 : 2;
              for (int ch = 0; ch < 3; ++ch) expected[ch] += rgb[row][ch];
              ++covered;
              break;
            }
        }
      const double share = covered / 16.0;
      for (int ch = 0; ch < 3; ++ch)
        ASSERT_EQ(image.at(i, j)[ch], static_cast<std::uint8_t>(std::lround(200 * (1 - share) + expected[ch] / 16)))
            << "texel " << i << ", " << j << " channel " << ch;
      mixed += covered > 0 && covered < 16;
      in_hole += field.surface(0).feature().kind == FeatureClass::kWater &&
                 std::hypot((x - 1100) / 150, (y - 950) / 120) < 0.8 && covered == 0;
    }
  EXPECT_GT(mixed, 100) << "the edges blend";
  EXPECT_GT(in_hole, 5) << "the island stays unpainted";
}

}  // namespace
}  // namespace fvss::pipeline

