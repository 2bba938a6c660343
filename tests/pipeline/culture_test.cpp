// Culture: procedural placement is deterministic, follows its slope, elevation and city rules,
// and never doubles an instance across a tile border; vector culture lands where its CRS says
// (footprints fitted as rectangles); a file in another CRS that does not say so, or without any
// CRS, is one clear error; the culture travels in the tile and decodes.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <map>
#include <set>

#include "formats/culture_section.h"
#include "formats/model_codec.h"
#include "formats/tile_codec.h"
#include "pipeline/culture/tile_culturist.h"
#include "tests/pipeline/visual_grids.h"
#include "tests/support/shared_data.h"

using namespace fvss;
using pipeline::TileFootprint;

namespace {

const formats::Frame kFrame{41.8, 123.4, "+proj=tmerc +lat_0=41.8 +lon_0=123.4 +k=1 +x_0=0 +y_0=0 +datum=WGS84 +units=m"};
const pipeline::FrameExtent kExtent{-40000, -40000, 40000, 40000};

std::unique_ptr<pipeline::TileCulturist> culturist(const pipeline::CultureOptions& options) {
  auto made = pipeline::TileCulturist::create(options, kFrame, kExtent);
  EXPECT_TRUE(made.ok()) << made.error();
  return made.ok() ? std::move(*made) : nullptr;
}

pipeline::CultureOptions city_options() {
  pipeline::CultureOptions options;
  options.city = "Shenyang,41.8,123.4";
  return options;
}

struct Placed {
  pipeline::HeightGrid grid;
  std::vector<pipeline::PlacedInstance> instances;
};

Placed place(const TileFootprint& tile, const pipeline::CultureRules& rules,
             const std::function<double(double, double)>& height) {
  Placed p{test::sample_tile_grid(tile, 257, height), {}};
  p.instances = pipeline::place_procedural_culture(p.grid, tile, rules, [&](double x, double y) {
    return pipeline::grid_height(p.grid, x, y);
  });
  return p;
}

std::size_t count(const std::vector<pipeline::PlacedInstance>& all, formats::CultureKind kind) {
  std::size_t n = 0;
  for (const auto& i : all) n += pipeline::culture_model_info(i.model).kind == kind;
  return n;
}

}  // namespace

TEST(ProceduralCulture, IsDeterministicAndDenserInTheCity) {
  const auto made = culturist(city_options());
  ASSERT_TRUE(made);
  const auto flat = [](double, double) { return 45.0; };
  const TileFootprint centre{-3840, -3840, 7680}, far{40000, 40000, 7680};
  const Placed a = place(centre, made->rules(), flat), b = place(centre, made->rules(), flat);
  ASSERT_EQ(a.instances.size(), b.instances.size());
  for (std::size_t i = 0; i < a.instances.size(); ++i) {
    EXPECT_EQ(a.instances[i].x_m, b.instances[i].x_m);
    EXPECT_EQ(a.instances[i].model, b.instances[i].model);
  }
  const std::size_t city = count(a.instances, formats::CultureKind::kBuilding);
  const std::size_t country = count(place(far, made->rules(), flat).instances, formats::CultureKind::kBuilding);
  // The city's Gaussian (500 per km2 at the centre, radius 7 km) over a 7.7 km tile at the
  // centre gives about 0.4 x 59 km2 x 500 ~ 12,000; 40 km out it is villages only.
  EXPECT_GT(city, 5000u);
  EXPECT_LT(country * 10, city);
  bool towers = false;
  for (const auto& i : a.instances) towers = towers || i.model == pipeline::CultureModelId::kTower;
  EXPECT_TRUE(towers) << "the core has towers";
  EXPECT_GT(count(a.instances, formats::CultureKind::kTree), 100u);
}

