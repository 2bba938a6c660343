#include "pipeline/ingest/open_surface.h"

#include <gdal_priv.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <future>
#include <map>

#include "pipeline/ingest/gdal_session.h"
#include "pipeline/ingest/mosaic_surface.h"
#include "pipeline/ingest/region_plan.h"
#include "pipeline/ingest/sha256.h"
#include "pipeline/ingest/source_files.h"

namespace fvss::pipeline {
namespace {

// Spacings are compared in steps of 2^(1/40) (1.7%): SRTM tiles of one product at neighbouring
// latitudes differ by about 1% in metres and must count as equal, so the order given decides.
long long spacing_bucket(double spacing_m) { return std::lround(std::log2(spacing_m) * 40.0); }

Result<std::vector<SourceGeoref>> describe_all(const std::vector<std::string>& files, const std::string& source_crs) {
  std::vector<SourceGeoref> out;
  for (const std::string& f : files) {
    auto ds = open_raster(f);
    if (!ds) return ds.take_error();
    auto g = describe_source(**ds, f, source_crs);
    if (!g) return g.take_error();
    out.push_back(std::move(g.value()));
  }
  return out;
}

FrameBox intersect(const FrameBox& a, const FrameBox& b) {
  return {std::max(a.min_x, b.min_x), std::max(a.min_y, b.min_y), std::min(a.max_x, b.max_x), std::min(a.max_y, b.max_y)};
}

struct Prepared {
  std::vector<std::unique_ptr<SourceSampler>> samplers;
  // Each used source's checksum, worked out on a thread of its own while the next steps read
  // the sources (hashing a file is as long as scanning it once, and needs nothing else).
  std::map<std::string, std::shared_future<Result<std::string>>> checksums;
  FrameBox data;
  int empty_sources = 0;  // sources that reach the region with nothing but no-data there
};

Result<Prepared> prepare_sources(const std::vector<SourceGeoref>& georefs, const Region& region,
                                 const DetailOptions& detail, CrsTransforms& transforms) {
  Prepared p;
  for (std::size_t i = 0; i < georefs.size(); ++i) {
    auto plan = plan_source(georefs[i], region, static_cast<int>(i), detail, transforms);
    if (!plan) return plan.take_error();
    if (!plan->has_value()) continue;
    const std::string path = plan->value().georef.path;
    if (!p.checksums.count(path))
      p.checksums.emplace(path, std::async(std::launch::async, file_sha256, path).share());
    auto sampler = SourceSampler::open(std::move(plan->value()), region.frame_srs, transforms);
    if (!sampler) return sampler.take_error();
    const SourcePlan& sp = (*sampler)->plan();
    if (sp.stats.valid == 0) {
      ++p.empty_sources;
      continue;
    }
    auto foot = footprint_in_frame(sp, sp.inner, region.frame_srs, transforms);
    if (!foot) return foot.take_error();
    const FrameBox covered = intersect(*foot, region.box);
    if (covered.empty()) continue;
    p.data = p.data.empty() ? covered
                            : FrameBox{std::min(p.data.min_x, covered.min_x), std::min(p.data.min_y, covered.min_y),
                                       std::max(p.data.max_x, covered.max_x), std::max(p.data.max_y, covered.max_y)};
    p.samplers.push_back(std::move(sampler.value()));
  }
  if (p.samplers.empty()) {
    if (p.empty_sources > 0) return Error{"every sample of the sources is no-data inside the region"};
    return Error{"the region lies outside every source (check --bounds and the sources' coverage)"};
  }
  std::stable_sort(p.samplers.begin(), p.samplers.end(), [](const auto& a, const auto& b) {
    const long long ka = spacing_bucket(a->plan().pixel_size_m), kb = spacing_bucket(b->plan().pixel_size_m);
    return ka != kb ? ka < kb : a->plan().order < b->plan().order;
  });
  return p;
}

Result<SurfaceInfo> describe_surface(const Region& region, const Prepared& p) {
  SurfaceInfo info;
  info.frame = region.frame;
  info.data_min_x_m = p.data.min_x;
  info.data_min_y_m = p.data.min_y;
  info.data_max_x_m = p.data.max_x;
  info.data_max_y_m = p.data.max_y;
  info.native_spacing_m = p.samplers.front()->plan().pixel_size_m;
  info.min_height_m = INFINITY;
  info.max_height_m = -INFINITY;
  for (const auto& s : p.samplers) {
    const SourcePlan& sp = s->plan();
    info.native_spacing_m = std::min(info.native_spacing_m, sp.pixel_size_m);
    info.min_height_m = std::min(info.min_height_m, sp.stats.min_m);
    info.max_height_m = std::max(info.max_height_m, sp.stats.max_m);
    if (sp.detail.levels > 0) {
      info.synthetic_detail = true;
      const double cell = std::ldexp(sp.pixel_size_m, -sp.detail.levels);
      info.detail_spacing_m = info.detail_spacing_m > 0 ? std::min(info.detail_spacing_m, cell) : cell;
    }
    const Result<std::string>& sha = p.checksums.at(sp.georef.path).get();
    if (!sha) return Error{sha.error()};
    info.sources.push_back({sp.georef.path, *sha, sp.georef.driver});
  }
  info.posts_between_samples = region.posts_between_samples;
  if (region.sample_lattice_m > 0) {
    // The data box runs from the outermost pixel centres (its footprint runs to their corners):
    // the posts beyond would only repeat the edge.
    const double s = region.sample_lattice_m;
    info.sample_lattice_m = s;
    info.native_spacing_m = s;
    info.data_min_x_m = std::ceil((info.data_min_x_m + 0.25 * s) / s) * s;
    info.data_min_y_m = std::ceil((info.data_min_y_m + 0.25 * s) / s) * s;
    info.data_max_x_m = std::floor((info.data_max_x_m - 0.25 * s) / s) * s;
    info.data_max_y_m = std::floor((info.data_max_y_m - 0.25 * s) / s) * s;
    if (!(info.data_max_x_m > info.data_min_x_m && info.data_max_y_m > info.data_min_y_m))
      return Error{"the region holds fewer than 2 x 2 of the source's samples"};
  }
  return info;
}

}  // namespace

Result<RegionBounds> parse_bounds(const std::string& text, const std::string& crs) {
  RegionBounds b;
  b.crs = crs.empty() ? "EPSG:4326" : crs;
  char tail = 0;
  if (std::sscanf(text.c_str(), "%lf,%lf,%lf,%lf%c", &b.min_x, &b.min_y, &b.max_x, &b.max_y, &tail) != 4)
    return Error{"--bounds '" + text + "' must be four numbers W,S,E,N"};
  if (!(std::isfinite(b.min_x) && std::isfinite(b.min_y) && std::isfinite(b.max_x) && std::isfinite(b.max_y)) ||
      !(b.max_x > b.min_x && b.max_y > b.min_y))
    return Error{"--bounds '" + text + "' must have west < east and south < north"};
  if (b.crs == "EPSG:4326" && (b.min_y < -90 || b.max_y > 90 || b.min_x < -360 || b.max_x > 360))
    return Error{"--bounds '" + text + "' is not a longitude/latitude box"};
  return b;
}

Result<std::unique_ptr<ElevationSurface>> open_surface(const SurfaceOptions& options) {
  ensure_gdal_ready();
  if (options.detail.enabled && !(options.detail.spacing_m > 0 && std::isfinite(options.detail.spacing_m)))
    return Error{"the detail spacing must be a positive number of metres"};
  auto files = expand_inputs(options.inputs);
  if (!files) return files.take_error();
  auto georefs = describe_all(*files, options.source_crs);
  if (!georefs) return georefs.take_error();
  CrsTransforms transforms;
  auto region = choose_region(options, *georefs, transforms);
  if (!region) return region.take_error();
  auto prepared = prepare_sources(*georefs, *region, options.detail, transforms);
  if (!prepared) return prepared.take_error();
  auto info = describe_surface(*region, *prepared);
  if (!info) return info.take_error();
  return std::unique_ptr<ElevationSurface>(
      std::make_unique<MosaicSurface>(std::move(info.value()), std::move(prepared->samplers)));
}

}  // namespace fvss::pipeline
