// What the viewer shows of a database beyond its mesh, rendered under Xvfb (Mesa llvmpipe) and
// checked on pixels: the terrain's BC1 texture where its placement says, buildings and billboard
// trees standing on it, the Kitty Hawk with its gear, door, propeller and control surfaces in
// different positions; and instancing that really shares one copy of the geometry. The PNGs
// are kept in the test's scratch folder to be looked at.
#include <gtest/gtest.h>

#include <osg/Billboard>
#include <osg/Geode>
#include <osg/LightSource>
#include <osg/MatrixTransform>
#include <osg/NodeVisitor>
#include <osgDB/WriteFile>

#include <cmath>
#include <map>
#include <set>

#include "formats/culture_section.h"
#include "formats/database.h"
#include "formats/model_codec.h"
#include "pipeline/assembly/build_driver.h"
#include "pipeline/culture/tile_culturist.h"
#include "pipeline/model/kitty_hawk.h"
#include "pipeline/model/model_optimiser.h"
#include "pipeline/texture/terrain_texture.h"
#include "runtime/scene/aircraft_node.h"
#include "runtime/scene/culture_node.h"
#include "runtime/scene/model_library.h"
#include "runtime/scene/offscreen_render.h"
#include "runtime/scene/tile_visuals.h"
#include "runtime/terrain/tile_geometry.h"
#include "tests/pipeline/analytic_surface.h"
#include "tests/support/shared_data.h"

using namespace fvss;

