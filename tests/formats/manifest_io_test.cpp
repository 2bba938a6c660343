// manifest.json is what makes a directory a database: the pipeline writes it last and the
// runtime reads it first, so it must round-trip exactly and reject a bad file with an error
// that names the field a user has to fix.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "formats/manifest_io.h"
#include "tests/formats/manifest_fixtures.h"

using namespace fvss::formats;
using fvss::test::sample_manifest;

namespace {

std::string error_of(const std::string& text) {
  const auto parsed = parse_manifest_json(text);
  return parsed.ok() ? "(parsed)" : parsed.error();
}

// The sample manifest's JSON with one edit applied through nlohmann's JSON pointer.
std::string edited(const std::string& pointer, const nlohmann::json& value) {
  nlohmann::json json = nlohmann::json::parse(write_manifest_json(sample_manifest()));
  json[nlohmann::json::json_pointer(pointer)] = value;
  return json.dump();
}

std::string without(const std::string& pointer) {
  nlohmann::json json = nlohmann::json::parse(write_manifest_json(sample_manifest()));
  const nlohmann::json::json_pointer p(pointer);
  json[p.parent_pointer()].erase(p.back());
  return json.dump();
}

bool same(const Manifest& a, const Manifest& b) {
  return write_manifest_json(a) == write_manifest_json(b);
}

}  // namespace

TEST(ManifestIo, RoundTripsExactly) {
  const Manifest manifest = sample_manifest();
  const std::string text = write_manifest_json(manifest);
  const auto parsed = parse_manifest_json(text);
  ASSERT_TRUE(parsed.ok()) << parsed.error();
  EXPECT_EQ(parsed->frame.origin_latitude_deg, manifest.frame.origin_latitude_deg);
  EXPECT_EQ(parsed->root_origin_x_m, manifest.root_origin_x_m);  // shortest round-trip doubles
  EXPECT_EQ(parsed->levels.size(), manifest.levels.size());
  EXPECT_EQ(parsed->levels[2].tile_count, manifest.levels[2].tile_count);
  EXPECT_EQ(parsed->sources[0].sha256, manifest.sources[0].sha256);
  EXPECT_EQ(parsed->finest_tile_runs, manifest.finest_tile_runs);
  EXPECT_EQ(parsed->name, manifest.name);
  EXPECT_TRUE(same(*parsed, manifest));
  EXPECT_EQ(write_manifest_json(*parsed), text);
}

TEST(ManifestIo, WritingIsDeterministicAndPretty) {
  const std::string text = write_manifest_json(sample_manifest());
  EXPECT_EQ(write_manifest_json(sample_manifest()), text);
  EXPECT_EQ(text.back(), '\n');
  EXPECT_EQ(text.rfind("{\n  \"format_version\": 2,\n  \"name\": ", 0), 0u) << text.substr(0, 80);
  // The struct's order, not alphabetical: a reader sees the frame right after the name.
  EXPECT_LT(text.find("\"frame\""), text.find("\"root_origin_x_m\""));
  EXPECT_LT(text.find("\"levels\""), text.find("\"created_by\""));
  for (const char c : text) EXPECT_LT(static_cast<unsigned char>(c), 0x80) << "non-ASCII is escaped";
}

TEST(ManifestIo, LargeCountsAndExtremeDoublesSurvive) {
  Manifest manifest = sample_manifest();
  manifest.tile_count = UINT64_MAX;
  manifest.root_origin_x_m = -1234567.8901234567;
  manifest.data_min_y_m = 5e-324;  // the smallest subnormal
  const auto parsed = parse_manifest_json(write_manifest_json(manifest));
  ASSERT_TRUE(parsed.ok()) << parsed.error();
  EXPECT_EQ(parsed->tile_count, UINT64_MAX);
  EXPECT_EQ(parsed->root_origin_x_m, manifest.root_origin_x_m);
  EXPECT_EQ(parsed->data_min_y_m, manifest.data_min_y_m);
}

TEST(ManifestIo, UnknownFieldsAreIgnored) {
  const auto parsed = parse_manifest_json(edited("/added_by_a_later_build", {{"x", 1}}));
  ASSERT_TRUE(parsed.ok()) << parsed.error();
}

TEST(ManifestIo, MissingFieldsAreNamed) {
  for (const char* pointer : {"/name", "/frame/origin_latitude_deg", "/frame", "/levels", "/levels/1/bytes",
                              "/sources/0/sha256", "/root_tile", "/created_by", "/synthetic_detail",
                              "/finest_tile_runs"}) {
    std::string name = std::string(pointer + 1);
    for (auto& c : name) c = c == '/' ? '.' : c;
    // "levels/1/bytes" is reported as "levels[1].bytes".
    if (name.rfind("levels.1", 0) == 0) name = "levels[1]" + name.substr(8);
    if (name.rfind("sources.0", 0) == 0) name = "sources[0]" + name.substr(9);
    EXPECT_EQ(error_of(without(pointer)), "manifest field " + name + " is missing") << pointer;
  }
}

