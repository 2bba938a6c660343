#include "runtime/terrain/terrain_scene.h"

#include <atomic>
#include <chrono>
#include <cstdio>

#include "runtime/scene/tile_visuals.h"
#include "runtime/terrain/terrain_shading.h"
#include "runtime/terrain/tile_geometry.h"

namespace fvss::terrain {
namespace {

// A tile's node and whether its GL objects are compiled. The flag is set from the draw thread
// (the compile operation runs there), read on the update thread.
class RenderPayload final : public paging::TilePayload {
 public:
  RenderPayload(osg::ref_ptr<osg::MatrixTransform> node, bool textured) : node_(std::move(node)), textured_(textured) {}
  bool ready() const override { return compiled_.load(std::memory_order_acquire); }
  void mark_compiled() { compiled_.store(true, std::memory_order_release); }
  osg::MatrixTransform* node() const { return node_.get(); }
  bool textured() const { return textured_; }
  // Shaded and handed to the compile operation (update thread only): a key queued twice (evicted
  // and admitted again while it waited) is prepared once.
  bool prepared = false;

 private:
  osg::ref_ptr<osg::MatrixTransform> node_;
  bool textured_;
  std::atomic<bool> compiled_{false};
};

class MarkCompiled final : public osgUtil::IncrementalCompileOperation::CompileCompletedCallback {
 public:
  explicit MarkCompiled(std::shared_ptr<RenderPayload> payload) : payload_(std::move(payload)) {}
  // True: we merge the subgraph ourselves, in update().
  bool compileCompleted(osgUtil::IncrementalCompileOperation::CompileSet*) override {
    payload_->mark_compiled();
    return true;
  }

 private:
  std::shared_ptr<RenderPayload> payload_;
};

RenderPayload* payload_of(const paging::Pager& pager, const formats::TileKey& key) {
  const paging::LoadedTile* loaded = pager.tile(key);
  return loaded ? static_cast<RenderPayload*>(loaded->payload.get()) : nullptr;
}

// The renderer's part of a tile the pager has checked, built on the worker: its node, texture
// and culture. A texture or culture that does not decode leaves the tile plain, said once.
paging::PagerOptions with_render_payloads(paging::PagerOptions options, std::shared_ptr<scene::ModelLibrary> models) {
  options.build_payload = [models = std::move(models),
                           warn = options.warn](const formats::Tile& tile) -> std::shared_ptr<paging::TilePayload> {
    osg::ref_ptr<osg::MatrixTransform> node = build_tile_node(tile);
    const scene::TileVisualsReport visuals = scene::attach_tile_visuals(*node, tile, models.get());
    for (const std::string& error : visuals.errors) {
      const std::string line = "warning: " + error + " (the tile is drawn without it)";
      if (warn)
        warn(line);
      else
        std::fprintf(stderr, "%s\n", line.c_str());
    }
    return std::make_shared<RenderPayload>(std::move(node), visuals.textured);
  };
  return options;
}

}  // namespace

Result<std::unique_ptr<TerrainScene>> TerrainScene::open(const std::filesystem::path& directory,
                                                          paging::PagerOptions options,
                                                          const std::vector<paging::InjectedFault>& faults) {
  auto database = paging::open_paged_database(directory, faults);
  if (!database) return database.take_error();
  // The shared culture models under models/, read through the database's reference rules.
  auto models = std::make_shared<scene::ModelLibrary>(
      [files = database->database](const std::string& reference) { return files->read_file(reference); });
  return std::make_unique<TerrainScene>(std::move(*database), std::move(options), std::move(models));
}

TerrainScene::TerrainScene(paging::PagedDatabase database, paging::PagerOptions options,
                           std::shared_ptr<scene::ModelLibrary> models)
    : manifest_(std::move(database.manifest)),
      pager_(std::make_unique<paging::Pager>(std::move(database.layout), std::move(database.loader),
                                             with_render_payloads(std::move(options), std::move(models)))),
      root_(new osg::Group), surface_(make_surface_state()) {
  root_->setName("fvss terrain");
  root_->setStateSet(make_terrain_state());
}

TerrainScene::~TerrainScene() = default;

void TerrainScene::set_incremental_compile(osgUtil::IncrementalCompileOperation* compile) { compile_ = compile; }

void TerrainScene::update(const paging::PagingFrame& frame) {
  pager_->update(frame);
  last_update_ = {pager_->admitted().size(), false};
  const std::vector<formats::TileKey>& admitted = pager_->admitted();
  to_compile_.insert(to_compile_.end(), admitted.begin(), admitted.end());
  start_compiling();
  merge(pager_->drawn());
}

// Preparing a tile for the GL (its shading state, and the compile operation's walk of its
// subgraph, culture included) takes milliseconds on the update thread: a burst of admissions
// prepared in one frame makes that frame twice as long as its neighbours. So one tile a frame,
// more while under kCompileStartBudget_s; the rest wait (still resident, not yet drawn).
void TerrainScene::start_compiling() {
  constexpr double kCompileStartBudget_s = 0.003;
  const auto start = std::chrono::steady_clock::now();
  std::size_t started = 0;
  while (!to_compile_.empty()) {
    if (started > 0 && std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count() > kCompileStartBudget_s)
      break;
    const formats::TileKey key = to_compile_.front();
    to_compile_.pop_front();
    const paging::LoadedTile* loaded = pager_->tile(key);
    if (!loaded) continue;  // evicted while it waited
    auto payload = std::static_pointer_cast<RenderPayload>(loaded->payload);
    if (payload->prepared) continue;
    payload->prepared = true;
    ++started;
    // Here, on the update thread: the shared surface state's parent list is not thread-safe.
    shade_tile(*payload->node(), *loaded->header, payload->textured(), surface_.get());
    if (!compile_ || !compile_->isActive()) {
      payload->mark_compiled();  // compiled by the first draw instead
      continue;
    }
    osg::ref_ptr<osgUtil::IncrementalCompileOperation::CompileSet> set =
        new osgUtil::IncrementalCompileOperation::CompileSet(payload->node());
    set->_compileCompletedCallback = new MarkCompiled(payload);
    compile_->add(set.get());
  }
}

void TerrainScene::merge(const std::vector<formats::TileKey>& drawn) {
  if (drawn == attached_) return;
  root_->removeChildren(0, root_->getNumChildren());
  for (const formats::TileKey& key : drawn) root_->addChild(payload_of(*pager_, key)->node());
  attached_ = drawn;
  last_update_.merged = true;
}

}  // namespace fvss::terrain