namespace {

// The database's shared culture models, served from memory as formats::Database would serve
// them from models/.
scene::ModelLibrary culture_library() {
  static const auto models = [] {
    std::map<std::string, std::vector<std::uint8_t>> files;
    auto made = pipeline::shared_culture_models();
    EXPECT_TRUE(made.ok());
    for (const auto& [path, model] : *made) files[path] = formats::encode_model(model);
    return files;
  }();
  return scene::ModelLibrary([](const std::string& path) -> Result<std::vector<std::uint8_t>> {
    const auto found = models.find(path);
    if (found == models.end()) return Error{path + " is not in the database"};
    return found->second;
  });
}

const formats::Model& kitty_hawk() {
  static const formats::Model model = pipeline::optimise_model(pipeline::make_kitty_hawk())->model;
  return model;
}

// A flat tile of 7680 m at `height_m` (two triangles, 257 posts of 30 m), with `texture`.
formats::Tile flat_tile(float height_m, const pipeline::RgbaImage& texture) {
  formats::Tile tile;
  tile.key = {4, 3, 3};
  tile.sample_spacing_m = 30;
  tile.posts_per_side = 257;
  tile.mesh.height_offset_m = height_m;
  tile.mesh.height_step_m = 0.25;
  tile.mesh.vertices = {{0, 0, 0, {0, 0}}, {256, 0, 0, {0, 0}}, {256, 256, 0, {0, 0}}, {0, 256, 0, {0, 0}}};  // normals up
  tile.mesh.surface_vertex_count = 4;
  tile.mesh.indices = {0, 1, 2, 0, 2, 3};
  tile.mesh.surface_index_count = 6;
  tile.min_height_m = tile.max_height_m = height_m;
  const pipeline::TileFootprint footprint{0, 0, 7680};
  tile.extra_sections.push_back(formats::encode_texture_section(
      pipeline::compress_tile_texture(texture, footprint, formats::TextureOrigin::kBakedFromElevation)));
  return tile;
}

pipeline::RgbaImage quadrant_texture() {
  pipeline::RgbaImage image(256, 256);
  for (std::uint32_t y = 0; y < 256; ++y)
    for (std::uint32_t x = 0; x < 256; ++x) {
      const bool east = x >= 128, north = y >= 128;
      const std::array<std::uint8_t, 3> c = north ? (east ? std::array<std::uint8_t, 3>{0, 255, 0}
                                                          : std::array<std::uint8_t, 3>{255, 0, 0})
                                                  : (east ? std::array<std::uint8_t, 3>{255, 255, 0}
                                                          : std::array<std::uint8_t, 3>{0, 0, 255});
      std::uint8_t* t = image.at(x, y);
      t[0] = c[0], t[1] = c[1], t[2] = c[2], t[3] = 255;
    }
  return image;
}

pipeline::RgbaImage grass_texture() {
  pipeline::RgbaImage image(64, 64);
  for (std::size_t i = 0; i < image.texels.size(); i += 4)
    image.texels[i] = 110, image.texels[i + 1] = 128, image.texels[i + 2] = 90, image.texels[i + 3] = 255;
  return image;
}

// Sun from `direction` (towards the light), white, with some ambient for the shaded sides. It
// is light 1, and the viewer's headlight (light 0, osgViewer's default) is switched off below
// the camera, so the scene is lit from where the test says, in the world frame.
osg::ref_ptr<osg::Group> lit(osg::Node* scene, osg::Vec3 direction, float ambient) {
  osg::ref_ptr<osg::Group> root = new osg::Group;
  osg::ref_ptr<osg::LightSource> source = new osg::LightSource;
  source->setLight(new osg::Light(1));
  source->getLight()->setPosition(osg::Vec4(direction, 0));
  source->getLight()->setDiffuse(osg::Vec4(1, 1, 1, 1));
  source->getLight()->setAmbient(osg::Vec4(ambient, ambient, ambient, 1));
  source->setReferenceFrame(osg::LightSource::RELATIVE_RF);  // world frame (ABSOLUTE_RF is the eye's)
  root->addChild(source);
  root->addChild(scene);
  root->getOrCreateStateSet()->setMode(GL_LIGHT1, osg::StateAttribute::ON);
  root->getOrCreateStateSet()->setMode(GL_LIGHT0, osg::StateAttribute::OFF | osg::StateAttribute::OVERRIDE);
  root->getOrCreateStateSet()->setMode(GL_LIGHTING, osg::StateAttribute::ON);
  return root;
}

struct Rgb {
  int r, g, b;
};

Rgb pixel(const osg::Image& image, int x, int y) {
  const unsigned char* p = image.data(x, y);
  return {p[0], p[1], p[2]};
}

template <class Test>
int count_pixels(const osg::Image& image, int x0, int y0, int x1, int y1, Test test) {
  int n = 0;
  for (int y = std::max(0, y0); y < std::min(image.t(), y1); ++y)
    for (int x = std::max(0, x0); x < std::min(image.s(), x1); ++x) n += test(pixel(image, x, y)) ? 1 : 0;
  return n;
}

// Pixel (x right, y up as OpenGL reads) of a world point.
osg::Vec2 project(const scene::OffscreenView& view, const osg::Vec3d& world) {
  const osg::Vec3d ndc = world * view.view * view.projection;
  return {static_cast<float>((ndc.x() + 1) / 2 * view.width_px), static_cast<float>((ndc.y() + 1) / 2 * view.height_px)};
}

osg::ref_ptr<osg::Image> render(osg::Node& scene, const scene::OffscreenView& view, const std::string& png) {
  auto rendered = scene::render_offscreen(scene, view);
  EXPECT_TRUE(rendered.ok()) << rendered.error();
  if (!rendered.ok()) return nullptr;
  osgDB::writeImageFile(**rendered, (test::scratch_dir("visual_render_" + png) / (png + ".png")).string());
  return *rendered;
}

class CollectGeometry : public osg::NodeVisitor {
 public:
  CollectGeometry() : osg::NodeVisitor(TRAVERSE_ALL_CHILDREN) {}
  void apply(osg::Geode& geode) override {
    for (unsigned d = 0; d < geode.getNumDrawables(); ++d) {
      geometries.insert(geode.getDrawable(d));
      ++references;
    }
  }
  void apply(osg::MatrixTransform& transform) override {
    transforms.insert(&transform);
    traverse(transform);
  }
  std::set<const osg::Drawable*> geometries;
  std::set<const osg::MatrixTransform*> transforms;
  std::size_t references = 0;
};

formats::TileCulture street(int houses, int trees) {
  formats::TileCulture culture;
  culture.models = {{"models/house.fvm", formats::CultureKind::kBuilding, 4000},
                    {"models/tree_broadleaf.fvm", formats::CultureKind::kTree, 4000}};
  for (int i = 0; i < houses; ++i)
    culture.instances.push_back({0, {3800.f + 18.f * (i % 10), 3800.f + 25.f * (i / 10), 100.f}, 0.3f * i, {1, 1, 1}});
  for (int i = 0; i < trees; ++i)
    culture.instances.push_back({1, {3790.f + 12.f * (i % 15), 3760.f - 14.f * (i / 15), 100.f}, 0.f, {1, 1, 1}});
  return culture;
}

}  // namespace

