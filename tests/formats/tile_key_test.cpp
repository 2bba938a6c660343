// A tile key names exactly one file and one place in the quadtree: the runtime's external
// references and the pipeline's output both depend on that being a bijection.
#include <gtest/gtest.h>

#include "formats/tile_key.h"

using fvss::formats::parse_tile_path;
using fvss::formats::tile_path;
using fvss::formats::TileKey;

TEST(TileKey, ChildrenAndParentAreInverse) {
  const TileKey key{5, 17, 9};
  for (const TileKey& child : key.children()) {
    EXPECT_EQ(child.level, 6);
    EXPECT_EQ(child.parent(), key);
    EXPECT_TRUE(child.is_valid());
  }
  const auto c = key.children();
  EXPECT_EQ(c[0], (TileKey{6, 34, 18}));  // south-west
  EXPECT_EQ(c[3], (TileKey{6, 35, 19}));  // north-east
}

TEST(TileKey, PathRoundTrips) {
  for (const TileKey key : {TileKey{0, 0, 0}, TileKey{3, 7, 2}, TileKey{20, 1048575, 12345}}) {
    const auto parsed = parse_tile_path(tile_path(key));
    ASSERT_TRUE(parsed.has_value()) << tile_path(key);
    EXPECT_EQ(*parsed, key);
  }
  EXPECT_EQ(tile_path(TileKey{3, 7, 2}), "tiles/3/7/2.fvt");
}

TEST(TileKey, MalformedPathsAreRejected) {
  for (const char* bad : {"", "tiles/", "tiles/1/2.fvt", "tiles/1/2/3", "tiles/1/2/3.png",
                          "tiles/-1/0/0.fvt", "tiles/1/2/0.fvt" /* x outside level 1 */,
                          "tiles/01/0/0.fvt", "tiles/25/0/0.fvt", "tiles/1/0/0/0.fvt",
                          "tiles/1/a/0.fvt", "tiles/99999999999/0/0.fvt", "../1/0/0.fvt"}) {
    EXPECT_FALSE(parse_tile_path(bad).has_value()) << bad;
  }
}
