// The terrain as the viewer shows it: a paging::Pager whose workers also build each tile's
// OpenSceneGraph node, whose tiles reach the scene graph only once their GL objects are
// compiled (osgUtil::IncrementalCompileOperation, when the viewer has one), and whose drawn set
// is merged into root() in one place: update(), called from the update traversal. A missing or
// corrupt tile is one warning line; its parent stays on screen.
//
// Use: add root() to the scene; each frame call update() with the camera (and the predicted
// path for the predictive policy); read stats() for the HUD; hand heights() to the flight model.
#pragma once

#include <osg/Group>
#include <osg/ref_ptr>
#include <osgUtil/IncrementalCompileOperation>

#include <deque>
#include <filesystem>
#include <memory>
#include <vector>

#include "formats/manifest.h"
#include "runtime/paging/database_loader.h"
#include "runtime/paging/pager.h"
#include "runtime/scene/model_library.h"

namespace fvss::terrain {

class TerrainScene {
 public:
  // One error line when the directory cannot be paged (not a database, bad manifest). `faults`:
  // reads through a fault injector (runtime/paging/fault_injection.h).
  static Result<std::unique_ptr<TerrainScene>> open(const std::filesystem::path& directory,
                                                    paging::PagerOptions options,
                                                    const std::vector<paging::InjectedFault>& faults = {});
  // The database's loader reads, decodes and checks tiles; the pager checks each against the
  // layout, then the scene builds its node on the worker, with the tile's texture and (given the
  // database's shared models) its culture.
  TerrainScene(paging::PagedDatabase database, paging::PagerOptions options,
               std::shared_ptr<scene::ModelLibrary> models = nullptr);
  ~TerrainScene();
  TerrainScene(const TerrainScene&) = delete;
  TerrainScene& operator=(const TerrainScene&) = delete;

  // The node to add to the scene: the drawn tiles, under the terrain's shared state.
  osg::Group* root() const { return root_.get(); }

  // With a compile operation whose contexts are assigned (osgViewer does it on realize), tiles
  // are drawn only once their VBOs are compiled; without one they compile at first draw.
  void set_incremental_compile(osgUtil::IncrementalCompileOperation* compile);

  // Pages and merges; the only call that changes root()'s children.
  void update(const paging::PagingFrame& frame);

  // What the last update() did to the scene: the loads it took in (decoded on a worker, now
  // resident and handed to the GL compilation) and whether root()'s children changed.
  struct UpdateActivity {
    std::size_t admitted = 0;
    bool merged = false;
  };
  const UpdateActivity& last_update() const { return last_update_; }

  const formats::Manifest& manifest() const { return manifest_; }
  const paging::PagerStats& stats() const { return pager_->stats(); }
  const paging::Pager& pager() const { return *pager_; }
  paging::Pager& pager() { return *pager_; }
  std::shared_ptr<const paging::TerrainHeightQuery> heights() const { return pager_->heights(); }

 private:
  void start_compiling();
  void merge(const std::vector<formats::TileKey>& drawn);

  formats::Manifest manifest_;
  std::unique_ptr<paging::Pager> pager_;
  osg::ref_ptr<osg::Group> root_;
  osg::ref_ptr<osg::StateSet> surface_;  // every tile's surface shading (terrain_shading.h)
  osg::ref_ptr<osgUtil::IncrementalCompileOperation> compile_;
  std::vector<formats::TileKey> attached_;  // root_'s children, in order
  std::deque<formats::TileKey> to_compile_;  // admitted, not yet handed to the GL
  UpdateActivity last_update_;
};

}  // namespace fvss::terrain