TEST(Instancing, EveryInstanceSharesItsModelsOneGeometry) {
  auto library = culture_library();
  scene::CultureStats stats;
  const osg::ref_ptr<osg::Group> culture = scene::build_culture_node(street(200, 300), library, &stats);
  EXPECT_EQ(stats.instances, 500u);
  CollectGeometry collect;
  culture->accept(collect);
  // 200 houses (walls, roof) and 300 trees (one quad): three osg::Geometry objects in memory,
  // reached through 500 instance transforms (and the house model's own node transform, one
  // object under all 200). A Billboard is a Geode: the trees are visited 300 times too.
  EXPECT_EQ(collect.geometries.size(), 3u);
  EXPECT_EQ(collect.transforms.size(), 500u + 1);
  EXPECT_EQ(collect.references, 200u * 2 + 300u);
  EXPECT_EQ(library.loaded_count(), 2u);
  auto house = library.get("models/house.fvm");
  ASSERT_TRUE(house.ok());
  EXPECT_EQ(house->node->getNumParents(), 200u) << "one graph, 200 parents";
}

TEST(TileTexture, ShowsOnTheTerrainWhereItsPlacementSays) {
  const formats::Tile tile = flat_tile(100, quadrant_texture());
  osg::ref_ptr<osg::MatrixTransform> node = terrain::build_tile_node(tile);
  const auto report = scene::attach_tile_visuals(*node, tile, nullptr);
  ASSERT_TRUE(report.errors.empty()) << report.errors.front();
  EXPECT_TRUE(report.textured);
  EXPECT_EQ(report.texture_bytes, 43704u) << "256 x 256 BC1 and its 8 mips: 4 bits a texel, 1/3 more for the mips";
  osg::ref_ptr<osg::Group> scene = new osg::Group;
  scene->setStateSet(terrain::make_terrain_state());
  scene->addChild(node);
  scene::OffscreenView view;
  view.width_px = view.height_px = 256;
  view.clear_color = osg::Vec4(0, 0, 0, 1);
  view.view = osg::Matrixd::lookAt(osg::Vec3d(3840, 3840, 5000), osg::Vec3d(3840, 3840, 0), osg::Vec3d(0, 1, 0));
  view.projection = osg::Matrixd::ortho(-3840, 3840, -3840, 3840, 100, 10000);
  const auto image = render(*lit(scene, {0, 0, 1}, 0), view, "textured_tile");
  ASSERT_TRUE(image);
  // Straight-down white light on a white vertex colour: the texels themselves (BC1 of flat
  // quadrants is exact to the 565 quantisation, 8 levels of red and blue).
  const struct {
    int x, y;
    Rgb expect;
  } probes[] = {{64, 192, {255, 0, 0}}, {192, 192, {0, 255, 0}}, {64, 64, {0, 0, 255}}, {192, 64, {255, 255, 0}}};
  for (const auto& probe : probes) {
    const Rgb got = pixel(*image, probe.x, probe.y);
    EXPECT_NEAR(got.r, probe.expect.r, 10) << probe.x << "," << probe.y;
    EXPECT_NEAR(got.g, probe.expect.g, 10) << probe.x << "," << probe.y;
    EXPECT_NEAR(got.b, probe.expect.b, 10) << probe.x << "," << probe.y;
  }
}

