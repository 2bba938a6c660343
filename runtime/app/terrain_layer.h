// The terrain of the flight: the database opened for paging (runtime/paging) and drawn through
// OpenSceneGraph (runtime/terrain), with the configured budget and policy. Each frame the viewer
// hands it the camera and the aircraft's motion (for the predictive pager's path); it answers
// the flight model's ground height from the finest resident tile.
#pragma once

#include <osg/Group>
#include <osgUtil/IncrementalCompileOperation>

#include <filesystem>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "formats/manifest.h"
#include "formats/result.h"
#include "runtime/fdm/simulation.h"
#include "runtime/flight/app_config.h"
#include "runtime/paging/fault_injection.h"
#include "runtime/paging/view.h"

namespace fvss::terrain {
class TerrainScene;
}

namespace fvss::app {

struct TerrainStatus {
  std::size_t tiles_resident = 0, tiles_loading = 0, tiles_queued = 0, tiles_drawn = 0;
  // tiles_loading's two stages: read and decoded on a worker, and resident waiting for their GL
  // objects (compiled incrementally in the draw).
  std::size_t tiles_decoding = 0, tiles_compiling = 0;
  // The last update: loads taken in, and whether the drawn set changed (merged into the scene).
  std::size_t tiles_admitted = 0;
  bool merged = false;
  double pager_update_ms = 0;  // the last update's own wall time (selection, admissions, queue)
  std::uint64_t resident_bytes = 0;
  std::uint64_t tiles_failed = 0;
  bool view_complete = false;  // every tile the view needs is drawn at its required error
  bool idle = false;           // ... and nothing is queued or loading
};

class TerrainLayer {
 public:
  // `warn` receives one line per tile that cannot be loaded; `faults` are injected into the
  // reads (runtime/paging/fault_injection.h).
  static Result<std::unique_ptr<TerrainLayer>> open(const std::filesystem::path& database, const flight::PagingConfig& paging,
                                                    std::function<void(const std::string&)> warn,
                                                    const std::vector<paging::InjectedFault>& faults = {});
  ~TerrainLayer();

  const formats::Manifest& manifest() const { return manifest_; }
  osg::Group* node() const;
  void set_incremental_compile(osgUtil::IncrementalCompileOperation* compile);

  // From the update traversal. velocity_db in m/s (database axes); turn_rate positive left.
  void update(double time_s, const paging::ViewCamera& camera, const osg::Vec3d& velocity_db, double turn_rate);

  // Height above MSL at a database-frame point, from the finest resident tile.
  std::optional<double> height_at(double x_m, double y_m) const;
  // The same as the flight model asks for it (local north, east = database y, x); thread-safe.
  fdm::TerrainHeight flight_model_terrain() const;
  // The ground under a start on the ground, loaded before the first frame (Pager::load_ground_under).
  Status load_ground_under(double x_m, double y_m);
  TerrainStatus status() const;

 private:
  TerrainLayer(formats::Manifest manifest, std::unique_ptr<terrain::TerrainScene> scene, double horizon_s);

  formats::Manifest manifest_;
  std::unique_ptr<terrain::TerrainScene> scene_;
  double prediction_horizon_s_;
};

}  // namespace fvss::app
