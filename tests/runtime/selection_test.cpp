// Level selection by screen-space error over an analytic database: finer tiles near the
// camera, the pixel threshold held both ways (no drawn tile too coarse unless it is a leaf,
// none finer than needed), a cut that covers the view exactly once, culling, and the parent
// kept while children are missing or failed.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <set>

#include "runtime/paging/prediction.h"
#include "runtime/paging/selection.h"
#include "tests/runtime/support/analytic_database.h"

namespace {

using fvss::formats::TileKey;
using namespace fvss::paging;

// Everything the database has, ready, except what a test takes away.
class Lookup final : public TileLookup {
 public:
  explicit Lookup(const fvss::test::AnalyticDatabase& db) {
    for (const auto& [key, tile] : db.tiles()) {
      children_[key] = child_keys(tile).value();
      tiles_[key] = {tile.min_height_m, tile.max_height_m, tile.measured_error_m, {},
                     static_cast<float>(tile.post_spacing_m())};
    }
    for (auto& [key, tile] : tiles_) tile.children = children_[key];
  }
  const ReadyTile* ready(const TileKey& key) const override {
    if (not_ready.count(key) || failed_keys.count(key)) return nullptr;
    const auto it = tiles_.find(key);
    return it == tiles_.end() ? nullptr : &it->second;
  }
  bool failed(const TileKey& key) const override { return failed_keys.count(key) != 0; }
  std::set<TileKey> not_ready, failed_keys;

 private:
  std::map<TileKey, std::vector<TileKey>> children_;
  std::map<TileKey, ReadyTile> tiles_;
};

fvss::test::AnalyticDatabase make_db() {
  fvss::test::AnalyticSpec spec;
  spec.levels = 7;
  spec.root_size_m = 20480;
  spec.height_m = fvss::test::hills_m;
  return fvss::test::AnalyticDatabase(spec);
}

const fvss::test::AnalyticDatabase& db() {
  static const fvss::test::AnalyticDatabase database = make_db();
  return database;
}

const QuadtreeLayout& layout() {
  static const QuadtreeLayout value = QuadtreeLayout::from_manifest(db().manifest()).value();
  return value;
}

// Low over the south-west of the database, looking north-east and a little down: near tiles
// under the camera, far tiles towards the horizon.
ViewCamera oblique_camera() {
  return look_along({1500, 1200, 1300}, Vec3{1, 1, -0.25}, {0, 0, 1}, 60 * M_PI / 180, 16.0 / 9, 720);
}

Aabb box_of(const TileKey& key) {
  const auto& tile = db().tile(key);
  const Square s = layout().square(key);
  return {{s.min_x_m, s.min_y_m, tile.min_height_m}, {s.min_x_m + s.size_m, s.min_y_m + s.size_m, tile.max_height_m}};
}

// The same projection the contract states, computed here independently of the traversal.
double pixel_error(const TileKey& key, const ViewCamera& camera) {
  const double d = std::max(box_of(key).distance_to(camera.position_m), 1.0);
  return db().tile(key).measured_error_m * camera.viewport_height_px / (2 * std::tan(camera.vertical_fov_rad / 2)) / d;
}

bool contains(const TileKey& key, double x, double y) {
  const Square s = layout().square(key);
  return x >= s.min_x_m && x < s.min_x_m + s.size_m && y >= s.min_y_m && y < s.min_y_m + s.size_m;
}

bool inside(const Frustum& f, const Vec3& p) {
  return std::all_of(f.planes.begin(), f.planes.end(), [&](const Plane& pl) { return pl.signed_distance(p) > 0; });
}

// Every terrain point in view lies in exactly one drawn tile: no hole, no overlap.
void expect_exact_cover(const Selection& selection, const ViewCamera& camera) {
  const Frustum frustum = view_frustum(camera);
  int points_in_view = 0;
  const double size = db().spec().root_size_m;
  for (double x = 20; x < size; x += 97)
    for (double y = 20; y < size; y += 97) {
      const Vec3 p{x, y, fvss::test::hills_m(x, y)};
      if (!inside(frustum, p)) continue;
      ++points_in_view;
      const auto n = std::count_if(selection.drawn.begin(), selection.drawn.end(),
                                   [&](const TileKey& k) { return contains(k, x, y); });
      ASSERT_EQ(n, 1) << "terrain point (" << x << ", " << y << ") is covered " << n << " times";
    }
  EXPECT_GT(points_in_view, 500) << "the view must hold a good part of the database";
}

}  // namespace