// A tree never stands on a building's ground: none within 20 m of a building in both axes, over
// the city-centre tile (which spans negative and positive lattice cells on both axes).
TEST(ProceduralCulture, NoTreeStandsWhereABuildingDoes) {
  const auto made = culturist(city_options());
  ASSERT_TRUE(made);
  const Placed p = place({-3840, -3840, 7680}, made->rules(), [](double, double) { return 45.0; });
  std::map<std::pair<long long, long long>, std::vector<std::pair<double, double>>> buildings;  // by 30 m cell
  const auto cell = [](double v) { return static_cast<long long>(std::floor(v / 30.0)); };
  for (const auto& i : p.instances)
    if (pipeline::culture_model_info(i.model).kind == formats::CultureKind::kBuilding)
      buildings[{cell(i.x_m), cell(i.y_m)}].push_back({i.x_m, i.y_m});
  std::size_t trees = 0;
  for (const auto& i : p.instances) {
    if (pipeline::culture_model_info(i.model).kind != formats::CultureKind::kTree) continue;
    ++trees;
    for (long long dj = -1; dj <= 1; ++dj)
      for (long long di = -1; di <= 1; ++di) {
        const auto it = buildings.find({cell(i.x_m) + di, cell(i.y_m) + dj});
        if (it == buildings.end()) continue;
        for (const auto& [bx, by] : it->second)
          ASSERT_FALSE(std::abs(bx - i.x_m) < 20 && std::abs(by - i.y_m) < 20)
              << "a tree at (" << i.x_m << ", " << i.y_m << ") in the building at (" << bx << ", " << by << ")";
      }
  }
  EXPECT_GT(trees, 100u);
}

TEST(ProceduralCulture, FollowsSlopeElevationAndSeaRules) {
  pipeline::CultureRules rules;
  rules.city = pipeline::CityCentre{"c", 0, 0};
  const TileFootprint tile{-3840, -3840, 7680};
  // West: sea. Middle: a 30 degree slope. East: a plateau above the tree line.
  const auto height = [](double x, double) {
    if (x < -1500) return -5.0;
    if (x < 1500) return 200 + 0.577 * (x + 1500);
    return 3200.0;
  };
  const Placed p = place(tile, rules, height);
  for (const auto& i : p.instances) {
    const bool building = pipeline::culture_model_info(i.model).kind == formats::CultureKind::kBuilding;
    EXPECT_GT(pipeline::grid_height(p.grid, i.x_m, i.y_m), 0.5) << "nothing in the sea";
    if (building) {
      EXPECT_LE(pipeline::slope_deg(p.grid, i.x_m, i.y_m), rules.max_building_slope_deg);
      EXPECT_FALSE(i.x_m > -1400 && i.x_m < 1400) << "no building on the 30 degree slope";
    } else {
      EXPECT_LE(pipeline::grid_height(p.grid, i.x_m, i.y_m), rules.tree_line_m) << "no tree above the tree line";
    }
    EXPECT_NEAR(i.z_m, pipeline::grid_height(p.grid, i.x_m, i.y_m), building ? 25.0 : 1e-6) << "stands on the ground";
  }
  EXPECT_GT(count(p.instances, formats::CultureKind::kTree), 0u) << "trees grow on the slope";
}

TEST(ProceduralCulture, NeighbouringTilesNeverShareAnInstance) {
  pipeline::CultureRules rules;
  rules.city = pipeline::CityCentre{"c", 3840, 0};
  const auto flat = [](double, double) { return 20.0; };
  const TileFootprint west{0, 0, 7680}, east{7680, 0, 7680};
  const Placed a = place(west, rules, flat), b = place(east, rules, flat);
  std::set<std::pair<double, double>> seen;
  for (const auto& i : a.instances) {
    EXPECT_LT(i.x_m, 7680);
    seen.insert({i.x_m, i.y_m});
  }
  for (const auto& i : b.instances) {
    EXPECT_GE(i.x_m, 7680);
    EXPECT_FALSE(seen.count({i.x_m, i.y_m}));
  }
}

TEST(CultureSection, TravelsInTheTileAndDecodes) {
  const auto made = culturist(city_options());
  ASSERT_TRUE(made);
  const TileFootprint footprint{-3840, -3840, 7680};
  const auto grid = test::sample_tile_grid(footprint, 257, [](double, double) { return 45.0; });
  const auto section = made->culture_section(grid, footprint, [](double, double) { return 45.0; });
  ASSERT_TRUE(section.has_value());
  formats::Tile tile;
  tile.key = {1, 0, 0};
  tile.origin_x_m = footprint.origin_x_m;
  tile.origin_y_m = footprint.origin_y_m;
  tile.sample_spacing_m = 30;
  tile.posts_per_side = 257;
  tile.mesh.height_step_m = 0.1;
  tile.mesh.vertices = {{0, 0, 0, {0, 0}}, {256, 0, 0, {0, 0}}, {0, 256, 0, {0, 0}}};
  tile.mesh.surface_vertex_count = 3;
  tile.mesh.indices = {0, 1, 2};
  tile.mesh.surface_index_count = 3;
  tile.extra_sections.push_back(*section);
  const auto decoded_tile = formats::decode_tile(formats::encode_tile(tile));
  ASSERT_TRUE(decoded_tile.ok()) << decoded_tile.error();
  const auto* found = formats::find_section(*decoded_tile, formats::kSectionCulture);
  ASSERT_NE(found, nullptr);
  const auto culture = formats::decode_culture_section(found->bytes);
  ASSERT_TRUE(culture.ok()) << culture.error();
  EXPECT_GT(culture->instances.size(), 5000u);
  for (const auto& model : culture->models) EXPECT_EQ(model.path.rfind("models/", 0), 0u) << model.path;
  for (const auto& i : culture->instances) {
    EXPECT_GE(i.position_m[0], 0);
    EXPECT_LT(i.position_m[0], 7680) << "tile-local";
  }
  EXPECT_LT(found->bytes.size(), culture->instances.size() * 30) << "compressed below its raw 30 bytes an instance";
}

