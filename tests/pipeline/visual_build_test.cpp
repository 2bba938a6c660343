// The database build with its visual step, and the exports that read it back: every tile of a
// build carries its texture (texels as large as its posts), the finest tiles their culture,
// whose model references all resolve to files under models/; rebuilding gives the same bytes;
// and the osgb, OpenFlight and 3D Tiles exports read back with OSG's and assimp's own readers show
// the same tiles, triangles, textures and culture instances.
#include <gtest/gtest.h>

#include <assimp/postprocess.h>
#include <assimp/scene.h>
#include <osg/Geode>
#include <osg/Geometry>
#include <osg/LOD>
#include <osg/PagedLOD>
#include <osg/ProxyNode>
#include <osg/Texture2D>
#include <osgDB/ReadFile>

#include <assimp/Importer.hpp>
#include <filesystem>
#include <map>
#include <set>

#include "formats/culture_section.h"
#include "formats/database.h"
#include "formats/model_codec.h"
#include "formats/texture_section.h"
#include "pipeline/assembly/build_driver.h"
#include "pipeline/check/db_check.h"
#include "pipeline/export/database_export.h"
#include "tests/pipeline/analytic_surface.h"
#include "tests/pipeline/db_files.h"
#include "tests/support/process.h"
#include "tests/support/shared_data.h"