TEST(Selection, RefinesNearTheCameraAndHoldsThePixelThreshold) {
  Lookup lookup(db());
  const ViewCamera camera = oblique_camera();
  std::size_t previous_count = SIZE_MAX;
  for (double threshold : {1.0, 2.0, 4.0, 8.0}) {
    SCOPED_TRACE("threshold " + std::to_string(threshold) + " px");
    const Selection s = select_tiles(layout(), lookup, camera, view_frustum(camera), {threshold});
    ASSERT_FALSE(s.drawn.empty());
    EXPECT_TRUE(s.wanted.empty()) << "everything is ready";
    for (const TileKey& key : s.drawn) {
      const bool leaf = key.level + 1 == static_cast<int>(db().manifest().levels.size());
      if (!leaf) {
        EXPECT_LE(pixel_error(key, camera), threshold) << "tile too coarse for the view";
      }
      if (key.level > 0) {
        EXPECT_GT(pixel_error(key.parent(), camera), threshold) << "tile finer than the view needs";
      }
    }
    // Finer near, coarser far: the drawn tile nearest the camera is finer than the farthest.
    const auto by_distance = [&](const TileKey& a, const TileKey& b) {
      return box_of(a).distance_to(camera.position_m) < box_of(b).distance_to(camera.position_m);
    };
    const auto [nearest, farthest] = std::minmax_element(s.drawn.begin(), s.drawn.end(), by_distance);
    EXPECT_GE(nearest->level, farthest->level + 2);
    EXPECT_LT(s.drawn.size(), previous_count) << "a looser threshold draws fewer tiles";
    previous_count = s.drawn.size();
    expect_exact_cover(s, camera);
  }
}

// A loose geometric threshold alone keeps coarse tiles near the camera; with a texel threshold
// every drawn tile that has children shows its texels (one per post) at most that many pixels
// wide, and a parent gave way only because one of the two thresholds required it.
TEST(Selection, TexelThresholdRefinesWhereGeometryAloneWouldNot) {
  Lookup lookup(db());
  const ViewCamera camera = oblique_camera();
  const auto texel_px = [&](const TileKey& key) {
    const double d = std::max(box_of(key).distance_to(camera.position_m), 1.0);
    return db().tile(key).post_spacing_m() * camera.viewport_height_px / (2 * std::tan(camera.vertical_fov_rad / 2)) / d;
  };
  SelectionOptions geometry_only{64.0, 0.0}, with_texels{64.0, 4.0};
  const Selection coarse = select_tiles(layout(), lookup, camera, view_frustum(camera), geometry_only);
  const Selection fine = select_tiles(layout(), lookup, camera, view_frustum(camera), with_texels);
  EXPECT_GT(fine.drawn.size(), coarse.drawn.size() + 4);
  for (const TileKey& key : fine.drawn) {
    const bool leaf = key.level + 1 == static_cast<int>(db().manifest().levels.size());
    if (!leaf) {
      EXPECT_LE(texel_px(key), 4.0) << "texels too coarse for the view";
    }
    if (key.level > 0) {
      EXPECT_TRUE(texel_px(key.parent()) > 4.0 || pixel_error(key.parent(), camera) > 64.0)
          << "tile finer than either threshold needs";
    }
  }
  expect_exact_cover(fine, camera);
}

TEST(Selection, CullsTilesOutOfView) {
  Lookup lookup(db());
  const ViewCamera camera = oblique_camera();
  const Frustum frustum = view_frustum(camera);
  const Selection s = select_tiles(layout(), lookup, camera, frustum, {});
  for (const TileKey& key : s.drawn) EXPECT_TRUE(frustum.intersects(box_of(key)));
  // Behind the camera (south-west of it) nothing fine is drawn.
  for (const TileKey& key : s.drawn) {
    const Square sq = layout().square(key);
    if (sq.min_x_m + sq.size_m < 1000 && sq.min_y_m + sq.size_m < 1000) ADD_FAILURE() << "tile behind the camera drawn";
  }
  // Looking away from the database from outside it: nothing drawn, nothing wanted.
  const ViewCamera away = look_along({-500, -500, 1500}, Vec3{-1, -1, -0.2}, {0, 0, 1}, 1.0, 1.5, 600);
  const Selection none = select_tiles(layout(), lookup, away, view_frustum(away), {});
  EXPECT_TRUE(none.drawn.empty());
  EXPECT_TRUE(none.wanted.empty());
}

