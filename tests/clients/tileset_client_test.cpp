// The 3D Tiles export (fvss-db export --format 3dtiles) as its clients see it:
//  - the Khronos glTF validator passes every tile with 0 errors and 0 warnings, and the tileset
//    keeps the rules of the 3D Tiles 1.1 schemas and text (tests/web/validate_export.mjs), which
//    refuse a broken export;
//  - every vertex, through the tileset's transforms and glTF's y-up convention, lands within
//    2 mm of where PROJ's own command-line tool (gdaltransform, outside our code) puts the
//    database's vertex in Earth-centred, Earth-fixed WGS-84 (EPSG:4978), its height above sea
//    level taken as above EGM96: float positions within a tile of at most 7.7 km half-size
//    round to about 0.5 mm;
//  - CesiumJS in headless Chromium loads the tileset with no console error, loads the finest
//    tiles when the camera is close and draws textured terrain (tests/web/cesium_view.mjs);
//  - the aircraft model exports as a valid .glb with its parts named.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include <array>
#include <cmath>
#include <cstring>
#include <fstream>
#include <functional>
#include <map>
#include <sstream>

#include "formats/database.h"
#include "formats/vertex_attributes.h"
#include "tests/clients/client_support.h"
#include "tests/support/shared_data.h"

namespace fvss {
namespace {

namespace fs = std::filesystem;
using Matrix = std::array<double, 16>;  // column-major, as 3D Tiles writes them

#define NEED_ST_HELENS(db)                                                                         \
  const auto db##_found = test::st_helens_database(                                                \
      std::string("clients_db_") + ::testing::UnitTest::GetInstance()->current_test_info()->name()); \
  if (!db##_found) GTEST_SKIP() << "../shared/data/dem/usgsdem/SainteHelens.dem is absent: these " \
                                   "tests export the St Helens database";                           \
  const fs::path db = *db##_found

test::ProcessResult web(const std::string& script, const std::vector<std::string>& args) {
  std::string why;
  auto r = test::run_web_script(script, args, &why);
  if (!r) {
    ADD_FAILURE() << why;
    return {};
  }
  return *r;
}

Matrix multiply(const Matrix& a, const Matrix& b) {
  Matrix r{};
  for (int c = 0; c < 4; ++c)
    for (int row = 0; row < 4; ++row)
      for (int k = 0; k < 4; ++k) r[c * 4 + row] += a[k * 4 + row] * b[c * 4 + k];
  return r;
}

std::array<double, 3> apply(const Matrix& m, const std::array<double, 3>& p) {
  return {m[0] * p[0] + m[4] * p[1] + m[8] * p[2] + m[12], m[1] * p[0] + m[5] * p[1] + m[9] * p[2] + m[13],
          m[2] * p[0] + m[6] * p[1] + m[10] * p[2] + m[14]};
}

// Each content URI with the product of the transforms down to its tile.
void world_transforms(const nlohmann::json& tile, const Matrix& parent, std::map<std::string, Matrix>& out) {
  Matrix own{1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1};
  if (tile.contains("transform"))
    for (int i = 0; i < 16; ++i) own[i] = tile["transform"][i].get<double>();
  const Matrix world = multiply(parent, own);
  out[tile["content"]["uri"].get<std::string>()] = world;
  for (const auto& child : tile.value("children", nlohmann::json::array())) world_transforms(child, world, out);
}

// The terrain's positions of a .glb (mesh 0, its first primitive), read by the glTF 2.0 layout.
std::vector<std::array<float, 3>> terrain_positions(const fs::path& glb) {
  std::ifstream in(glb, std::ios::binary);
  const std::vector<char> bytes{std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
  std::uint32_t json_length = 0;
  std::memcpy(&json_length, bytes.data() + 12, 4);
  const auto doc = nlohmann::json::parse(bytes.begin() + 20, bytes.begin() + 20 + json_length);
  const char* bin = bytes.data() + 20 + json_length + 8;
  const auto& accessor = doc["accessors"][doc["meshes"][0]["primitives"][0]["attributes"]["POSITION"].get<int>()];
  const auto& view = doc["bufferViews"][accessor["bufferView"].get<int>()];
  std::vector<std::array<float, 3>> positions(accessor["count"].get<std::size_t>());
  std::memcpy(positions.data(), bin + view["byteOffset"].get<std::size_t>() + accessor.value("byteOffset", 0),
              positions.size() * 12);
  return positions;
}

TEST(ThreeDTiles, StHelensPassesTheGltfValidatorAndTheTilesetRules) {
  NEED_ST_HELENS(db);
  const fs::path out = test::export_database(db, "3dtiles", "clients_3dtiles_valid");
  const auto r = web("validate_export.mjs", {"--tileset", out.string()});
  ASSERT_EQ(r.exit_code, 0) << r.out << r.err;
  const auto summary = nlohmann::json::parse(r.out);
  auto database = formats::Database::open(db);
  ASSERT_TRUE(database.ok());
  EXPECT_EQ(summary["tiles"].get<std::uint64_t>(), database->manifest().tile_count) << "every tile is in the tileset";
  EXPECT_EQ(summary["glb_files"].get<std::uint64_t>(), database->manifest().tile_count);
  EXPECT_EQ(summary["levels"].get<std::size_t>(), database->manifest().levels.size());
  EXPECT_EQ(summary["validator_errors"].get<int>(), 0);
  EXPECT_EQ(summary["validator_warnings"].get<int>(), 0);
}

TEST(ThreeDTiles, TheChecksRefuseABrokenExport) {
  NEED_ST_HELENS(db);
  const fs::path good = test::export_database(db, "3dtiles", "clients_3dtiles_broken");
  const auto tileset = nlohmann::json::parse(std::ifstream(good / "tileset.json"));
  struct Breakage {
    const char* what;
    std::function<void(nlohmann::json&, const fs::path&)> apply;
    const char* message;
  };
  const std::vector<Breakage> breakages{
      {"3D Tiles 1.0", [](nlohmann::json& t, const fs::path&) { t["asset"]["version"] = "1.0"; }, "asset.version"},
      {"a child moved out of its parent",
       [](nlohmann::json& t, const fs::path&) { t["root"]["children"][0]["transform"][14] = 5000.0; },
       "outside its parent's"},
      {"a child coarser than its parent",
       [](nlohmann::json& t, const fs::path&) { t["root"]["children"][0]["geometricError"] = 1e6; }, "above its parent's"},
      {"a truncated tile",
       [](nlohmann::json& t, const fs::path& dir) {
         const fs::path tile = dir / t["root"]["content"]["uri"].get<std::string>();
         fs::resize_file(tile, fs::file_size(tile) / 2);
       },
       "validator error"},
  };
  for (const auto& b : breakages) {
    const fs::path dir = test::scratch_dir(std::string("clients_3dtiles_broken_") + std::to_string(&b - breakages.data()));
    fs::copy(good, dir, fs::copy_options::recursive);
    nlohmann::json t = tileset;
    b.apply(t, dir);
    std::ofstream(dir / "tileset.json") << t.dump();
    const auto r = web("validate_export.mjs", {"--tileset", dir.string()});
    EXPECT_EQ(r.exit_code, 1) << b.what;
    EXPECT_NE(r.err.find(b.message), std::string::npos) << b.what << ": " << r.err;
  }
}

TEST(ThreeDTiles, EveryVertexIsWhereProjPutsItOnTheGlobe) {
  NEED_ST_HELENS(db);
  const fs::path out = test::export_database(db, "3dtiles", "clients_3dtiles_placement");
  auto database = formats::Database::open(db);
  ASSERT_TRUE(database.ok());
  std::map<std::string, Matrix> world;
  world_transforms(nlohmann::json::parse(std::ifstream(out / "tileset.json"))["root"], {1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1}, world);
  // Every 5th vertex of every tile: its frame position to PROJ, its exported one composed.
  const fs::path frame_points = test::scratch_dir("clients_3dtiles_placement_points") / "frame.txt";
  std::ofstream points(frame_points);
  points.precision(17);
  std::vector<std::array<double, 3>> exported;
  for (const auto& [uri, m] : world) {
    const std::string stem = fs::path(uri).stem().string();
    const auto a = stem.find('_'), b = stem.rfind('_');
    const formats::TileKey k{std::stoi(stem.substr(0, a)), static_cast<std::uint32_t>(std::stoul(stem.substr(a + 1, b - a - 1))),
                             static_cast<std::uint32_t>(std::stoul(stem.substr(b + 1)))};
    auto tile = database->read_tile(k);
    ASSERT_TRUE(tile.ok()) << uri;
    const auto positions = terrain_positions(out / uri);
    ASSERT_EQ(positions.size(), tile->mesh.vertices.size()) << uri;
    for (std::size_t i = 0; i < positions.size(); i += 5) {
      const auto local = formats::vertex_local_position_m(*tile, tile->mesh.vertices[i]);
      points << tile->origin_x_m + local[0] << ' ' << tile->origin_y_m + local[1] << ' ' << local[2] << '\n';
      // glTF y up to 3D Tiles z up: (x, y, z) -> (x, -z, y).
      const auto& p = positions[i];
      exported.push_back(apply(m, {p[0], -double{p[2]}, p[1]}));
    }
  }
  points.close();
  const std::string proj = database->manifest().frame.proj_definition;
  // PROJ's two steps: the frame to WGS-84 longitude and latitude (the 2-D operation the build
  // placed the frame with; heights pass through), then heights above EGM96 (WGS 84 + EGM96
  // height, EPSG:9707) to Earth-centred, Earth-fixed (EPSG:4978).
  const auto r = test::run_process("/bin/sh", {"-c", "gdaltransform -s_srs '" + proj + "' -t_srs EPSG:4326 < '" +
                                                          frame_points.string() +
                                                          "' | gdaltransform -s_srs EPSG:9707 -t_srs EPSG:4978"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  std::istringstream lines(r.out);
  double worst = 0;
  std::size_t n = 0;
  for (std::array<double, 3> ecef; lines >> ecef[0] >> ecef[1] >> ecef[2]; ++n) {
    ASSERT_LT(n, exported.size());
    worst = std::max(worst, std::hypot(ecef[0] - exported[n][0], ecef[1] - exported[n][1], ecef[2] - exported[n][2]));
  }
  EXPECT_EQ(n, exported.size()) << "PROJ placed every vertex";
  EXPECT_LT(worst, 0.002) << "metres between an exported vertex and PROJ's position of it";
  std::printf("placement: %zu vertices, worst %.2f mm from PROJ\n", n, worst * 1000);
}

TEST(ThreeDTiles, CesiumLoadsTheFinestTilesAndDrawsTexturedTerrain) {
  NEED_ST_HELENS(db);
  const fs::path out = test::export_database(db, "3dtiles", "clients_3dtiles_cesium");
  auto database = formats::Database::open(db);
  ASSERT_TRUE(database.ok());
  const int finest = static_cast<int>(database->manifest().levels.size()) - 1;
  const fs::path shot = test::scratch_dir("clients_3dtiles_cesium_shot") / "cesium.png";
  const auto r = web("cesium_view.mjs", {"--tileset", out.string(), "--finest-level", std::to_string(finest),
                                         "--screenshot", shot.string()});
  ASSERT_EQ(r.exit_code, 0) << r.out << r.err;
  const auto result = nlohmann::json::parse(r.out);
  EXPECT_TRUE(result["console_errors"].empty()) << result["console_errors"].dump();
  EXPECT_TRUE(result["offsite_requests"].empty()) << "nothing but localhost";
  EXPECT_GT(result["finest_tiles_loaded"].get<int>(), 0);
  EXPECT_GT(result["pixels"]["terrain_fraction"].get<double>(), 0.3);
  EXPECT_GT(result["pixels"]["mean_saturation"].get<double>(), 0.05) << "coloured by its texture, not grey";
  EXPECT_TRUE(fs::exists(shot));
  std::printf("cesium: first finest tile %.0f ms after the close view, %.0f ms after opening the page\n",
              result["first_finest_tile_after_close_view_ms"].get<double>(),
              result["first_finest_tile_after_open_ms"].get<double>());
}

TEST(ThreeDTiles, TheAircraftModelIsAValidGlbWithItsPartsNamed) {
  const fs::path dir = test::scratch_dir("clients_aircraft_glb");
  const fs::path model = dir / "kitty_hawk_500.fvm", glb = dir / "kitty_hawk_500.glb";
  auto r = test::run_process(FVSS_DB_EXE, {"model", "--parametric", "kitty_hawk_500", model.string()});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  r = test::run_process(FVSS_DB_EXE, {"export", model.string(), "--format", "glb", glb.string()});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  r = web("validate_export.mjs", {"--glb", glb.string()});
  ASSERT_EQ(r.exit_code, 0) << r.out << r.err;
  const auto names = nlohmann::json::parse(r.out)["node_names"]["kitty_hawk_500.glb"];
  for (const char* part : {"propeller", "elevator", "rudder", "aileron_left", "aileron_right", "wheel_nose"})
    EXPECT_NE(std::find(names.begin(), names.end(), part), names.end()) << part << " in " << names.dump();
}

TEST(ThreeDTiles, BadRequestsAreOneClearLine) {
  const fs::path dir = test::scratch_dir("clients_bad_exports");
  std::ofstream(dir / "not_a_model.fvm") << "junk";
  const std::vector<std::pair<std::vector<std::string>, std::string>> runs{
      {{"export", dir.string(), "--format", "gltf", (dir / "a").string()}, "--format 3dtiles"},
      {{"export", (dir / "not_a_model.fvm").string(), "--format", "glb", (dir / "m.glb").string()}, "not_a_model.fvm"},
      {{"export", (dir / "missing.fvm").string(), "--format", "glb", (dir / "m.glb").string()}, "cannot read model"},
      {{"export", (dir / "no_db").string(), "--format", "3dtiles", (dir / "b").string()}, "not a database"},
  };
  for (const auto& [args, message] : runs) {
    const auto r = test::run_process(FVSS_DB_EXE, args);
    EXPECT_NE(r.exit_code, 0) << args[1];
    EXPECT_EQ(test::count_lines(r.err), 1) << r.err;
    EXPECT_NE(r.err.find(message), std::string::npos) << r.err;
  }
  EXPECT_FALSE(fs::exists(dir / "m.glb"));
  EXPECT_FALSE(fs::exists(dir / "b" / "tileset.json"));
}

}  // namespace
}  // namespace fvss