TEST(Culture, BuildingsAndTreesStandOnTheTexturedTerrain) {
  auto library = culture_library();
  const formats::Tile tile = flat_tile(100, grass_texture());
  osg::ref_ptr<osg::MatrixTransform> node = terrain::build_tile_node(tile);
  formats::Tile with_culture = tile;
  with_culture.extra_sections.push_back(formats::encode_culture_section(street(40, 45)));
  const auto report = scene::attach_tile_visuals(*node, with_culture, &library);
  ASSERT_TRUE(report.errors.empty()) << report.errors.front();
  EXPECT_EQ(report.culture.instances, 85u);
  osg::ref_ptr<osg::Group> scene = new osg::Group;
  scene->setStateSet(terrain::make_terrain_state());
  scene->addChild(node);
  const osg::Vec3d target(3880, 3820, 104);
  std::vector<int> tree_pixels;
  for (const auto& [name, eye] : {std::pair{"culture_from_south", osg::Vec3d(3880, 3560, 190)},
                                  std::pair{"culture_from_east", osg::Vec3d(4140, 3820, 190)}}) {
    scene::OffscreenView view;
    view.width_px = 480;
    view.height_px = 320;
    view.clear_color = osg::Vec4(0.55f, 0.7f, 0.9f, 1);
    view.view = osg::Matrixd::lookAt(eye, target, osg::Vec3d(0, 0, 1));
    view.projection = osg::Matrixd::perspective(50, 1.5, 1, 20000);
    const auto image = render(*lit(scene, {0.3f, -0.5f, 0.8f}, 0.35f), view, name);
    ASSERT_TRUE(image);
    const int w = image->s(), h = image->t();
    auto grass = [](Rgb c) { return std::abs(c.r - 110 * c.g / 128) < 25 && c.g > c.b + 15 && c.g < 200; };
    auto sky = [](Rgb c) { return c.b > 200 && c.r < 160; };
    auto roof = [](Rgb c) { return c.r > c.g + 45 && c.r > c.b + 45; };  // the houses' red tiles
    auto foliage = [](Rgb c) { return c.g > c.r + 25 && c.g > c.b + 30 && c.g < 140; };
    EXPECT_GT(count_pixels(*image, 0, 0, w, h / 3, grass), w * h / 12) << name << ": terrain in the lower third";
    EXPECT_GT(count_pixels(*image, 0, 5 * h / 6, w, h, sky), w * h / 12) << name << ": sky at the top";
    EXPECT_GT(count_pixels(*image, 0, 0, w, h, roof), 300) << name << ": red roofs of the houses";
    tree_pixels.push_back(count_pixels(*image, 0, 0, w, h, foliage));
    EXPECT_GT(tree_pixels.back(), 300) << name << ": tree crowns";
  }
  // Billboards face the eye: seen from the south and from the east the trees cover about as
  // many pixels (a fixed quad seen edge-on from the east would nearly vanish).
  EXPECT_GT(tree_pixels[1], tree_pixels[0] / 3);
  EXPECT_GT(tree_pixels[0], tree_pixels[1] / 3);
}

namespace {

// The Kitty Hawk seen from its left (+y), gear and door as `state` says.
osg::ref_ptr<osg::Image> aircraft_picture(const scene::AircraftPartsState& state, const osg::Vec3d& eye,
                                          const std::string& name, scene::OffscreenView* used = nullptr) {
  auto aircraft = scene::AircraftNode::create(kitty_hawk());
  EXPECT_TRUE(aircraft.ok()) << aircraft.error();
  aircraft->update(state);
  scene::OffscreenView view;
  view.width_px = 480;
  view.height_px = 320;
  view.clear_color = osg::Vec4(0.55f, 0.7f, 0.9f, 1);
  view.view = osg::Matrixd::lookAt(eye, osg::Vec3d(-0.5, 0, 0), osg::Vec3d(0, 0, 1));
  view.projection = osg::Matrixd::perspective(40, 1.5, 0.5, 200);
  if (used) *used = view;
  return render(*lit(aircraft->node(), {0.2f, 0.6f, 0.8f}, 0.35f), view, name);
}

auto kDark = [](Rgb c) { return c.r < 45 && c.g < 45 && c.b < 45; };  // tyres, blades
auto kNotSky = [](Rgb c) { return !(std::abs(c.r - 140) < 6 && std::abs(c.g - 178) < 6 && std::abs(c.b - 229) < 6); };

}  // namespace

