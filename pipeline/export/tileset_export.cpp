#include "pipeline/export/tileset_export.h"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <fstream>
#include <map>
#include <memory>
#include <mutex>

#include "formats/file_write.h"
#include "formats/model_codec.h"
#include "pipeline/common/worker_pool.h"
#include "pipeline/export/tile_content.h"
#include "pipeline/export/tile_names.h"

namespace fvss::pipeline::exporting {

namespace {

namespace fs = std::filesystem;

struct PlacedTile {
  TangentFrame frame;
  Vec3d lo{}, hi{};  // the box, in the frame
  double error_m = 0;
  std::string uri;
  std::vector<std::size_t> children;
};

// Culture models read on first use, kept for the export; shared by the workers.
class ModelCache {
 public:
  explicit ModelCache(const formats::Database& db) : db_(db) {}
  Result<const formats::Model*> get(const std::string& path) {
    const std::lock_guard<std::mutex> lock(mutex_);
    if (auto found = models_.find(path); found != models_.end()) return found->second.get();
    auto bytes = db_.read_file(path);
    if (!bytes) return bytes.take_error();
    auto model = formats::decode_model(*bytes);
    if (!model) return Error{path + ": " + model.error()};
    return models_.emplace(path, std::make_unique<formats::Model>(std::move(*model))).first->second.get();
  }
  std::size_t size() const {
    const std::lock_guard<std::mutex> lock(mutex_);
    return models_.size();
  }

 private:
  const formats::Database& db_;
  mutable std::mutex mutex_;
  std::map<std::string, std::unique_ptr<formats::Model>> models_;
};

// OGR transformations are not thread-safe: each tile's work takes one of its own from here and
// gives it back, so a worker reuses one instead of paying PROJ's search (tens of milliseconds).
class Placements {
 public:
  explicit Placements(const formats::Frame& frame) : frame_(frame) {}
  Result<std::unique_ptr<GlobePlacement>> take() {
    {
      const std::lock_guard<std::mutex> lock(mutex_);
      if (!free_.empty()) {
        auto p = std::move(free_.back());
        free_.pop_back();
        return p;
      }
    }
    auto made = GlobePlacement::create(frame_);
    if (!made) return made.take_error();
    return std::make_unique<GlobePlacement>(std::move(*made));
  }
  void give(std::unique_ptr<GlobePlacement> p) {
    const std::lock_guard<std::mutex> lock(mutex_);
    free_.push_back(std::move(p));
  }