TEST(CultureSection, CoarsePostsGetNoProceduralCulture) {
  // An ETOPO5-like finest tile (9 km posts, 2300 km wide): placing 30 m cells over it would take
  // hours for culture nobody sees at that resolution; the culturist places none, at once.
  const auto made = culturist(city_options());
  ASSERT_TRUE(made);
  const TileFootprint footprint{-1152000, -1152000, 2304000};
  const auto grid = test::sample_tile_grid(footprint, 257, [](double, double) { return 45.0; });
  ASSERT_GT(grid.window.spacing_m, pipeline::kMaxProceduralPostSpacing_m);
  EXPECT_FALSE(made->culture_section(grid, footprint, [](double, double) { return 45.0; }).has_value());
}

TEST(CultureModels, EveryCatalogueModelIsAValidSharedFile) {
  auto models = pipeline::shared_culture_models();
  ASSERT_TRUE(models.ok()) << models.error();
  ASSERT_EQ(models->size(), pipeline::culture_model_catalogue().size());
  for (const auto& [path, model] : *models) {
    EXPECT_TRUE(formats::check_model(model).ok()) << path;
    EXPECT_EQ(path.rfind("models/", 0), 0u);
  }
}

namespace {

void write_text(const std::filesystem::path& path, const std::string& text) { std::ofstream(path) << text; }

}  // namespace

