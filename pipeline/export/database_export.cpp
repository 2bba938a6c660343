#include "pipeline/export/database_export.h"

#include <osg/PagedLOD>
#include <osg/ProxyNode>
#include <osg/Texture2D>
#include <osgDB/Registry>
#include <osgDB/WriteFile>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <sstream>

#include "formats/culture_section.h"
#include "formats/texture_section.h"
#include "formats/database.h"
#include "formats/model_codec.h"
#include "pipeline/export/export_scene.h"
#include "formats/file_write.h"
#include "pipeline/export/gltf_model.h"
#include "pipeline/export/tileset_export.h"
#include "pipeline/export/tile_names.h"
#include "pipeline/model/lod_chain.h"

namespace fvss::pipeline {

namespace fs = std::filesystem;
using namespace exporting;

namespace {

std::string model_stem(const std::string& path) { return fs::path(path).stem().string(); }

struct Walk {
  std::vector<formats::Tile> tiles;                  // parents before children
  std::map<formats::TileKey, std::size_t> index;
  std::set<std::string> models;                      // referenced model paths
};

Result<Walk> walk(const formats::Database& db) {
  Walk w;
  std::vector<std::string> queue{db.manifest().root_tile};
  for (std::size_t next = 0; next < queue.size(); ++next) {
    auto tile = db.read_tile(queue[next]);
    if (!tile) return tile.take_error();
    if (const auto* section = formats::find_section(*tile, formats::kSectionCulture)) {
      auto culture = formats::decode_culture_section(section->bytes);
      if (!culture) return Error{queue[next] + ": " + culture.error()};
      for (const auto& ref : culture->models) w.models.insert(ref.path);
    }
    for (const auto& child : tile->child_paths) queue.push_back(child);
    w.index[tile->key] = w.tiles.size();
    w.tiles.push_back(std::move(*tile));
  }
  return w;
}

// Where a tile's error is one pixel on the reference display, reached from anywhere over it.
// A finest tile has nothing finer to give way to: it is drawn from any distance.
double split_distance_m(const formats::Tile& tile) {
  if (tile.child_paths.empty()) return 0;
  const double pixels_per_radian = reference_pixels_per_radian(LodOptions{});
  return tile.error_budget_m * pixels_per_radian + tile.size_m() * std::sqrt(0.5);
}

osg::Vec3d tile_centre(const formats::Tile& tile) {
  return {tile.origin_x_m + tile.size_m() / 2, tile.origin_y_m + tile.size_m() / 2,
          (tile.min_height_m + tile.max_height_m) / 2.0};
}

Status write_node(const osg::Node& node, const fs::path& path, const std::string& options = "") {
  osg::ref_ptr<osgDB::Options> opts = new osgDB::Options(options);
  if (!osgDB::writeNodeFile(node, path.string(), opts.get())) return Error{"cannot write " + path.string()};
  return Ok{};
}

Result<std::map<std::string, formats::Model>> read_models(const formats::Database& db, const std::set<std::string>& paths) {
  std::map<std::string, formats::Model> models;
  for (const auto& path : paths) {
    auto bytes = db.read_file(path);
    if (!bytes) return bytes.take_error();
    auto model = formats::decode_model(*bytes);
    if (!model) return Error{path + ": " + model.error()};
    models.emplace(path, std::move(*model));
  }
  return models;
}

// The tile's own content: its mesh and its culture (references relative to `from_dir`).
osg::ref_ptr<osg::Group> content(const formats::Tile& tile, const TextureRef& texture, const std::string& models_prefix,
                                 const std::string& extension, bool share, std::size_t& instances) {
  osg::ref_ptr<osg::MatrixTransform> node = tile_node(tile, texture);
  if (const auto* section = formats::find_section(tile, formats::kSectionCulture))
    if (auto culture = formats::decode_culture_section(section->bytes)) {
      node->addChild(culture_node(*culture, [&](const std::string& p) { return models_prefix + model_stem(p) + extension; },
                                  share));
      instances += culture->instances.size();
    }
  return node;
}

Status export_osgb(const formats::Database&, const Walk& w, const std::map<std::string, formats::Model>& models,
                   const fs::path& out, ExportReport& report) {
  for (const auto& [path, model] : models)
    if (Status s = write_node(*model_node(model), out / "models" / (model_stem(path) + ".osgb")); !s) return s;
  // The PagedLOD of a tile, its geometry inline, its children's file as the near range. From
  // root.osgb (in OUT) the references carry the tiles/ and models/ prefixes; from a tile file
  // (in OUT/tiles) they are relative to that folder.
  auto paged = [&](const formats::Tile& tile, bool in_root) {
    osg::ref_ptr<osg::PagedLOD> lod = new osg::PagedLOD;
    lod->setCenterMode(osg::LOD::USER_DEFINED_CENTER);
    lod->setCenter(tile_centre(tile));
    lod->setRadius(tile.size_m() * std::sqrt(0.5));
    const double split = split_distance_m(tile);
    lod->addChild(content(tile, {}, in_root ? "models/" : "../models/", ".osgb", true, report.instances), split, 1e30);
    if (!tile.child_paths.empty()) {
      lod->setFileName(1, (in_root ? "tiles/" : "") + flat_name(tile.key) + ".osgb");
      lod->setRange(1, 0, split);
    }
    return lod;
  };
  for (const formats::Tile& tile : w.tiles) {
    if (tile.child_paths.empty()) continue;
    osg::ref_ptr<osg::Group> children = new osg::Group;
    for (const auto& key : tile.key.children())
      if (auto found = w.index.find(key); found != w.index.end()) children->addChild(paged(w.tiles[found->second], false));
    if (Status s = write_node(*children, out / "tiles" / (flat_name(tile.key) + ".osgb")); !s) return s;
    ++report.files;
  }
  osg::ref_ptr<osg::Group> root = new osg::Group;
  root->addChild(paged(w.tiles.front(), true));
  if (Status s = write_node(*root, out / "root.osgb"); !s) return s;
  report.files += 1 + models.size();
  return Ok{};
}

// OSG's OpenFlight writer writes a texture's .attr file at the texture's name relative to the
// current directory (it cannot be told where), and its palette keeps that name: the texture
// names are relative to the .flt file, and each file is written from inside its folder.
class InDirectory {
 public:
  explicit InDirectory(const fs::path& dir) : previous_(fs::current_path()) { fs::current_path(dir); }
  ~InDirectory() {
    std::error_code ec;
    fs::current_path(previous_, ec);
  }
  InDirectory(const InDirectory&) = delete;
  InDirectory& operator=(const InDirectory&) = delete;

