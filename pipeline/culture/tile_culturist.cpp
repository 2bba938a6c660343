#include "pipeline/culture/tile_culturist.h"

#include <ogr_spatialref.h>

#include <cmath>
#include <memory>
#include <sstream>

#include "formats/culture_section.h"
#include "pipeline/ingest/gdal_session.h"
#include "pipeline/model/model_optimiser.h"

namespace fvss::pipeline {

Result<CityCentre> parse_city(const std::string& text, const formats::Frame& frame) {
  std::stringstream in(text);
  std::string name, lat_text, lon_text;
  std::getline(in, name, ',');
  std::getline(in, lat_text, ',');
  std::getline(in, lon_text, ',');
  char* end_lat = nullptr;
  char* end_lon = nullptr;
  const double lat = std::strtod(lat_text.c_str(), &end_lat), lon = std::strtod(lon_text.c_str(), &end_lon);
  if (name.empty() || lat_text.empty() || lon_text.empty() || *end_lat || *end_lon || !in.eof() ||
      std::abs(lat) > 90 || std::abs(lon) > 180)
    return Error{"--city '" + text + "' is not NAME,LATITUDE,LONGITUDE (degrees, e.g. Shenyang,41.8,123.4)"};
  ensure_gdal_ready();
  OGRSpatialReference wgs84, target;
  wgs84.importFromEPSG(4326);
  wgs84.SetAxisMappingStrategy(OAMS_TRADITIONAL_GIS_ORDER);
  if (target.importFromProj4(frame.proj_definition.c_str()) != OGRERR_NONE)
    return Error{"the database frame '" + frame.proj_definition + "' is not a valid PROJ definition"};
  std::unique_ptr<OGRCoordinateTransformation> to_frame(OGRCreateCoordinateTransformation(&wgs84, &target));
  double x = lon, y = lat;
  if (!to_frame || !to_frame->Transform(1, &x, &y)) return Error{"--city '" + text + "' cannot be placed in the frame"};
  return CityCentre{name, x, y};
}

Result<std::unique_ptr<TileCulturist>> TileCulturist::create(const CultureOptions& options, const formats::Frame& frame,
                                                             const FrameExtent& data) {
  std::unique_ptr<TileCulturist> culturist(new TileCulturist);
  culturist->rules_ = options.rules;
  if (!options.city.empty()) {
    auto city = parse_city(options.city, frame);
    if (!city) return city.take_error();
    culturist->rules_.city = *city;
  }
  if (!options.vector_path.empty()) {
    auto vector = read_vector_culture(options.vector_path, options.vector_crs, frame, data);
    if (!vector) return vector.take_error();
    culturist->vector_ = std::move(*vector);
  }
  return culturist;
}

std::optional<formats::TileCulture> TileCulturist::culture(const HeightGrid& heights, const TileFootprint& tile,
                                                           const GroundHeight& ground) const {
  if (!vector_ && heights.window.spacing_m > kMaxProceduralPostSpacing_m) return std::nullopt;
  const auto placed = vector_ ? vector_instances_in_tile(*vector_, tile, ground)
                              : place_procedural_culture(heights, tile, rules_, ground);
  return tile_culture(placed, tile, rules_);
}

std::optional<formats::TileSection> TileCulturist::culture_section(const HeightGrid& heights, const TileFootprint& tile,
                                                                   const GroundHeight& ground) const {
  auto made = culture(heights, tile, ground);
  if (!made) return std::nullopt;
  return formats::encode_culture_section(*made);
}

Result<std::vector<std::pair<std::string, formats::Model>>> shared_culture_models() {
  std::vector<std::pair<std::string, formats::Model>> models;
  OptimiseOptions options;
  options.lod.max_levels = 1;  // boxes and quads: nothing to simplify
  options.measure_steps = false;
  for (const CultureModelInfo& info : culture_model_catalogue()) {
    auto optimised = optimise_model(make_culture_model(info.id), options);
    if (!optimised) return optimised.take_error();
    models.emplace_back(info.path, std::move(optimised->model));
  }
  return models;
}

}  // namespace fvss::pipeline