TEST(Aircraft, GearExtendsAndRetracts) {
  scene::OffscreenView view;
  const osg::Vec3d eye(-0.5, 10, -0.6);
  scene::AircraftPartsState down;
  const auto extended = aircraft_picture(down, eye, "aircraft_gear_down", &view);
  scene::AircraftPartsState up;
  up.gear_extension = {0, 0, 0};
  const auto retracted = aircraft_picture(up, eye, "aircraft_gear_up");
  ASSERT_TRUE(extended && retracted);
  // Around the left main wheel (x -0.35, y 1.82, z -1.28) and the nose wheel.
  for (const osg::Vec3d wheel : {osg::Vec3d(-0.35, 1.82, -1.28), osg::Vec3d(2.05, 0, -1.31)}) {
    const osg::Vec2 at = project(view, wheel);
    const int x = static_cast<int>(at.x()), y = static_cast<int>(at.y());
    const int dark_down = count_pixels(*extended, x - 14, y - 14, x + 14, y + 14, kDark);
    const int dark_up = count_pixels(*retracted, x - 14, y - 14, x + 14, y + 14, kDark);
    EXPECT_GT(dark_down, 60) << "a tyre where the extended wheel is, at " << x << "," << y;
    EXPECT_LT(dark_up, dark_down / 4) << "and none once the gear is up";
  }
}

TEST(Aircraft, DoorOpensUpward) {
  scene::OffscreenView view;
  const osg::Vec3d eye(-0.5, 16, 1.2);
  const auto closed = aircraft_picture({}, eye, "aircraft_door_closed", &view);
  scene::AircraftPartsState state;
  state.door_open = 1;
  const auto open = aircraft_picture(state, eye, "aircraft_door_open");
  ASSERT_TRUE(closed && open);
  // Above the cabin roof (z 1.05) the open gull-wing door stands up to about z 1.6.
  const osg::Vec2 low = project(view, {0.15, 0, 1.25}), high = project(view, {0.15, 0, 1.6});
  const int x = static_cast<int>(low.x());
  const int above_closed = count_pixels(*closed, x - 25, static_cast<int>(low.y()), x + 25, static_cast<int>(high.y()), kNotSky);
  const int above_open = count_pixels(*open, x - 25, static_cast<int>(low.y()), x + 25, static_cast<int>(high.y()), kNotSky);
  EXPECT_LT(above_closed, 40) << "sky above the closed cabin";
  EXPECT_GT(above_open, 150) << "the open door stands above it";
}

TEST(Aircraft, PropellerTurnsWithItsAngle) {
  scene::OffscreenView view;
  const osg::Vec3d eye(14, 0, 0);  // straight ahead
  scene::AircraftPartsState vertical;  // the blades are modelled along z
  const auto a = aircraft_picture(vertical, eye, "aircraft_propeller_0", &view);
  scene::AircraftPartsState turned;
  turned.propeller_angle_rad = M_PI / 2;
  const auto b = aircraft_picture(turned, eye, "aircraft_propeller_90");
  ASSERT_TRUE(a && b);
  const osg::Vec2 top = project(view, {2.8, 0, 0.8}), side = project(view, {2.8, -0.8, 0});
  auto blade_pixels = [&](const osg::Image& image, osg::Vec2 at) {
    return count_pixels(image, static_cast<int>(at.x()) - 6, static_cast<int>(at.y()) - 6, static_cast<int>(at.x()) + 6,
                        static_cast<int>(at.y()) + 6, kDark);
  };
  EXPECT_GT(blade_pixels(*a, top), 10) << "a blade up at angle 0";
  EXPECT_LT(blade_pixels(*b, top), 3) << "gone from the top at 90 degrees";
  EXPECT_GT(blade_pixels(*b, side) + blade_pixels(*b, project(view, {2.8, 0.8, 0})), 10) << "and across instead";
}