TEST(VectorCulture, PointsAndFootprintsLandWhereTheirCrsSays) {
  const auto dir = test::scratch_dir("vector_culture");
  const auto path = dir / "culture.geojson";
  // A 40 m x 20 m footprint at the frame's origin, its long side turned 30 degrees from east
  // (in lon/lat on WGS 84 at 41.8 N: a degree of latitude is 111,069 m, of longitude 83,112 m,
  // from the ellipsoid's series 111132.95 - 559.82 cos 2p + 1.18 cos 4p and
  // 111412.84 cos p - 93.5 cos 3p + 0.12 cos 5p); a tree 500 m north; a 45 m tower point.
  const double mlat = 1 / 111069.4, mlon = 1 / 83112.0;
  std::string ring;
  const double c = std::cos(M_PI / 6), s = std::sin(M_PI / 6);
  for (auto [u, v] : {std::pair{-20.0, -10.0}, {20.0, -10.0}, {20.0, 10.0}, {-20.0, 10.0}, {-20.0, -10.0}}) {
    const double x = c * u - s * v, y = s * u + c * v;
    ring += (ring.empty() ? "" : ",") + std::string("[") + std::to_string(123.4 + x * mlon) + "," +
            std::to_string(41.8 + y * mlat) + "]";
  }
  write_text(path, R"({"type": "FeatureCollection", "features": [
    {"type": "Feature", "properties": {"height": 9}, "geometry": {"type": "Polygon", "coordinates": [[)" + ring + R"(]]}},
    {"type": "Feature", "properties": {"kind": "tree"}, "geometry": {"type": "Point", "coordinates": [123.4, )" +
                       std::to_string(41.8 + 500 * mlat) + R"(]}},
    {"type": "Feature", "properties": {"kind": "building", "height": 45}, "geometry": {"type": "Point", "coordinates": [)" +
                       std::to_string(123.4 + 300 * mlon) + R"(, 41.8]}}]})");
  pipeline::CultureOptions options;
  options.vector_path = path.string();
  const auto made = culturist(options);
  ASSERT_TRUE(made);
  EXPECT_EQ(made->vector_features(), 3u);
  const TileFootprint tile{-3840, -3840, 7680};
  const auto grid = test::sample_tile_grid(tile, 257, [](double, double) { return 10.0; });
  const auto culture = made->culture(grid, tile, [](double x, double) { return 10.0 + 0.01 * x; });
  ASSERT_TRUE(culture.has_value());
  ASSERT_EQ(culture->instances.size(), 3u);
  for (const auto& i : culture->instances) {
    const auto& ref = culture->models[i.model];
    const double x = i.position_m[0] + tile.origin_x_m, y = i.position_m[1] + tile.origin_y_m;
    if (ref.kind == formats::CultureKind::kTree) {
      EXPECT_NEAR(x, 0, 1.0);
      EXPECT_NEAR(y, 500, 1.0);  // 1 m: the series above are good to centimetres, the frame's scale is 1
    } else if (ref.path == "models/tower.fvm") {
      EXPECT_NEAR(x, 300, 1.5);
      EXPECT_NEAR(i.scale[2] * 72, 45, 0.01) << "the tower model is 72 m: scaled to 45";
    } else {
      EXPECT_NEAR(x, 0, 0.5);
      EXPECT_NEAR(y, 0, 0.5);
      EXPECT_NEAR(std::remainder(i.heading_rad - M_PI / 6, M_PI), 0, 0.01) << "long side along 30 degrees";
      const auto& house = pipeline::culture_model_info(pipeline::CultureModelId::kWarehouse);
      EXPECT_EQ(ref.path, house.path) << "a 40 m long, 9 m high footprint is a warehouse";
      EXPECT_NEAR(i.scale[0] * house.length_m, 40, 0.5);
      EXPECT_NEAR(i.scale[1] * house.width_m, 20, 0.5);
      // Lowest corner: the ground rises 1 cm per metre east, the footprint spans 2 x 21.3 m in x.
      EXPECT_NEAR(i.position_m[2], 10.0 - 0.01 * (20 * c + 10 * s), 0.02);
    }
  }
}

TEST(VectorCulture, AFileInAnotherCrsThatDoesNotSaySoIsAnError) {
  const auto dir = test::scratch_dir("vector_culture_crs");
  // GeoJSON is WGS 84 unless it says otherwise: projected metres in it are a mistake.
  const auto projected = dir / "utm.geojson";
  write_text(projected, R"({"type": "FeatureCollection", "features": [
    {"type": "Feature", "properties": {}, "geometry": {"type": "Point", "coordinates": [533000, 4627000]}}]})");
  pipeline::CultureOptions options;
  options.vector_path = projected.string();
  auto made = pipeline::TileCulturist::create(options, kFrame, kExtent);
  ASSERT_FALSE(made.ok());
  EXPECT_NE(made.error().find("another CRS that it does not declare"), std::string::npos) << made.error();
  // Given its CRS, the same file is fine: UTM 51N (533000, 4627000) is 41.797 N, 123.397 E.
  options.vector_crs = "EPSG:32651";
  made = pipeline::TileCulturist::create(options, kFrame, kExtent);
  ASSERT_TRUE(made.ok()) << made.error();
  EXPECT_EQ((*made)->vector_features(), 1u);
}

TEST(VectorCulture, BadFilesAreOneClearError) {
  const auto dir = test::scratch_dir("vector_culture_bad");
  const auto far = dir / "far.geojson";
  write_text(far, R"({"type": "FeatureCollection", "features": [
    {"type": "Feature", "properties": {}, "geometry": {"type": "Point", "coordinates": [10, 50]}}]})");
  const auto garbage = dir / "garbage.geojson";
  write_text(garbage, "not json at all");
  // A CSV with WKT geometry and no CRS: OGR reads it, it declares nothing.
  const auto csv = dir / "points.csv";
  write_text(csv, "WKT,kind\n\"POINT (123.4 41.8)\",tree\n");
  const struct {
    std::filesystem::path path;
    const char* expect;
  } cases[] = {{far, "no point or polygon inside the database"},
               {garbage, "is not a vector file"},
               {csv, "declares no CRS"},
               {dir / "absent.shp", "is not a vector file"}};
  for (const auto& c : cases) {
    pipeline::CultureOptions options;
    options.vector_path = c.path.string();
    auto made = pipeline::TileCulturist::create(options, kFrame, kExtent);
    ASSERT_FALSE(made.ok()) << c.path;
    EXPECT_NE(made.error().find(c.expect), std::string::npos) << made.error();
    EXPECT_EQ(made.error().find('\n'), std::string::npos);
  }
  pipeline::CultureOptions bad_city;
  bad_city.city = "Shenyang,north,123.4";
  auto city = pipeline::TileCulturist::create(bad_city, kFrame, kExtent);
  ASSERT_FALSE(city.ok());
  EXPECT_NE(city.error().find("NAME,LATITUDE,LONGITUDE"), std::string::npos) << city.error();
}