TEST(ManifestIo, MistypedFieldsAreNamed) {
  EXPECT_EQ(error_of(edited("/name", 3)), "manifest field name is not a string");
  EXPECT_EQ(error_of(edited("/root_size_m", "10")), "manifest field root_size_m is not a number");
  EXPECT_EQ(error_of(edited("/levels/0/tile_count", 1.5)), "manifest field levels[0].tile_count is not an unsigned integer");
  EXPECT_EQ(error_of(edited("/levels/0/tile_count", -1)), "manifest field levels[0].tile_count is not an unsigned integer");
  EXPECT_EQ(error_of(edited("/posts_per_side", 70000)), "manifest field posts_per_side is out of range");
  EXPECT_EQ(error_of(edited("/synthetic_detail", 1)), "manifest field synthetic_detail is not true or false");
  EXPECT_EQ(error_of(edited("/frame", nullptr)), "manifest field frame is not an object");
  EXPECT_EQ(error_of(edited("/levels/1", 5)), "manifest field levels[1] is not an object");
  EXPECT_EQ(error_of(edited("/format_version", 1.0)), "manifest field format_version is not an integer");
}

TEST(ManifestIo, BadValuesAreNamed) {
  EXPECT_EQ(error_of(edited("/format_version", 3)), "unsupported manifest format version 3 (this build reads versions 1 to 2)");
  EXPECT_EQ(error_of(edited("/format_version", 0)), "unsupported manifest format version 0 (this build reads versions 1 to 2)");
  EXPECT_EQ(error_of(edited("/frame/origin_latitude_deg", 91)), "manifest field frame.origin_latitude_deg is outside -90..90");
  EXPECT_EQ(error_of(edited("/posts_per_side", 1)), "manifest field posts_per_side is below 2");
  EXPECT_EQ(error_of(edited("/root_size_m", 0)), "manifest field root_size_m is not positive");
  EXPECT_EQ(error_of(edited("/levels/1/level", 3)), "manifest field levels[1].level is 3, expected 1");
  EXPECT_EQ(error_of(edited("/sources/0/sha256", "abc")), "manifest field sources[0].sha256 is not 64 hexadecimal digits");
  EXPECT_EQ(error_of(edited("/max_height_m", -1000)), "manifest field max_height_m is below min_height_m");
  EXPECT_NE(error_of(edited("/root_tile", "../../etc/passwd")).find("manifest field root_tile is unsafe"), std::string::npos);
  EXPECT_NE(error_of(edited("/root_tile", "/etc/passwd")).find("is absolute"), std::string::npos);
}

TEST(ManifestIo, TileRunsAreCheckedOneByOne) {
  EXPECT_NE(write_manifest_json(sample_manifest()).find("\"3:0-2\""), std::string::npos) << "row 3, columns 0 to 2";
  const std::string shape = "is not a run \"row:first-last\" of tile indices";
  for (const char* bad : {"1:2", "1:-2-3", " 1:0-3", "1:0-3 ", "1:0-3x", "a:0-3", "1:0-4294967296", "1:0-4294967295", ""})
    EXPECT_EQ(error_of(edited("/finest_tile_runs/1", bad)), "manifest field finest_tile_runs[1] " + shape) << bad;
  EXPECT_EQ(error_of(edited("/finest_tile_runs/1", 104)), "manifest field finest_tile_runs[1] " + shape);
  const std::string order = "is empty, overlaps or is out of order";
  EXPECT_EQ(error_of(edited("/finest_tile_runs/2", "2:3-2")), "manifest field finest_tile_runs[2] " + order);
  EXPECT_EQ(error_of(edited("/finest_tile_runs/2", "0:5-6")), "manifest field finest_tile_runs[2] " + order);
  EXPECT_EQ(error_of(edited("/finest_tile_runs/1", "0:3-6")), "manifest field finest_tile_runs[1] " + order);
  EXPECT_EQ(error_of(edited("/finest_tile_runs/1", "0:4-6")), "manifest field finest_tile_runs[1] " + order)
      << "runs that touch are one run";
  EXPECT_EQ(error_of(edited("/finest_tile_runs", {{"x", 1}})), "manifest field finest_tile_runs is not an array");
}

// A version 1 database (before tile runs) still opens: no runs, every tile of the data box.
TEST(ManifestIo, VersionOneHasNoTileRuns) {
  nlohmann::json json = nlohmann::json::parse(write_manifest_json(sample_manifest()));
  json["format_version"] = 1;
  json.erase("finest_tile_runs");
  const auto parsed = parse_manifest_json(json.dump());
  ASSERT_TRUE(parsed.ok()) << parsed.error();
  EXPECT_EQ(parsed->format_version, 1);
  EXPECT_TRUE(parsed->finest_tile_runs.empty());
}

