#include "pipeline/visual/tile_visuals.h"

#include <filesystem>
#include <optional>
#include <sstream>
#include <system_error>

#include "formats/culture_section.h"
#include "formats/height_query.h"
#include "pipeline/culture/culture_placement.h"
#include "pipeline/model/kitty_hawk.h"
#include "pipeline/model/model_file.h"
#include "pipeline/model/model_optimiser.h"
#include "pipeline/visual/feature_paint.h"

namespace fvss::pipeline {

namespace {

// The runways whose first end lies in this finest tile (on its square, west and south edges
// included), as culture instances.
void add_runway_decals(const formats::Tile& tile, const TileVisuals& visuals, std::optional<formats::TileCulture>& culture) {
  if (!visuals.runway_decals) return;
  const double size = tile.size_m();
  for (const RunwayDecal& d : *visuals.runway_decals) {
    const double x = d.origin.x_m - tile.origin_x_m, y = d.origin.y_m - tile.origin_y_m;
    if (x < 0 || y < 0 || x >= size || y >= size) continue;
    if (!culture) culture.emplace();
    culture->models.push_back(decal_reference(d));
    culture->instances.push_back(decal_instance(d, tile.origin_x_m, tile.origin_y_m,
                                                static_cast<std::uint16_t>(culture->models.size() - 1)));
  }
}

}  // namespace

Status add_tile_visuals(formats::Tile& tile, const HeightGrid& posts, int finest_level, const TileVisuals& visuals) {
  const TileFootprint footprint{tile.origin_x_m, tile.origin_y_m, tile.size_m()};
  if (visuals.texturer) {
    auto image = visuals.texturer->colours(posts, footprint);
    if (!image) return image.take_error();
    if (visuals.features) paint_features(image->image, footprint, *visuals.features);
    tile.extra_sections.push_back(formats::encode_texture_section(visuals.texturer->compress(std::move(*image), footprint)));
  }
  if (visuals.runway_decals && !visuals.culturist && tile.key.level == finest_level) {
    std::optional<formats::TileCulture> culture;
    add_runway_decals(tile, visuals, culture);
    if (culture) tile.extra_sections.push_back(formats::encode_culture_section(*culture));
  }
  if (visuals.culturist && tile.key.level == finest_level) {
    const formats::TileHeightField ground(tile);
    const auto height = [&](double x_m, double y_m) {
      // On the drawn mesh; at the tile's very edge (or a hole) the posts' surface, which the
      // mesh is within its budget of.
      return ground.height_at(x_m, y_m).value_or(grid_height(posts, x_m, y_m));
    };
    auto culture = visuals.culturist->culture(posts, footprint, height);
    if (culture && visuals.features)
      std::erase_if(culture->instances, [&](const formats::CultureInstance& i) {
        const formats::FramePoint p{tile.origin_x_m + i.position_m[0], tile.origin_y_m + i.position_m[1]};
        return visuals.features->reaches(p, visuals.features->features_meeting({p.x_m, p.y_m, p.x_m, p.y_m}));
      });
    add_runway_decals(tile, visuals, culture);
    if (culture && !culture->instances.empty()) tile.extra_sections.push_back(formats::encode_culture_section(*culture));
  }
  return Ok{};
}

Status write_shared_models(const std::string& database_dir, const TileVisuals& visuals) {
  std::error_code ec;
  const std::filesystem::path models = std::filesystem::path(database_dir) / "models";
  std::filesystem::create_directories(models, ec);
  if (ec) return Error{"cannot create " + models.string() + ": " + ec.message()};
  if (visuals.culturist) {
    auto shared = shared_culture_models();
    if (!shared) return shared.take_error();
    for (const auto& [path, model] : *shared)
      if (Status s = write_model_file((std::filesystem::path(database_dir) / path).string(), model); !s) return s;
  }
  const std::string aircraft_path = (std::filesystem::path(database_dir) / kDefaultAircraftModel).string();
  if (!visuals.default_aircraft_fvm.empty()) return write_model_bytes(aircraft_path, visuals.default_aircraft_fvm);
  OptimiseOptions options;
  options.measure_steps = false;  // no report is printed; the model is the same
  auto aircraft = optimise_model(make_kitty_hawk(), options);
  if (!aircraft) return aircraft.take_error();
  return write_model_file(aircraft_path, aircraft->model);
}

Status write_runway_decal(const std::string& database_dir, const RunwayDecal& decal) {
  std::error_code ec;
  std::filesystem::create_directories(std::filesystem::path(database_dir) / "models", ec);
  if (ec) return Error{"cannot create " + database_dir + "/models: " + ec.message()};
  return write_model_file((std::filesystem::path(database_dir) / decal.path).string(), decal_model(decal));
}

std::string describe_visuals(const TileVisuals& visuals, const std::string& imagery, const CultureOptions& culture) {
  std::ostringstream s;
  s << "texture=" << (visuals.texturer ? std::to_string(visuals.texturer->options().texels_per_side) : "off");
  if (visuals.texturer) s << " imagery=" << (imagery.empty() ? "none" : imagery);
  s << " culture=" << (!visuals.culturist ? "off" : culture.vector_path.empty() ? "procedural" : culture.vector_path);
  if (visuals.culturist && !culture.vector_crs.empty()) s << " culture_crs=" << culture.vector_crs;
  if (visuals.culturist && !culture.city.empty()) s << " city=" << culture.city;
  return s.str();
}

}  // namespace fvss::pipeline