namespace fvss::pipeline {
namespace {

namespace fs = std::filesystem;

test::AnalyticSurface surface() { return test::AnalyticSurface(5110, 3830, 10, test::rugged_terrain(300, 8, 3)); }

// A city at the data's middle (the analytic frame is a transverse Mercator at 0 N, 0 E).
CultureOptions city() {
  CultureOptions c;
  c.city = "Middle,0.0173,0.0230";
  return c;
}

Result<BuildReport> build_visual(const fs::path& dir, const ElevationSurface& s) {
  auto texturer = TileTexturer::create({}, "", s.info().frame, {0, 0, 5110, 3830});
  auto culturist = TileCulturist::create(city(), s.info().frame, {0, 0, 5110, 3830});
  if (!texturer) return texturer.take_error();
  if (!culturist) return culturist.take_error();
  BuildOptions o;
  o.output_dir = dir.string();
  o.plan.max_error_m = 0.5;
  o.threads = 2;
  o.progress = false;
  o.created_by = "visual_build_test";
  o.name = "visual";
  o.visuals = {texturer->get(), culturist->get(), {}, nullptr};
  return build_database(s, o);
}

// Built once per test program: ctest runs each test in its own process, in parallel, so each
// builds its own (about 10 s) in a folder of its own name.
const fs::path& database() {
  static const fs::path dir = [] {
    const std::string test = ::testing::UnitTest::GetInstance()->current_test_info()->name();
    const fs::path d = test::scratch_dir("visual_build_" + test) / "db";
    const auto s = surface();
    auto report = build_visual(d, s);
    EXPECT_TRUE(report.ok()) << report.error();
    return d;
  }();
  return dir;
}

std::size_t triangles_of(osg::Node& node) {
  struct Count : osg::NodeVisitor {
    Count() : osg::NodeVisitor(TRAVERSE_ALL_CHILDREN) {}
    void apply(osg::Geode& geode) override {
      for (unsigned d = 0; d < geode.getNumDrawables(); ++d)
        if (const osg::Geometry* g = geode.getDrawable(d)->asGeometry())
          for (unsigned p = 0; p < g->getNumPrimitiveSets(); ++p) triangles += g->getPrimitiveSet(p)->getNumIndices() / 3;
    }
    void apply(osg::ProxyNode&) override {}  // culture models are counted apart
    std::size_t triangles = 0;
  } count;
  node.accept(count);
  return count.triangles;
}

}  // namespace

TEST(VisualBuild, EveryTileHasItsTextureAndTheFinestTheirCulture) {
  auto db = formats::Database::open(database());
  ASSERT_TRUE(db.ok()) << db.error();
  const int finest = static_cast<int>(db->manifest().levels.size()) - 1;
  std::size_t instances = 0;
  std::vector<std::string> queue{db->manifest().root_tile};
  for (std::size_t k = 0; k < queue.size(); ++k) {
    auto tile = db->read_tile(queue[k]);
    ASSERT_TRUE(tile.ok()) << tile.error();
    for (const auto& child : tile->child_paths) queue.push_back(child);
    const auto* texture_section = formats::find_section(*tile, formats::kSectionTexture);
    ASSERT_NE(texture_section, nullptr) << queue[k];
    auto texture = formats::decode_texture_section(texture_section->bytes);
    ASSERT_TRUE(texture.ok()) << texture.error();
    // Texels as large as the level's posts: 256 texels over the 256 post intervals, their
    // outermost centres on the tile's edges.
    EXPECT_NEAR(texture->texel_size_m, tile->post_spacing_m() * 256 / 255, 1e-9) << queue[k];
    const auto* culture_section = formats::find_section(*tile, formats::kSectionCulture);
    if (tile->key.level != finest) {
      EXPECT_EQ(culture_section, nullptr) << "culture lives in the finest tiles only";
      continue;
    }
    ASSERT_NE(culture_section, nullptr) << queue[k];
    auto culture = formats::decode_culture_section(culture_section->bytes);
    ASSERT_TRUE(culture.ok()) << culture.error();
    instances += culture->instances.size();
    for (const auto& ref : culture->models) {
      auto bytes = db->read_file(ref.path);
      ASSERT_TRUE(bytes.ok()) << ref.path << ": " << bytes.error();
      EXPECT_TRUE(formats::decode_model(*bytes).ok()) << ref.path;
    }
  }
  EXPECT_EQ(queue.size(), db->manifest().tile_count);
  EXPECT_GT(instances, 1000u) << "a city of 5 x 4 km";
  EXPECT_TRUE(db->read_file("models/kitty_hawk_500.fvm").ok()) << "the default aircraft ships with the database";
}

TEST(VisualBuild, IsDeterministicAndStillPassesCheck) {
  const auto s = surface();
  const fs::path again = test::scratch_dir("visual_build_again") / "db";
  auto report = build_visual(again, s);
  ASSERT_TRUE(report.ok()) << report.error();
  const auto a = test::read_tree(database()), b = test::read_tree(again);
  ASSERT_EQ(a.size(), b.size());
  for (const auto& [path, bytes] : a) {
    ASSERT_TRUE(b.count(path)) << path;
    EXPECT_TRUE(bytes == b.at(path)) << path << " differs between two builds";
  }
  CheckOptions check;
  check.sources = &s;
  auto result = check_database(database().string(), check);
  ASSERT_TRUE(result.ok()) << result.error();
  EXPECT_TRUE(result->ok()) << result->failures.front();
}

TEST(Export, OsgbPagedLodTreeReadsBackWithEveryTile) {
  const fs::path out = test::scratch_dir("export_osgb") / "out";
  auto report = export_database(database().string(), ExportFormat::kOsgb, out.string());
  ASSERT_TRUE(report.ok()) << report.error();
  auto db = formats::Database::open(database());
  ASSERT_TRUE(db.ok());
  EXPECT_EQ(report->tiles, db->manifest().tile_count);
  osg::ref_ptr<osg::Node> root = osgDB::readNodeFile((out / "root.osgb").string());
  ASSERT_TRUE(root.valid());
  // Walk the PagedLOD tree as osgviewer's pager would, loading each child file.
  std::size_t tiles = 0, textured = 0, proxies_loaded = 0;
  std::vector<std::pair<osg::ref_ptr<osg::Node>, fs::path>> pending{{root, out}};
  while (!pending.empty()) {
    auto [node, dir] = pending.back();
    pending.pop_back();
    struct Find : osg::NodeVisitor {
      Find() : osg::NodeVisitor(TRAVERSE_ALL_CHILDREN) {}
      void apply(osg::PagedLOD& lod) override {
        lods.push_back(&lod);
        lod.getChild(0)->accept(*this);
      }
      void apply(osg::Geode& geode) override {
        if (const auto* g = geode.getDrawable(0)->asGeometry(); g && g->getStateSet() &&
                                                                g->getStateSet()->getTextureAttribute(0, osg::StateAttribute::TEXTURE))
          ++textured;
      }
      void apply(osg::ProxyNode& proxy) override { loaded += proxy.getNumChildren() > 0; }
      std::vector<osg::PagedLOD*> lods;
      std::size_t textured = 0, loaded = 0;
    } find;
    node->accept(find);
    textured += find.textured;
    proxies_loaded += find.loaded;
    for (osg::PagedLOD* lod : find.lods) {
      ++tiles;
      const std::string name = lod->getChild(0)->getName();  // tiles/L/X/Y.fvt
      auto tile = db->read_tile(name);
      ASSERT_TRUE(tile.ok()) << name;
      EXPECT_EQ(triangles_of(*lod->getChild(0)), tile->mesh.indices.size() / 3) << name << ", skirts included";
      if (lod->getNumFileNames() > 1 && !lod->getFileName(1).empty()) {
        const fs::path file = dir / lod->getFileName(1);
        osg::ref_ptr<osg::Node> children = osgDB::readNodeFile(file.string());
        ASSERT_TRUE(children.valid()) << file;
        EXPECT_LT(lod->getMaxRange(1), 1e29) << "children are the near range";
        pending.push_back({children, file.parent_path()});
      }
    }
  }
  EXPECT_EQ(tiles, db->manifest().tile_count);
  EXPECT_EQ(textured, tiles) << "every tile keeps its texture";
  EXPECT_GT(proxies_loaded, 0u) << "culture references resolve to models/*.osgb";
}

TEST(Export, OpenFlightTilesHaveLodAndExternalReferenceRecords) {
  const fs::path out = test::scratch_dir("export_flt") / "out";
  auto report = export_database(database().string(), ExportFormat::kOpenFlight, out.string());
  ASSERT_TRUE(report.ok()) << report.error();
  auto db = formats::Database::open(database());
  ASSERT_TRUE(db.ok());
  std::size_t files = 0, culture_refs = 0, child_refs = 0;
  for (const auto& entry : fs::directory_iterator(out / "tiles")) {
    if (entry.path().extension() != ".flt") continue;
    ++files;
    osg::ref_ptr<osg::Node> node = osgDB::readNodeFile(entry.path().string());
    ASSERT_TRUE(node.valid()) << entry.path();
    struct Find : osg::NodeVisitor {
      Find() : osg::NodeVisitor(TRAVERSE_ALL_CHILDREN) {}
      void apply(osg::LOD& lod) override {
        lods.push_back(&lod);
        traverse(lod);
      }
      void apply(osg::ProxyNode& proxy) override {
        const std::string file = proxy.getFileName(0);
        (file.find("models") != std::string::npos ? culture : children) += 1;
        loaded += proxy.getNumChildren() > 0;
      }
      std::vector<osg::LOD*> lods;
      std::size_t culture = 0, children = 0, loaded = 0;
    } find;
    node->accept(find);
    ASSERT_FALSE(find.lods.empty()) << entry.path() << " has LOD records";
    culture_refs += find.culture;
    child_refs += find.children;
    EXPECT_EQ(find.loaded, find.culture + find.children) << "every external reference of " << entry.path() << " resolves";
    // The far LOD's geometry is the tile's mesh.
    const std::string stem = entry.path().stem().string();
    const auto a = stem.find('_'), b = stem.rfind('_');
    const formats::TileKey key{std::stoi(stem.substr(0, a)), static_cast<std::uint32_t>(std::stoul(stem.substr(a + 1, b - a - 1))),
                               static_cast<std::uint32_t>(std::stoul(stem.substr(b + 1)))};
    auto tile = db->read_tile(key);
    ASSERT_TRUE(tile.ok());
    std::size_t far_triangles = 0;
    for (osg::LOD* lod : find.lods)
      for (unsigned c = 0; c < lod->getNumChildren(); ++c)
        if (lod->getMaxRange(c) > 1e29) far_triangles += triangles_of(*lod->getChild(c));
    EXPECT_EQ(far_triangles, tile->mesh.indices.size() / 3) << entry.path();
    EXPECT_EQ(find.children, tile->child_paths.size()) << entry.path();
  }
  EXPECT_EQ(files, db->manifest().tile_count);
  EXPECT_EQ(culture_refs, report->instances) << "one external reference per culture instance";
  EXPECT_EQ(child_refs + 1, files) << "every tile but the root is referenced by its parent";
  EXPECT_TRUE(fs::exists(out / "root.flt"));
}

// The 3D Tiles content read back by assimp, a glTF reader of its own (the validator, CesiumJS
// and the placement on the globe are tests/clients): each tile's terrain with its triangles and
// texture, and a mesh for each culture model the tile instances.
TEST(Export, ThreeDTilesContentReadsBackWithAssimp) {
  const fs::path out = test::scratch_dir("export_3dtiles") / "out";
  auto report = export_database(database().string(), ExportFormat::k3dTiles, out.string());
  ASSERT_TRUE(report.ok()) << report.error();
  auto db = formats::Database::open(database());
  ASSERT_TRUE(db.ok());
  std::size_t files = 0, instances = 0;
  for (const auto& entry : fs::directory_iterator(out / "tiles")) {
    ++files;
    Assimp::Importer importer;
    const aiScene* scene = importer.ReadFile(entry.path().string(), aiProcess_ValidateDataStructure);
    ASSERT_NE(scene, nullptr) << entry.path() << ": " << importer.GetErrorString();
    const std::string stem = entry.path().stem().string();
    const auto a = stem.find('_'), b = stem.rfind('_');
    const formats::TileKey key{std::stoi(stem.substr(0, a)), static_cast<std::uint32_t>(std::stoul(stem.substr(a + 1, b - a - 1))),
                               static_cast<std::uint32_t>(std::stoul(stem.substr(b + 1)))};
    auto tile = db->read_tile(key);
    ASSERT_TRUE(tile.ok());
    std::set<std::string> meshes;
    const aiMesh* terrain = nullptr;
    for (unsigned m = 0; m < scene->mNumMeshes; ++m) {
      meshes.insert(scene->mMeshes[m]->mName.C_Str());
      if (std::string(scene->mMeshes[m]->mName.C_Str()) == formats::tile_path(key)) terrain = scene->mMeshes[m];
    }
    ASSERT_NE(terrain, nullptr) << entry.path() << " has its terrain mesh";
    EXPECT_EQ(terrain->mNumFaces, tile->mesh.indices.size() / 3) << entry.path();
    EXPECT_GE(scene->mNumTextures, 1u) << "the terrain texture is embedded";
    if (const auto* section = formats::find_section(*tile, formats::kSectionCulture)) {
      auto culture = formats::decode_culture_section(section->bytes);
      ASSERT_TRUE(culture.ok());
      instances += culture->instances.size();
      std::set<std::uint16_t> used;
      for (const auto& i : culture->instances) used.insert(i.model);
      for (std::uint16_t m : used) {
        auto bytes = db->read_file(culture->models[m].path);
        ASSERT_TRUE(bytes.ok());
        auto model = formats::decode_model(*bytes);
        ASSERT_TRUE(model.ok());
        // assimp names a glTF mesh's primitives NAME-0, NAME-1, ... when it has several.
        const auto found = meshes.lower_bound(model->name);
        EXPECT_TRUE(found != meshes.end() && found->rfind(model->name, 0) == 0)
            << entry.path() << " has the mesh of " << model->name;
      }
    }
  }
  EXPECT_EQ(files, db->manifest().tile_count);
  EXPECT_EQ(instances, report->instances) << "every culture instance is exported";
  EXPECT_TRUE(fs::exists(out / "tileset.json"));
}

TEST(Export, BadArgumentsAreOneLine) {
  const fs::path busy = test::scratch_dir("export_bad") / "busy";
  fs::create_directories(busy);
  std::ofstream(busy / "file") << "x";
  const std::vector<std::vector<std::string>> runs = {
      {"export", database().string(), "--format", "obj", (busy.parent_path() / "new").string()},
      {"export", database().string(), "--format", "osgb", busy.string()},
      {"export", (busy.parent_path() / "nothing").string(), "--format", "3dtiles", (busy.parent_path() / "new2").string()}};
  for (const auto& args : runs) {
    auto run = test::run_process(FVSS_DB_EXE, args);
    EXPECT_NE(run.exit_code, 0);
    EXPECT_EQ(test::count_lines(run.err), 1) << run.err;
    EXPECT_EQ(run.err.rfind("fvss-db: error: ", 0), 0u) << run.err;
  }
}

}  // namespace fvss::pipeline