TEST(ManifestIo, NotJsonIsOneLine) {
  for (const char* text : {"", "{", "{\"format_version\": 1,}", "\xff\xfe", "[1, 2]", "null", "{\"a\": \"\xc3\"}"}) {
    const std::string error = error_of(text);
    EXPECT_NE(error, "(parsed)") << text;
    EXPECT_EQ(error.find('\n'), std::string::npos) << error;
    EXPECT_EQ(error.rfind("manifest", 0), 0u) << error;
  }
  EXPECT_NE(error_of("{\n  \"name\": \n}").find("line 3"), std::string::npos) << error_of("{\n  \"name\": \n}");
}

TEST(ManifestIo, NumbersBeyondDoubleAreAnError) {
  // Found by fuzz_manifest: nlohmann reports an overflowing number with another exception type.
  const std::string error = error_of(edited("/name", "x").replace(1, 0, "\"big\": 1e999999, "));
  EXPECT_EQ(error.rfind("manifest.json is not JSON: ", 0), 0u) << error;
  EXPECT_NE(error.find("number overflow"), std::string::npos) << error;
}

// A frame that is a source's own projection carries its fit to the local transverse Mercator
// (formats/manifest.h); a local frame's manifest does not write the fields at all.
TEST(ManifestIo, AlignedFrameFitRoundTripsAndIsChecked) {
  Manifest manifest = sample_manifest();
  EXPECT_EQ(write_manifest_json(manifest).find("grid_rotation_deg"), std::string::npos);
  manifest.frame.grid_rotation_deg = -0.5855592435596262;
  manifest.frame.grid_scale = 1.0003542546971171;
  const auto parsed = parse_manifest_json(write_manifest_json(manifest));
  ASSERT_TRUE(parsed.ok()) << parsed.error();
  EXPECT_EQ(parsed->frame.grid_rotation_deg, manifest.frame.grid_rotation_deg);
  EXPECT_EQ(parsed->frame.grid_scale, manifest.frame.grid_scale);
  auto json = nlohmann::json::parse(write_manifest_json(manifest));
  json["frame"]["grid_scale"] = 2.0;
  const auto bad = parse_manifest_json(json.dump());
  ASSERT_FALSE(bad.ok());
  EXPECT_EQ(bad.error(), "manifest field frame.grid_scale is outside 0.9..1.1");
}

// A database whose source samples between the posts are vertices records its lattice (a
// tile's u/v unit is the finest spacing over it); the others keep their manifests' bytes.
TEST(ManifestIo, VertexLatticeRoundTripsAndIsChecked) {
  Manifest manifest = sample_manifest();
  EXPECT_EQ(write_manifest_json(manifest).find("vertex_units_per_post"), std::string::npos);
  manifest.vertex_units_per_post = 1024;
  const auto parsed = parse_manifest_json(write_manifest_json(manifest));
  ASSERT_TRUE(parsed.ok()) << parsed.error();
  EXPECT_EQ(parsed->vertex_units_per_post, 1024u);
  auto json = nlohmann::json::parse(write_manifest_json(manifest));
  json["vertex_units_per_post"] = 1000;
  const auto bad = parse_manifest_json(json.dump());
  ASSERT_FALSE(bad.ok());
  EXPECT_NE(bad.error().find("vertex_units_per_post is not a power of two"), std::string::npos) << bad.error();
  json["vertex_units_per_post"] = 4096;
  EXPECT_FALSE(parse_manifest_json(json.dump()).ok());
}

// A database built with --features records the file and the change it made; a bad record is
// one error naming the field.
TEST(ManifestIo, TheFeaturesRecordRoundTripsAndIsChecked) {
  Manifest m = sample_manifest();
  m.features = FeatureRecord{"data/features/shenyang_zytx.geojson", std::string(64, 'a'), "EPSG:4326", true, 42.87, 6, 60,
                             11403327, 18552, 11.53, 7.85, 81};
  auto back = parse_manifest_json(write_manifest_json(m));
  ASSERT_TRUE(back.ok()) << back.error();
  ASSERT_TRUE(back->features.has_value());
  const FeatureRecord& f = *back->features;
  EXPECT_EQ(f.path, m.features->path);
  EXPECT_EQ(f.sha256, m.features->sha256);
  EXPECT_EQ(f.crs, "EPSG:4326");
  EXPECT_TRUE(f.fit_to_terrain);
  EXPECT_DOUBLE_EQ(f.max_shift_m, 42.87);
  EXPECT_EQ(f.count, 6u);
  EXPECT_DOUBLE_EQ(f.band_m, 60);
  EXPECT_DOUBLE_EQ(f.area_m2, 11403327);
  EXPECT_EQ(f.posts, 18552u);
  EXPECT_DOUBLE_EQ(f.max_cut_m, 11.53);
  EXPECT_DOUBLE_EQ(f.max_fill_m, 7.85);
  EXPECT_EQ(f.segments, 81u);
  EXPECT_FALSE(parse_manifest_json(write_manifest_json(sample_manifest()))->features.has_value())
      << "a database without features has no record";
  m.features->sha256 = "not a digest";
  auto bad = parse_manifest_json(write_manifest_json(m));
  ASSERT_FALSE(bad.ok());
  EXPECT_NE(bad.error().find("features.sha256"), std::string::npos) << bad.error();
}