 private:
  fs::path previous_;
};

// Writes the model's textures as PNG files in `dir` ("<stem>_<texture>.png") and names its
// images so, relative to `dir`.
Status place_model_textures(osg::Node& node, const fs::path& dir, const std::string& stem) {
  class Visitor : public osg::NodeVisitor {
   public:
    Visitor(fs::path d, std::string s) : osg::NodeVisitor(TRAVERSE_ALL_CHILDREN), dir(std::move(d)), stem(std::move(s)) {}
    void apply(osg::Node& n) override {
      if (osg::StateSet* state = n.getStateSet()) visit(*state);
      if (osg::Geode* geode = n.asGeode())
        for (unsigned d = 0; d < geode->getNumDrawables(); ++d)
          if (osg::StateSet* state = geode->getDrawable(d)->getStateSet()) visit(*state);
      traverse(n);
    }
    void visit(osg::StateSet& state) {
      auto* texture = dynamic_cast<osg::Texture2D*>(state.getTextureAttribute(0, osg::StateAttribute::TEXTURE));
      if (!texture || !texture->getImage() || done.count(texture->getImage())) return;
      osg::Image* image = texture->getImage();
      const std::string name = stem + "_" + image->getFileName() + ".png";
      ok = ok && osgDB::writeImageFile(*image, (dir / name).string());
      image->setFileName(name);
      done.insert(image);
    }
    fs::path dir;
    std::string stem;
    std::set<const osg::Image*> done;
    bool ok = true;
  };
  Visitor visitor(dir, stem);
  node.accept(visitor);
  if (!visitor.ok) return Error{"cannot write the textures of model " + stem + " in " + dir.string()};
  return Ok{};
}

Status export_flt(const Walk& w, const std::map<std::string, formats::Model>& models, const fs::path& out,
                  ExportReport& report) {
  const fs::path tiles = fs::absolute(out / "tiles"), model_dir = fs::absolute(out / "models");
  const std::string options = "tempDir=\"" + tiles.string() + "\"";
  for (const auto& [path, model] : models) {
    osg::ref_ptr<osg::Node> node = model_node(model);
    if (Status s = place_model_textures(*node, model_dir, model_stem(path)); !s) return s;
    const InDirectory here(model_dir);
    if (Status s = write_node(*node, model_dir / (model_stem(path) + ".flt"), options); !s) return s;
  }
  for (const formats::Tile& tile : w.tiles) {
    const std::string name = flat_name(tile.key);
    TextureRef texture{TextureForm::kReferencedFile, name + ".png"};
    if (osg::ref_ptr<osg::Image> image = tile_texture_image(tile)) {
      if (!osgDB::writeImageFile(*image, (tiles / texture.file_name).string()))
        return Error{"cannot write " + (tiles / texture.file_name).string()};
      ++report.files;
    }
    osg::ref_ptr<osg::LOD> lod = new osg::LOD;
    lod->setCenterMode(osg::LOD::USER_DEFINED_CENTER);
    lod->setCenter(tile_centre(tile));
    const double split = split_distance_m(tile);
    lod->addChild(content(tile, texture, "../models/", ".flt", false, report.instances), split, 1e30);
    if (!tile.child_paths.empty()) {
      osg::ref_ptr<osg::Group> near = new osg::Group;
      for (const auto& key : tile.key.children())
        if (w.index.count(key)) {
          osg::ref_ptr<osg::ProxyNode> child = new osg::ProxyNode;
          child->setFileName(0, flat_name(key) + ".flt");
          near->addChild(child);
        }
      lod->addChild(near, 0, split);
    }
    osg::ref_ptr<osg::Group> top = new osg::Group;
    top->addChild(lod);
    const InDirectory here(tiles);
    if (Status s = write_node(*top, tiles / (name + ".flt"), options); !s) return s;
    ++report.files;
  }
  // OUT/root.flt: one external reference to the root tile, the database's entry point.
  osg::ref_ptr<osg::Group> entry = new osg::Group;
  osg::ref_ptr<osg::ProxyNode> root = new osg::ProxyNode;
  root->setFileName(0, "tiles/" + flat_name(w.tiles.front().key) + ".flt");
  entry->addChild(root);
  if (Status s = write_node(*entry, fs::absolute(out) / "root.flt", options); !s) return s;
  report.files += 1 + models.size();
  return Ok{};
}

}  // namespace

Result<ExportReport> export_database(const std::string& database, ExportFormat format, const std::string& output) {
  auto db = formats::Database::open(database);
  if (!db) return db.take_error();
  const fs::path out(output);
  std::error_code ec;
  if (fs::exists(out, ec) && !fs::is_empty(out, ec))
    return Error{"export output " + output + " exists and is not empty (give a new folder)"};
  // 3D Tiles embeds the models in its tiles: it has no models/ folder.
  const std::vector<std::string> folders =
      format == ExportFormat::k3dTiles ? std::vector<std::string>{"tiles"} : std::vector<std::string>{"tiles", "models"};
  for (const std::string& sub : folders) {
    fs::create_directories(out / sub, ec);
    if (ec) return Error{"cannot create " + (out / sub).string() + ": " + ec.message()};
  }
  ExportReport report;
  if (format == ExportFormat::k3dTiles) {  // tile by tile, never holding the database
    if (Status s = export_tileset(*db, out, report); !s) return s.take_error();
    return report;
  }
  auto w = walk(*db);
  if (!w) return w.take_error();
  auto models = read_models(*db, w->models);
  if (!models) return models.take_error();
  report.tiles = w->tiles.size();
  report.models = models->size();
  Status status = Ok{};
  switch (format) {
    case ExportFormat::kOsgb: status = export_osgb(*db, *w, *models, out, report); break;
    case ExportFormat::kOpenFlight: status = export_flt(*w, *models, out, report); break;
    case ExportFormat::k3dTiles: break;  // returned above
  }
  if (!status) return status.take_error();
  return report;
}

Status export_model_glb(const std::string& model_file, const std::string& output) {
  std::ifstream in(model_file, std::ios::binary);
  if (!in) return Error{"cannot read model " + model_file};
  const std::vector<std::uint8_t> bytes{std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
  auto model = formats::decode_model(bytes);
  if (!model) return Error{model_file + ": " + model.error()};
  return formats::write_file_atomically(output, model_glb(*model, "fvss-db export --format glb"));
}

}  // namespace fvss::pipeline