TEST(Aircraft, ControlSurfacesFollowTheFlightModelsDeflections) {
  auto aircraft = scene::AircraftNode::create(kitty_hawk());
  ASSERT_TRUE(aircraft.ok()) << aircraft.error();
  const auto names = aircraft->part_names();
  for (const char* part : {"propeller", "gear_nose", "gear_left", "gear_right", "door", "aileron_left", "aileron_right",
                           "elevator", "rudder", "flap_left", "flap_right"})
    EXPECT_NE(std::find(names.begin(), names.end(), part), names.end()) << part;
  // The trailing edge of each surface, moved by the part's matrix, in the model frame.
  auto trailing_edge = [&](const char* part, const osg::Vec3d& point, const scene::AircraftPartsState& state) {
    aircraft->update(state);
    for (const auto& handle : aircraft->graph().parts)
      if (handle.name == part) return point * handle.transform->getMatrix();
    ADD_FAILURE() << part;
    return point;
  };
  scene::AircraftPartsState deflected;
  deflected.aileron_rad = 0.2;    // right trailing edge down, left up (roll left)
  deflected.elevator_rad = 0.2;   // trailing edge down
  deflected.rudder_rad = 0.2;     // trailing edge left
  deflected.flaps_rad = 0.3;      // down
  const osg::Vec3d right_aileron(-1.45, -4.0, -0.2), left_aileron(-1.45, 4.0, -0.2), elevator(-4.6, 0, 0.3),
      rudder(-4.6, 0, 1.0), flap(-1.6, 2.0, -0.35);
  EXPECT_LT(trailing_edge("aileron_right", right_aileron, deflected).z(), right_aileron.z() - 0.05);
  EXPECT_GT(trailing_edge("aileron_left", left_aileron, deflected).z(), left_aileron.z() + 0.05);
  EXPECT_LT(trailing_edge("elevator", elevator, deflected).z(), elevator.z() - 0.05);
  EXPECT_GT(trailing_edge("rudder", rudder, deflected).y(), rudder.y() + 0.05) << "+y is left in the model frame";
  EXPECT_LT(trailing_edge("flap_left", flap, deflected).z(), flap.z() - 0.05);
  // Limits: the elevator stops at 15 degrees down however hard the flight model asks.
  scene::AircraftPartsState hard;
  hard.elevator_rad = 1.0;
  const osg::Vec3d stopped = trailing_edge("elevator", elevator, hard);
  const osg::Vec3d hinge(-3.65 - 0.62 * 0.95, 0, 0.3);
  EXPECT_NEAR(std::atan2(hinge.z() - stopped.z(), hinge.x() - stopped.x()), 15 * M_PI / 180, 0.02);
}

TEST(Aircraft, SwitchesToCoarserLevelsWithDistance) {
  const auto& model = kitty_hawk();
  ASSERT_GE(model.lods.size(), 2u);
  auto aircraft = scene::AircraftNode::create(model);
  ASSERT_TRUE(aircraft.ok());
  auto* lod = dynamic_cast<osg::LOD*>(aircraft->graph().root.get());
  ASSERT_NE(lod, nullptr);
  ASSERT_EQ(lod->getNumChildren(), model.lods.size());
  for (unsigned l = 0; l < lod->getNumChildren(); ++l) EXPECT_FLOAT_EQ(lod->getMaxRange(l), model.lods[l].switch_out_m);
  CollectGeometry fine, coarse;
  lod->getChild(0)->accept(fine);
  lod->getChild(lod->getNumChildren() - 1)->accept(coarse);
  std::size_t fine_triangles = 0, coarse_triangles = 0;
  for (const auto* g : fine.geometries) fine_triangles += g->asGeometry()->getPrimitiveSet(0)->getNumIndices() / 3;
  for (const auto* g : coarse.geometries) coarse_triangles += g->asGeometry()->getPrimitiveSet(0)->getNumIndices() / 3;
  EXPECT_LT(coarse_triangles * 4, fine_triangles);
}

