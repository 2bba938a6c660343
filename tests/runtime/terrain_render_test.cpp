// The terrain drawn by OpenSceneGraph under Xvfb, checked on pixels.
// Crack test: seen from above with a red clear colour, no red pixel shows inside the terrain at
// any level mix: random cuts mixing levels 1 to 5 next to each other, and the cut the pager
// itself draws with failed tiles forcing coarse islands. The negative control (the same
// database without skirts) does show red, so the test can see cracks.
// Far from the origin: the same terrain 10 000 km away renders as it does at the origin, where
// absolute float vertices visibly do not.
#include <gtest/gtest.h>

#include <osg/Geode>
#include <osg/Geometry>
#include <osgDB/WriteFile>
#include <osgUtil/IncrementalCompileOperation>
#include <osgViewer/Viewer>

#include <random>

#include "runtime/scene/offscreen_render.h"
#include "runtime/terrain/osg_view.h"
#include "runtime/terrain/terrain_scene.h"
#include "runtime/terrain/tile_geometry.h"
#include "tests/runtime/support/analytic_database.h"
#include "tests/support/shared_data.h"

namespace {

using fvss::formats::TileKey;
using fvss::test::AnalyticDatabase;

constexpr int kWidth = 640, kHeight = 480;

AnalyticDatabase make_db(bool skirts, double origin_x = 0, double origin_y = 0) {
  fvss::test::AnalyticSpec spec;
  spec.levels = 6;
  spec.root_size_m = 10240;
  spec.origin_x_m = origin_x;
  spec.origin_y_m = origin_y;
  spec.skirts = skirts;
  spec.height_m = [origin_x, origin_y](double x, double y) { return fvss::test::hills_m(x - origin_x, y - origin_y); };
  return AnalyticDatabase(spec);
}

// Straight down from `altitude_m` over the database's centre; at 3.8 km the 60 degree view
// stays inside the 10 km square, so every pixel should be terrain.
fvss::scene::OffscreenView top_down(double centre_x, double centre_y, double altitude_m = 3800) {
  fvss::scene::OffscreenView view;
  view.width_px = kWidth;
  view.height_px = kHeight;
  view.clear_color = osg::Vec4(1, 0, 0, 1);
  const osg::Vec3d eye(centre_x, centre_y, altitude_m);
  view.view = osg::Matrixd::lookAt(eye, eye - osg::Vec3d(0, 0, 1), osg::Vec3d(0, 1, 0));
  view.projection = osg::Matrixd::perspective(60.0, double(kWidth) / kHeight, 10.0, 20000.0);
  return view;
}

// Looking north-east 50 degrees down from 1.6 km above the hills: the top of the view meets the
// ground about 3.5 km ahead, still inside the database, so again every pixel should be terrain;
// level transitions are seen at a slant, where a gap opens widest.
fvss::scene::OffscreenView slanted() {
  fvss::scene::OffscreenView view = top_down(0, 0);
  const osg::Vec3d eye(1500, 1500, 2200);
  const double down = 50 * M_PI / 180;
  const osg::Vec3d forward(std::cos(down) * std::sqrt(0.5), std::cos(down) * std::sqrt(0.5), -std::sin(down));
  view.view = osg::Matrixd::lookAt(eye, eye + forward, osg::Vec3d(0, 0, 1));
  view.projection = osg::Matrixd::perspective(50.0, double(kWidth) / kHeight, 10.0, 20000.0);
  return view;
}

int red_pixels(const osg::Image& image) {
  int n = 0;
  for (int y = 0; y < image.t(); ++y)
    for (int x = 0; x < image.s(); ++x) {
      const unsigned char* p = image.data(x, y);
      n += p[0] > 200 && p[1] < 60 && p[2] < 60;
    }
  return n;
}

void save(const osg::Image& image, const std::string& name) {
  const auto dir = fvss::test::scratch_dir("terrain_render_" + name);
  osgDB::writeImageFile(image, (dir / (name + ".png")).string());
}

// A random cut: levels 0 and 1 always refine, deeper ones with probability 1/2, so tiles of
// levels 2 to 5 sit next to each other in every combination.
void random_cut(const AnalyticDatabase& db, const TileKey& key, std::mt19937& rng, std::vector<TileKey>& out) {
  const int finest = static_cast<int>(db.manifest().levels.size()) - 1;
  if (key.level < finest && (key.level < 2 || std::bernoulli_distribution(0.5)(rng))) {
    for (const TileKey& child : key.children()) random_cut(db, child, rng, out);
    return;
  }
  out.push_back(key);
}

osg::ref_ptr<osg::Group> scene_of(const AnalyticDatabase& db, const std::vector<TileKey>& cut) {
  osg::ref_ptr<osg::Group> group = new osg::Group;
  group->setStateSet(fvss::terrain::make_terrain_state());
  for (const TileKey& key : cut) group->addChild(fvss::terrain::build_tile_node(db.tile(key)));
  return group;
}

osg::ref_ptr<osg::Image> render(osg::Node& scene, const fvss::scene::OffscreenView& view) {
  auto image = fvss::scene::render_offscreen(scene, view);
  EXPECT_TRUE(image.ok()) << image.error();
  return image.ok() ? image.value() : osg::ref_ptr<osg::Image>(new osg::Image);
}

}  // namespace