 private:
  const formats::Frame& frame_;
  std::mutex mutex_;
  std::vector<std::unique_ptr<GlobePlacement>> free_;
};

Vec3d ecef_of_local(const TangentFrame& f, const Vec3d& local) {
  Vec3d p = f.origin_ecef;
  for (int a = 0; a < 3; ++a)
    for (int r = 0; r < 3; ++r) p[r] += f.axes[a][r] * local[a];
  return p;
}

// Grows the parent's box over the corners of its child's (each in its own frame).
void enclose(PlacedTile& parent, const PlacedTile& child) {
  for (int corner = 0; corner < 8; ++corner) {
    const Vec3d local{corner & 1 ? child.hi[0] : child.lo[0], corner & 2 ? child.hi[1] : child.lo[1],
                      corner & 4 ? child.hi[2] : child.lo[2]};
    const Vec3d p = parent.frame.to_local(ecef_of_local(child.frame, local));
    for (int a = 0; a < 3; ++a) parent.lo[a] = std::min(parent.lo[a], p[a]), parent.hi[a] = std::max(parent.hi[a], p[a]);
  }
}

// Column-major 4x4 taking `child` frame coordinates to `parent` frame ones (to ECEF without one).
nlohmann::json transform(const TangentFrame& child, const TangentFrame* parent) {
  nlohmann::json m = nlohmann::json::array();
  for (int a = 0; a < 3; ++a) {
    const Vec3d column = parent ? parent->direction_to_local(child.axes[a]) : child.axes[a];
    m.insert(m.end(), {column[0], column[1], column[2], 0.0});
  }
  const Vec3d t = parent ? parent->to_local(child.origin_ecef) : child.origin_ecef;
  m.insert(m.end(), {t[0], t[1], t[2], 1.0});
  return m;
}

nlohmann::json tile_json(const std::vector<PlacedTile>& tiles, std::size_t i, const TangentFrame* parent) {
  const PlacedTile& t = tiles[i];
  const Vec3d c{(t.lo[0] + t.hi[0]) / 2, (t.lo[1] + t.hi[1]) / 2, (t.lo[2] + t.hi[2]) / 2};
  const Vec3d h{(t.hi[0] - t.lo[0]) / 2, (t.hi[1] - t.lo[1]) / 2, (t.hi[2] - t.lo[2]) / 2};
  nlohmann::json j = {{"transform", transform(t.frame, parent)},
                      {"boundingVolume", {{"box", {c[0], c[1], c[2], h[0], 0, 0, 0, h[1], 0, 0, 0, h[2]}}}},
                      {"geometricError", t.error_m},
                      {"refine", "REPLACE"},
                      {"content", {{"uri", t.uri}}}};
  if (!t.children.empty()) {
    j["children"] = nlohmann::json::array();
    for (std::size_t child : t.children) j["children"].push_back(tile_json(tiles, child, &t.frame));
  }
  return j;
}

Status write_bytes(const fs::path& path, const std::vector<std::uint8_t>& bytes) {
  std::ofstream stream(path, std::ios::binary);
  stream.write(reinterpret_cast<const char*>(bytes.data()), static_cast<std::streamsize>(bytes.size()));
  if (!stream) return Error{"cannot write " + path.string()};
  return Ok{};
}

// One tile: its content written to OUT/tiles, its placement kept; `children` gets its
// children's files.
Result<PlacedTile> place_tile(const formats::Database& db, const std::string& path, const fs::path& out,
                              Placements& placements, const ModelLookup& model_of, std::vector<std::string>& children,
                              std::size_t& instances) {
  auto tile = db.read_tile(path);
  if (!tile) return tile.take_error();
  auto globe = placements.take();
  if (!globe) return globe.take_error();
  auto frame = tile_tangent_frame(*tile, **globe);
  auto content = frame ? tile_content(*tile, *frame, **globe, model_of) : Result<TileContent>(frame.take_error());
  placements.give(std::move(*globe));
  if (!content) return content.take_error();
  PlacedTile placed{*frame, content->min_enu, content->max_enu, tile->measured_error_m,
                    "tiles/" + flat_name(tile->key) + ".glb", {}};
  if (Status s = write_bytes(out / placed.uri, content->glb); !s) return s.take_error();
  children = tile->child_paths;
  instances = content->instances;
  return placed;
}

}  // namespace

Status export_tileset(const formats::Database& db, const fs::path& out, ExportReport& report) {
  Placements placements(db.manifest().frame);
  ModelCache models(db);
  const ModelLookup model_of = [&](const std::string& path) { return models.get(path); };
  WorkerPool pool(0);
  // Level by level, the workers sharing each level's tiles; tiles[] is in breadth-first order
  // (parents before children) whatever the threads do.
  struct Pending {
    std::string path;
    std::size_t parent;
  };
  std::vector<PlacedTile> tiles;
  std::vector<Pending> level{{db.manifest().root_tile, 0}};
  while (!level.empty()) {
    std::vector<PlacedTile> placed(level.size());
    std::vector<std::vector<std::string>> children(level.size());
    std::vector<std::size_t> instances(level.size());
    Status s = pool.run(static_cast<std::int64_t>(level.size()), [&](std::int64_t i) -> Status {
      const auto n = static_cast<std::size_t>(i);
      auto tile = place_tile(db, level[n].path, out, placements, model_of, children[n], instances[n]);
      if (!tile) return tile.take_error();
      placed[n] = std::move(*tile);
      return Ok{};
    });
    if (!s) return s;
    std::vector<Pending> next;
    for (std::size_t n = 0; n < level.size(); ++n) {
      const std::size_t index = tiles.size();
      if (index > 0) tiles[level[n].parent].children.push_back(index);
      for (const auto& child : children[n]) next.push_back({child, index});
      report.instances += instances[n];
      ++report.files;
      tiles.push_back(std::move(placed[n]));
    }
    level = std::move(next);
  }
  // Children before parents: boxes enclose and errors dominate every descendant.
  for (std::size_t i = tiles.size(); i-- > 0;)
    for (std::size_t child : tiles[i].children) {
      enclose(tiles[i], tiles[child]);
      tiles[i].error_m = std::max(tiles[i].error_m, tiles[child].error_m);
    }
  const formats::Manifest& m = db.manifest();
  nlohmann::json tileset = {
      {"asset", {{"version", "1.1"}, {"generator", "fvss-db export --format 3dtiles"}}},
      {"geometricError", std::max(tiles.front().error_m, m.max_height_m - m.min_height_m)},
      {"root", tile_json(tiles, 0, nullptr)}};
  report.tiles = tiles.size();
  report.models = models.size();
  ++report.files;
  return formats::write_file_atomically(out / "tileset.json", tileset.dump() + "\n");
}

}  // namespace fvss::pipeline::exporting
