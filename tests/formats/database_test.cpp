// Opening a database and reading its files: what the runtime's pager and the validator do
// with a directory they did not write. Each failure is one error naming the file.
#include <gtest/gtest.h>

#include <fstream>

#include "formats/database.h"
#include "formats/manifest_io.h"
#include "tests/formats/manifest_fixtures.h"
#include "tests/formats/tile_fixtures.h"
#include "tests/support/shared_data.h"

using namespace fvss::formats;
namespace fs = std::filesystem;

namespace {

void write_file(const fs::path& path, const std::vector<std::uint8_t>& bytes) {
  fs::create_directories(path.parent_path());
  std::ofstream out(path, std::ios::binary);
  out.write(reinterpret_cast<const char*>(bytes.data()), static_cast<std::streamsize>(bytes.size()));
}

void write_text(const fs::path& path, const std::string& text) {
  write_file(path, std::vector<std::uint8_t>(text.begin(), text.end()));
}

// A database of the sample manifest with two tiles: the root and its south-west child.
fs::path make_database(const std::string& name) {
  const fs::path dir = fvss::test::scratch_dir(name);
  Manifest manifest = fvss::test::sample_manifest();
  manifest.posts_per_side = 33;
  write_text(dir / "manifest.json", write_manifest_json(manifest));
  Tile root = fvss::test::terrain_tile(33, 200, 1);
  root.key = TileKey{0, 0, 0};
  root.child_paths = {tile_path(TileKey{1, 0, 0})};
  write_file(dir / tile_path(root.key), encode_tile(root));
  Tile child = fvss::test::terrain_tile(33, 200, 2);
  child.key = TileKey{1, 0, 0};
  child.child_paths.clear();
  write_file(dir / tile_path(child.key), encode_tile(child));
  return dir;
}

}  // namespace

TEST(Database, OpensAndReadsTilesByKeyAndReference) {
  const fs::path dir = make_database("database_reads");
  const auto db = Database::open(dir);
  ASSERT_TRUE(db.ok()) << db.error();
  EXPECT_EQ(db->manifest().name, fvss::test::sample_manifest().name);
  const auto root = db->read_tile(db->manifest().root_tile);
  ASSERT_TRUE(root.ok()) << root.error();
  EXPECT_EQ(root->key, (TileKey{0, 0, 0}));
  ASSERT_EQ(root->child_paths.size(), 1u);
  const auto child = db->read_tile(root->child_paths[0]);
  ASSERT_TRUE(child.ok()) << child.error();
  EXPECT_EQ(child->key, (TileKey{1, 0, 0}));
  const auto by_key = db->read_tile(TileKey{1, 0, 0});
  ASSERT_TRUE(by_key.ok()) << by_key.error();
  EXPECT_EQ(*by_key, *child);
  const auto header = db->peek_tile("tiles/1/0/0.fvt");
  ASSERT_TRUE(header.ok()) << header.error();
  EXPECT_EQ(header->surface_index_count, child->mesh.surface_index_count);
}

TEST(Database, ADirectoryWithoutManifestIsNotADatabase) {
  const fs::path dir = fvss::test::scratch_dir("database_no_manifest");
  EXPECT_EQ(Database::open(dir).error(), "not a database: " + dir.string() + " has no manifest.json");
  EXPECT_EQ(Database::open(dir / "absent").error(), "not a database: " + (dir / "absent").string() + " does not exist");
  write_text(dir / "file", "x");
  EXPECT_EQ(Database::open(dir / "file").error(), "not a database: " + (dir / "file").string() + " is not a directory");
}

TEST(Database, ABadManifestNamesFileAndField) {
  const fs::path dir = fvss::test::scratch_dir("database_bad_manifest");
  write_text(dir / "manifest.json", "{\"format_version\": 1}");
  EXPECT_EQ(Database::open(dir).error(), (dir / "manifest.json").string() + ": manifest field name is missing");
}

TEST(Database, MissingCorruptAndMisplacedTilesAreErrors) {
  const fs::path dir = make_database("database_bad_tiles");
  const auto db = Database::open(dir);
  ASSERT_TRUE(db.ok()) << db.error();
  EXPECT_EQ(db->read_tile(TileKey{1, 1, 1}).error(), "tiles/1/1/1.fvt: no such file");
  EXPECT_EQ(db->read_tile(TileKey{1, 2, 0}).error(), "tile key 1/2/0 is outside the quadtree");

  fs::create_directories(dir / "tiles/1/1");
  fs::copy_file(dir / "tiles/1/0/0.fvt", dir / "tiles/1/1/0.fvt");
  EXPECT_EQ(db->read_tile(TileKey{1, 1, 0}).error(), "tiles/1/1/0.fvt: holds tile 1/0/0, not 1/1/0");

  std::vector<std::uint8_t> bytes = encode_tile(fvss::test::terrain_tile(33, 200, 3));
  bytes[bytes.size() - 5] ^= 1;
  write_file(dir / "tiles/1/0/1.fvt", bytes);
  EXPECT_NE(db->read_tile(TileKey{1, 0, 1}).error().find("tiles/1/0/1.fvt: section "), std::string::npos);

  bytes.resize(100);
  write_file(dir / "tiles/1/1/1.fvt", bytes);
  EXPECT_EQ(db->peek_tile("tiles/1/1/1.fvt").error(), "tiles/1/1/1.fvt: truncated at byte 100 (a tile header is 128 bytes)");

  Tile other_grid = fvss::test::terrain_tile(17, 50, 4);
  other_grid.key = TileKey{2, 0, 0};
  write_file(dir / "tiles/2/0/0.fvt", encode_tile(other_grid));
  EXPECT_EQ(db->read_tile(TileKey{2, 0, 0}).error(), "tiles/2/0/0.fvt: 17 posts per side, the manifest says 33");

  fs::create_directories(dir / "tiles/3/0/0.fvt");
  EXPECT_EQ(db->read_tile(TileKey{3, 0, 0}).error(), "tiles/3/0/0.fvt: not a regular file");
}

TEST(Database, ReferencesCannotLeaveTheDatabase) {
  const fs::path dir = make_database("database_escape");
  write_text(dir.parent_path() / "secret.txt", "secret");
  const auto db = Database::open(dir);
  ASSERT_TRUE(db.ok()) << db.error();
  for (const char* bad : {"../secret.txt", "/etc/passwd", "tiles/../../secret.txt", "", "tiles//0/0/0.fvt"}) {
    const auto bytes = db->read_file(bad);
    ASSERT_FALSE(bytes.ok()) << bad;
    EXPECT_EQ(bytes.error().rfind("reference path", 0), 0u) << bytes.error();
    EXPECT_FALSE(db->read_tile(std::string_view(bad)).ok()) << bad;
  }
}