TEST(Selection, ParentStaysUntilEveryChildInViewIsReady) {
  Lookup complete(db());
  const ViewCamera camera = oblique_camera();
  const Selection full = select_tiles(layout(), complete, camera, view_frustum(camera), {});
  // Take away one drawn tile of level >= 2: its parent must be drawn instead, it must be wanted.
  const auto victim = std::find_if(full.drawn.begin(), full.drawn.end(), [](const TileKey& k) { return k.level >= 3; });
  ASSERT_NE(victim, full.drawn.end());
  Lookup partial(db());
  partial.not_ready.insert(*victim);
  const Selection s = select_tiles(layout(), partial, camera, view_frustum(camera), {});
  EXPECT_NE(std::find(s.drawn.begin(), s.drawn.end(), victim->parent()), s.drawn.end());
  ASSERT_FALSE(s.wanted.empty());
  EXPECT_TRUE(std::any_of(s.wanted.begin(), s.wanted.end(), [&](const WantedTile& w) { return w.key == *victim; }));
  // The siblings that are ready are kept for the refinement, not drawn.
  for (const TileKey& sibling : victim->parent().children()) {
    if (sibling == *victim) continue;
    EXPECT_EQ(std::find(s.drawn.begin(), s.drawn.end(), sibling), s.drawn.end());
  }
  expect_exact_cover(s, camera);
}

TEST(Selection, FailedChildKeepsItsParentAndItsSiblingsAreNotRequested) {
  const ViewCamera camera = oblique_camera();
  Lookup complete(db());
  const Selection full = select_tiles(layout(), complete, camera, view_frustum(camera), {});
  const auto victim = std::find_if(full.drawn.begin(), full.drawn.end(), [](const TileKey& k) { return k.level >= 3; });
  ASSERT_NE(victim, full.drawn.end());
  Lookup broken(db());
  broken.failed_keys.insert(*victim);
  for (const TileKey& sibling : victim->parent().children()) broken.not_ready.insert(sibling);
  const Selection s = select_tiles(layout(), broken, camera, view_frustum(camera), {});
  EXPECT_NE(std::find(s.drawn.begin(), s.drawn.end(), victim->parent()), s.drawn.end());
  for (const WantedTile& w : s.wanted) EXPECT_NE(w.key.parent(), victim->parent()) << "a sibling of a failed tile was requested";
  expect_exact_cover(s, camera);
}

TEST(Selection, OnlyTheRootIsWantedBeforeAnythingLoads) {
  Lookup nothing(db());
  for (const auto& [key, tile] : db().tiles()) nothing.not_ready.insert(key);
  const ViewCamera camera = oblique_camera();
  const Selection s = select_tiles(layout(), nothing, camera, view_frustum(camera), {});
  EXPECT_TRUE(s.drawn.empty());
  ASSERT_EQ(s.wanted.size(), 1u);
  EXPECT_EQ(s.wanted[0].key, TileKey{});
}

TEST(Prediction, FollowsAStraightLineAndACoordinatedTurn) {
  const ViewCamera now = look_along({0, 0, 3000}, Vec3{1, 0, 0}, {0, 0, 1}, 1.0, 1.5, 600);
  const auto straight = predict_cameras(now, {70, 0, 2}, 0.0, 10.0, 5);
  ASSERT_EQ(straight.size(), 5u);
  EXPECT_NEAR(straight.back().position_m.x, 700, 1e-9);
  EXPECT_NEAR(straight.back().position_m.z, 3020, 1e-9);
  EXPECT_NEAR(straight[0].position_m.x, 140, 1e-9);
  // Half a turn at rate w: the circle's diameter 2 v / w across, back where it started along x,
  // heading reversed.
  const double w = M_PI / 20;
  const auto turn = predict_cameras(now, {70, 0, 0}, w, 20.0, 4);
  EXPECT_NEAR(turn.back().position_m.x, 0, 1e-6);
  EXPECT_NEAR(turn.back().position_m.y, 2 * 70 / w, 1e-6);
  EXPECT_NEAR(turn.back().forward.x, -1, 1e-9);
  EXPECT_NEAR(turn.back().up.z, 1, 1e-9);
}