TEST(TerrainCracks, NoRedShowsThroughRandomLevelMixes) {
  const AnalyticDatabase with_skirts = make_db(true), without_skirts = make_db(false);
  int red_without_skirts = 0;
  for (unsigned seed = 1; seed <= 5; ++seed) {
    std::mt19937 rng(seed);
    std::vector<TileKey> cut;
    random_cut(with_skirts, {}, rng, cut);
    const auto [lo, hi] = std::minmax_element(cut.begin(), cut.end(), [](auto& a, auto& b) { return a.level < b.level; });
    ASSERT_GE(hi->level - lo->level, 3) << "the cut must mix levels";
    int view_number = 0;
    for (const auto& view : {top_down(5120, 5120), slanted()}) {
      const std::string name = "seed" + std::to_string(seed) + "_view" + std::to_string(view_number++);
      const auto image = render(*scene_of(with_skirts, cut), view);
      ASSERT_EQ(image->s(), kWidth);
      if (seed == 1) save(*image, "random_cut_" + name);
      EXPECT_EQ(red_pixels(*image), 0) << name << ": cracks between levels";
      const auto control = render(*scene_of(without_skirts, cut), view);
      if (seed == 1) save(*control, "random_cut_no_skirts_" + name);
      red_without_skirts += red_pixels(*control);
    }
  }
  EXPECT_GT(red_without_skirts, 200) << "without skirts the level transitions must show: else the test sees nothing";
}

TEST(TerrainCracks, NoRedShowsThroughThePagersOwnCutWithFailedTiles) {
  const AnalyticDatabase db = make_db(true);
  auto loader = std::make_shared<fvss::test::AnalyticLoader>(db);
  // Two level-3 tiles near the middle fail: their parents stay, coarse islands among fine tiles.
  loader->missing = {{3, 3, 4}};
  loader->corrupt = {{3, 4, 3}};
  fvss::paging::PagerOptions options;
  options.deterministic = fvss::paging::LoadModel{};
  std::vector<std::string> warnings;
  options.warn = [&](const std::string& line) { warnings.push_back(line); };
  fvss::terrain::TerrainScene terrain(
      {db.manifest(), fvss::paging::QuadtreeLayout::from_manifest(db.manifest()).value(), loader, nullptr}, options);
  double t = 0;
  const auto settle = [&](const fvss::scene::OffscreenView& view) {
    const auto camera = fvss::terrain::view_camera(view.view, view.projection, kHeight);
    ASSERT_TRUE(camera.ok());
    for (int i = 0; i < 5000 && !(terrain.pager().idle() && i > 10); ++i) terrain.update({t += 1.0 / 60, *camera, {}});
  };
  const auto view = top_down(5120, 5120, 2600);
  settle(view);
  ASSERT_TRUE(terrain.pager().view_complete());
  const auto& drawn = terrain.pager().drawn();
  const auto [lo, hi] = std::minmax_element(drawn.begin(), drawn.end(), [](auto& a, auto& b) { return a.level < b.level; });
  EXPECT_GE(hi->level - lo->level, 2) << "finer under the camera, coarser at the edges and the failed islands";
  EXPECT_NE(std::find(drawn.begin(), drawn.end(), TileKey{2, 1, 2}), drawn.end()) << "parent of a failed tile";
  EXPECT_EQ(warnings.size(), 2u);
  EXPECT_EQ(terrain.root()->getNumChildren(), drawn.size());
  const auto image = render(*terrain.root(), view);
  save(*image, "pager_cut");
  EXPECT_EQ(red_pixels(*image), 0);
  settle(slanted());
  const auto slanted_image = render(*terrain.root(), slanted());
  save(*slanted_image, "pager_cut_slanted");
  EXPECT_EQ(red_pixels(*slanted_image), 0);
}

