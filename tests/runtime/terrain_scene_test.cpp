// TerrainScene in a running osgViewer under Xvfb: with an IncrementalCompileOperation, loaded
// tiles wait until their vertex buffers are compiled before they join the scene graph, and the
// view then completes with every drawn tile's buffers on the GPU. And a database fvss-db built
// from a real DEM shows no crack at a forced level mix (a failed tile keeps a coarse island).
#include <gtest/gtest.h>

#include <osg/Geode>
#include <osg/Geometry>
#include <osg/MatrixTransform>
#include <osgDB/WriteFile>
#include <osgUtil/IncrementalCompileOperation>
#include <osgViewer/Viewer>

#include <set>
#include <thread>

#include "runtime/scene/offscreen_render.h"
#include "runtime/terrain/osg_view.h"
#include "runtime/terrain/terrain_scene.h"
#include "tests/runtime/support/analytic_database.h"
#include "tests/support/process.h"
#include "tests/support/shared_data.h"

namespace {

using fvss::formats::TileKey;
namespace fs = std::filesystem;

osg::ref_ptr<osg::GraphicsContext> window(int width, int height) {
  osg::ref_ptr<osg::GraphicsContext::Traits> traits = new osg::GraphicsContext::Traits;
  traits->width = width;
  traits->height = height;
  traits->windowDecoration = false;
  traits->doubleBuffer = true;
  traits->depth = 24;
  traits->readDISPLAY();
  traits->setUndefinedScreenDetailsToDefaultScreen();
  return osg::GraphicsContext::createGraphicsContext(traits.get());
}

// The loader of a database with some tiles made to fail, as if absent.
class Failing final : public fvss::paging::TileLoader {
 public:
  Failing(std::shared_ptr<fvss::paging::TileLoader> inner, std::set<TileKey> bad) : inner_(std::move(inner)), bad_(std::move(bad)) {}
  fvss::Result<fvss::paging::LoadedTile> load(const TileKey& key) override {
    if (bad_.count(key)) return fvss::Error{fvss::formats::tile_path(key) + ": no such file"};
    return inner_->load(key);
  }

 private:
  std::shared_ptr<fvss::paging::TileLoader> inner_;
  std::set<TileKey> bad_;
};

int red_pixels(const osg::Image& image) {
  int n = 0;
  for (int y = 0; y < image.t(); ++y)
    for (int x = 0; x < image.s(); ++x) {
      const unsigned char* p = image.data(x, y);
      n += p[0] > 200 && p[1] < 60 && p[2] < 60;
    }
  return n;
}

}  // namespace

TEST(TerrainScene, TilesJoinTheSceneOnlyOnceTheirBuffersAreCompiled) {
  fvss::test::AnalyticSpec spec;
  spec.levels = 5;
  spec.root_size_m = 10240;
  spec.height_m = fvss::test::hills_m;
  const fvss::test::AnalyticDatabase db(spec);
  auto loader = std::make_shared<fvss::test::AnalyticLoader>(db);
  fvss::terrain::TerrainScene terrain({db.manifest(), fvss::paging::QuadtreeLayout::from_manifest(db.manifest()).value(), loader, nullptr}, {});

  osgViewer::Viewer viewer;
  viewer.setThreadingModel(osgViewer::Viewer::SingleThreaded);
  osg::ref_ptr<osg::GraphicsContext> gc = window(480, 360);
  ASSERT_TRUE(gc.valid()) << "no OpenGL window on the X display";
  osg::Camera* camera = viewer.getCamera();
  camera->setGraphicsContext(gc.get());
  camera->setViewport(0, 0, 480, 360);
  camera->setComputeNearFarMode(osg::CullSettings::DO_NOT_COMPUTE_NEAR_FAR);
  camera->setProjectionMatrixAsPerspective(55.0, 480.0 / 360.0, 5.0, 30000.0);
  const osg::Vec3d eye(2000, 1500, 1600);
  camera->setViewMatrixAsLookAt(eye, eye + osg::Vec3d(1, 1, -0.5), osg::Vec3d(0, 0, 1));
  viewer.setSceneData(terrain.root());
  osg::ref_ptr<osgUtil::IncrementalCompileOperation> compile = new osgUtil::IncrementalCompileOperation;
  viewer.setIncrementalCompileOperation(compile.get());
  viewer.realize();
  ASSERT_TRUE(viewer.isRealized());
  ASSERT_TRUE(compile->isActive()) << "the viewer assigns its context to the compile operation";
  terrain.set_incremental_compile(compile.get());
  const auto view = fvss::terrain::view_camera(camera->getViewMatrix(), camera->getProjectionMatrix(), 360);
  ASSERT_TRUE(view.ok());

  std::size_t most_waiting = 0;
  bool complete = false;
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::minutes(2);
  while (!complete && std::chrono::steady_clock::now() < deadline) {
    viewer.advance();
    terrain.update({viewer.getFrameStamp()->getReferenceTime(), *view, {}});
    // Every tile in the scene graph is ready: none is merged before its compile completed.
    for (const TileKey& key : terrain.pager().drawn()) ASSERT_TRUE(terrain.pager().tile(key)->payload->ready());
    most_waiting = std::max(most_waiting, terrain.stats().tiles_compiling);
    viewer.eventTraversal();
    viewer.updateTraversal();
    viewer.renderingTraversals();
    complete = terrain.pager().view_complete() && terrain.stats().tiles_compiling == 0 && terrain.stats().in_flight == 0;
    std::this_thread::sleep_for(std::chrono::milliseconds(2));
  }
  ASSERT_TRUE(complete);
  EXPECT_GT(most_waiting, 0u) << "loaded tiles must have waited for their GL objects";
  const unsigned context = gc->getState()->getContextID();
  ASSERT_EQ(terrain.root()->getNumChildren(), terrain.pager().drawn().size());
  for (unsigned i = 0; i < terrain.root()->getNumChildren(); ++i) {
    auto* placed = terrain.root()->getChild(i)->asTransform()->asMatrixTransform();
    const osg::Geometry* geometry = placed->getChild(0)->asGeode()->getDrawable(0)->asGeometry();
    const osg::BufferObject* vbo = geometry->getVertexArray()->getBufferObject();
    ASSERT_NE(vbo, nullptr);
    EXPECT_NE(vbo->getGLBufferObject(context), nullptr) << placed->getName() << " has no GL buffer";
  }
}

