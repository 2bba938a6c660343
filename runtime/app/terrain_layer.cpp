#include "runtime/app/terrain_layer.h"

#include <algorithm>
#include <vector>

#include "runtime/paging/prediction.h"
#include "runtime/terrain/terrain_scene.h"

namespace fvss::app {

Result<std::unique_ptr<TerrainLayer>> TerrainLayer::open(const std::filesystem::path& database,
                                                         const flight::PagingConfig& paging,
                                                         std::function<void(const std::string&)> warn,
                                                         const std::vector<paging::InjectedFault>& faults) {
  paging::PagerOptions options;
  options.policy = paging.policy == flight::PagingPolicy::kReactive ? paging::PagerPolicy::kReactive
                                                            : paging::PagerPolicy::kPredictive;
  options.budget_bytes = paging.budget_bytes;
  options.selection.max_pixel_error = paging.max_pixel_error;
  options.selection.max_texel_pixels = paging.max_texel_pixels;
  options.workers = paging.workers;
  options.warn = std::move(warn);
  auto scene = terrain::TerrainScene::open(database, std::move(options), faults);
  if (!scene) return scene.take_error();
  formats::Manifest manifest = (*scene)->manifest();
  return std::unique_ptr<TerrainLayer>(new TerrainLayer(std::move(manifest), std::move(*scene), paging.prediction_horizon_s));
}

TerrainLayer::TerrainLayer(formats::Manifest manifest, std::unique_ptr<terrain::TerrainScene> scene, double horizon_s)
    : manifest_(std::move(manifest)), scene_(std::move(scene)), prediction_horizon_s_(horizon_s) {}

TerrainLayer::~TerrainLayer() = default;

osg::Group* TerrainLayer::node() const { return scene_->root(); }

void TerrainLayer::set_incremental_compile(osgUtil::IncrementalCompileOperation* compile) {
  scene_->set_incremental_compile(compile);
}

void TerrainLayer::update(double time_s, const paging::ViewCamera& camera, const osg::Vec3d& v, double turn_rate) {
  // One predicted camera every 2 s of the horizon, at most 10.
  const int samples = std::clamp(static_cast<int>(prediction_horizon_s_ / 2), 0, 10);
  std::vector<paging::ViewCamera> predicted;
  if (samples > 0)
    predicted = paging::predict_cameras(camera, paging::Vec3{v.x(), v.y(), v.z()}, turn_rate, prediction_horizon_s_, samples);
  paging::PagingFrame frame;
  frame.time_s = time_s;
  frame.camera = camera;
  frame.predicted = predicted;
  scene_->update(frame);
}

std::optional<double> TerrainLayer::height_at(double x, double y) const {
  const auto h = scene_->heights()->height_at(x, y);
  if (!h) return std::nullopt;
  return h->ground.height_m;
}

fdm::TerrainHeight TerrainLayer::flight_model_terrain() const {
  // The query object is shared and thread-safe; the function keeps it alive on its own.
  std::shared_ptr<const paging::TerrainHeightQuery> heights = scene_->heights();
  return [heights](double north, double east) -> std::optional<double> {
    const auto h = heights->height_at(east, north);
    if (!h) return std::nullopt;
    return h->ground.height_m;
  };
}

Status TerrainLayer::load_ground_under(double x_m, double y_m) { return scene_->pager().load_ground_under(x_m, y_m); }

TerrainStatus TerrainLayer::status() const {
  const paging::PagerStats& s = scene_->stats();
  TerrainStatus t;
  t.tiles_resident = s.tiles_resident;
  t.tiles_loading = s.in_flight + s.tiles_compiling;
  t.tiles_decoding = s.in_flight;
  t.tiles_compiling = s.tiles_compiling;
  t.tiles_admitted = scene_->last_update().admitted;
  t.merged = scene_->last_update().merged;
  t.pager_update_ms = s.update_time_s * 1000;
  for (std::size_t q : s.queued) t.tiles_queued += q;
  t.tiles_drawn = s.tiles_drawn;
  t.resident_bytes = s.resident_bytes();
  t.tiles_failed = s.requests_failed;
  t.view_complete = scene_->pager().view_complete();
  t.idle = scene_->pager().idle();
  return t;
}

}  // namespace fvss::app