TEST(TerrainPrecision, FarFromTheOriginRendersAsAtTheOrigin) {
  constexpr double kFarX = 1.0e7 + 0.37, kFarY = 2.0e7 + 0.71;
  const AnalyticDatabase near_db = make_db(true), far_db = make_db(true, kFarX, kFarY);
  std::mt19937 rng(7);
  std::vector<TileKey> cut;
  random_cut(near_db, {}, rng, cut);
  // An oblique view low over the hills, where a metre of vertex error is many pixels.
  const auto oblique = [](double ox, double oy) {
    fvss::scene::OffscreenView view = top_down(0, 0);
    view.clear_color = osg::Vec4(0.2f, 0.3f, 0.9f, 1);
    const osg::Vec3d eye(ox + 3000, oy + 2500, 1400);
    view.view = osg::Matrixd::lookAt(eye, eye + osg::Vec3d(1, 1.3, -0.6), osg::Vec3d(0, 0, 1));
    view.projection = osg::Matrixd::perspective(50.0, double(kWidth) / kHeight, 5.0, 30000.0);
    return view;
  };
  const auto at_origin = render(*scene_of(near_db, cut), oblique(0, 0));
  const auto far_away = render(*scene_of(far_db, cut), oblique(kFarX, kFarY));
  // The naive way: absolute float vertices, no transform.
  osg::ref_ptr<osg::Group> naive = scene_of(far_db, cut);
  for (unsigned i = 0; i < naive->getNumChildren(); ++i) {
    auto* placed = static_cast<osg::MatrixTransform*>(naive->getChild(i));
    auto* geometry = placed->getChild(0)->asGeode()->getDrawable(0)->asGeometry();
    auto* positions = static_cast<osg::Vec3Array*>(geometry->getVertexArray());
    const osg::Vec3d offset = placed->getMatrix().getTrans();
    for (osg::Vec3& p : *positions) p = osg::Vec3(float(p.x() + offset.x()), float(p.y() + offset.y()), p.z());
    positions->dirty();
    geometry->dirtyBound();
    placed->setMatrix(osg::Matrixd::identity());
  }
  const auto naive_image = render(*naive, oblique(kFarX, kFarY));
  save(*at_origin, "origin");
  save(*far_away, "far");
  save(*naive_image, "far_naive_float");
  const auto differing = [](const osg::Image& a, const osg::Image& b) {
    int n = 0;
    for (int y = 0; y < a.t(); ++y)
      for (int x = 0; x < a.s(); ++x)
        for (int c = 0; c < 3; ++c)
          if (std::abs(int(a.data(x, y)[c]) - int(b.data(x, y)[c])) > 8) {
            ++n;
            break;
          }
    return n;
  };
  // Rounding in the double composition of view and model leaves at most a few edge pixels.
  EXPECT_LE(differing(*at_origin, *far_away), kWidth * kHeight / 1000);
  EXPECT_GE(differing(*at_origin, *naive_image), kWidth * kHeight / 50) << "the control must show float jitter";
}