TEST(Database, ItsTilesShowTheirTextureAndCultureInTheViewer) {
  // A database built by fvss-db's own driver with textures and a city, then a finest tile as
  // the viewer makes it (terrain node, attach_tile_visuals, models read from models/).
  const test::AnalyticSurface surface(5110, 3830, 10, test::rugged_terrain(300, 12, 5));
  const auto dir = test::scratch_dir("visual_render_database") / "db";
  auto texturer = pipeline::TileTexturer::create({}, "", surface.info().frame, {0, 0, 5110, 3830});
  pipeline::CultureOptions city;
  city.city = "Middle,0.0173,0.0230";
  // A small town: the view, 900 m from its centre, sees its red-roofed outskirts and woods.
  city.rules.city_radius_m = 1000;
  auto culturist = pipeline::TileCulturist::create(city, surface.info().frame, {0, 0, 5110, 3830});
  ASSERT_TRUE(texturer.ok() && culturist.ok());
  pipeline::BuildOptions options;
  options.output_dir = dir.string();
  options.plan.max_error_m = 0.5;
  options.progress = false;
  options.visuals = {texturer->get(), culturist->get(), {}, nullptr};
  auto built = pipeline::build_database(surface, options);
  ASSERT_TRUE(built.ok()) << built.error();
  auto db = formats::Database::open(dir);
  ASSERT_TRUE(db.ok()) << db.error();
  scene::ModelLibrary models([&](const std::string& path) { return db->read_file(path); });
  auto tile = db->read_tile(formats::TileKey{1, 0, 0});
  ASSERT_TRUE(tile.ok()) << tile.error();
  osg::ref_ptr<osg::MatrixTransform> node = terrain::build_tile_node(*tile);
  const auto report = scene::attach_tile_visuals(*node, *tile, &models);
  ASSERT_TRUE(report.errors.empty()) << report.errors.front();
  EXPECT_TRUE(report.textured);
  EXPECT_GT(report.culture.instances, 100u);
  EXPECT_EQ(report.culture.missing, 0u);
  osg::ref_ptr<osg::Group> scene = new osg::Group;
  scene->setStateSet(terrain::make_terrain_state());
  scene->addChild(node);
  scene::OffscreenView view;
  view.width_px = 640;
  view.height_px = 400;
  view.clear_color = osg::Vec4(0.55f, 0.7f, 0.9f, 1);
  const osg::Vec3d centre(1900, 1300, 0.5 * (tile->min_height_m + tile->max_height_m));
  view.view = osg::Matrixd::lookAt(centre + osg::Vec3d(-300, -1000, 500), centre, osg::Vec3d(0, 0, 1));
  view.projection = osg::Matrixd::perspective(45, 1.6, 5, 20000);
  const auto image = render(*lit(scene, {0.3f, -0.4f, 0.85f}, 0.35f), view, "database_tile");
  ASSERT_TRUE(image);
  // The baked texture varies with the relief (not one flat tint), and red roofs stand on it.
  // Over a grid of ground pixels (not sky, not a red roof), the colours spread over many
  // steps of 8: an untextured lit tile of this relief shows a handful.
  std::set<int> shades;
  for (int y = 10; y < 300; y += 10)
    for (int x = 10; x < 640; x += 10) {
      const Rgb c = pixel(*image, x, y);
      if (c.b < c.g && c.r <= c.g + 45) shades.insert(c.r / 8 * 64 + c.g / 8);
    }
  EXPECT_GT(shades.size(), 12u) << "the hillshade and tint vary across the terrain";
  EXPECT_GT(count_pixels(*image, 0, 0, 640, 400, [](Rgb c) { return c.r > c.g + 45 && c.r > c.b + 45; }), 200)
      << "red roofs";
}