TEST(TerrainScene, ARealDatabaseShowsNoCrackAtAForcedLevelMix) {
  FVSS_SHARED_FILE_OR_SKIP(dem, "dem/usgsdem/SainteHelens.dem");
  const fs::path dir = fvss::test::scratch_dir("terrain_scene_st_helens") / "db";
  // 15 m posts: three levels, so a coarse island can sit between finer tiles.
  const auto built = fvss::test::run_process(FVSS_DB_EXE, {"build", dem.string(), "-o", dir.string(), "--spacing", "15", "--quiet"});
  ASSERT_EQ(built.exit_code, 0) << built.err;
  auto database = fvss::paging::open_paged_database(dir);
  ASSERT_TRUE(database.ok()) << database.error();
  ASSERT_EQ(database->manifest.levels.size(), 3u);
  const fvss::formats::Manifest m = database->manifest;
  // Over the corner where four level-1 tiles meet (inside the data); the level-2 tile north-east
  // of it fails, so its level-1 parent stays while the other three quadrants show level 2.
  const double half = m.root_size_m / 2;
  const double cx = m.root_origin_x_m + half, cy = m.root_origin_y_m + half;
  ASSERT_LT(cx + 1500, m.data_max_x_m);
  ASSERT_LT(cy + 1500, m.data_max_y_m);
  const TileKey failed = *database->layout.key_at(cx + 1000, cy + 1000, 2);
  database->loader = std::make_shared<Failing>(database->loader, std::set<TileKey>{failed});
  fvss::paging::PagerOptions options;
  options.selection.max_pixel_error = 0.1;  // fine enough that level 2 is wanted all around
  fvss::terrain::TerrainScene terrain(std::move(*database), options);

  fvss::scene::OffscreenView view;
  view.clear_color = osg::Vec4(1, 0, 0, 1);
  const osg::Vec3d eye(cx, cy, m.max_height_m + 600);
  view.view = osg::Matrixd::lookAt(eye, eye - osg::Vec3d(0, 0, 1), osg::Vec3d(0, 1, 0));
  view.projection = osg::Matrixd::perspective(60.0, 640.0 / 480, 10.0, 30000.0);
  const auto camera = fvss::terrain::view_camera(view.view, view.projection, 480);
  ASSERT_TRUE(camera.ok());
  double t = 0;
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::minutes(2);
  while (std::chrono::steady_clock::now() < deadline) {
    terrain.update({t += 1.0 / 60, *camera, {}});
    if (terrain.pager().view_complete() && terrain.stats().in_flight == 0) break;
    std::this_thread::sleep_for(std::chrono::milliseconds(2));
  }
  ASSERT_TRUE(terrain.pager().view_complete());
  const auto& drawn = terrain.pager().drawn();
  EXPECT_NE(std::find(drawn.begin(), drawn.end(), failed.parent()), drawn.end()) << "the failed tile's parent stays";
  EXPECT_TRUE(std::any_of(drawn.begin(), drawn.end(), [](const TileKey& k) { return k.level == 2; }));
  auto image = fvss::scene::render_offscreen(*terrain.root(), view);
  ASSERT_TRUE(image.ok()) << image.error();
  osgDB::writeImageFile(**image, (fvss::test::scratch_dir("terrain_scene_st_helens_png") / "st_helens_mix.png").string());
  EXPECT_EQ(red_pixels(**image), 0);
}
