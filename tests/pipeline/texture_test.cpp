// Terrain textures: BC1 keeps colours within its quantisation, the baked texture shows what a
// pilot reads from a map (water, plains, snow, rock, sunlit and shaded slopes), neighbouring
// tiles agree on their shared edge, imagery lands where its georeference says, and bad imagery
// is one clear error.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <random>

#include "formats/bc1.h"
#include "formats/texture_section.h"
#include "formats/tile_codec.h"
#include "pipeline/texture/bc1_encoder.h"
#include "pipeline/texture/tile_texturer.h"
#include "tests/pipeline/visual_grids.h"
#include "tests/support/shared_data.h"

using namespace fvss;
using pipeline::RgbaImage;
using pipeline::TileFootprint;

namespace {

const formats::Frame kShenyangFrame{41.8, 123.4,
                                    "+proj=tmerc +lat_0=41.8 +lon_0=123.4 +k=1 +x_0=0 +y_0=0 +datum=WGS84 +units=m"};

double psnr(const std::vector<std::uint8_t>& a, const std::vector<std::uint8_t>& b) {
  double sum = 0;
  std::size_t count = 0;
  for (std::size_t i = 0; i < a.size(); ++i) {
    if (i % 4 == 3) continue;
    sum += (a[i] - b[i]) * (a[i] - b[i]);
    ++count;
  }
  return 10 * std::log10(255.0 * 255.0 / (sum / count));
}

std::array<int, 3> texel(const formats::TileTexture& texture, int level, double x_m, double y_m) {
  const std::uint32_t w = formats::mip_extent(texture.width, level), h = formats::mip_extent(texture.height, level);
  const auto rgba = formats::decode_bc1_level(texture.levels[level], w, h);
  const double size = texture.texel_size_m * (texture.width - 1);
  const int i = std::clamp(static_cast<int>(x_m / size * w), 0, static_cast<int>(w) - 1);
  const int j = std::clamp(static_cast<int>(y_m / size * h), 0, static_cast<int>(h) - 1);
  const std::uint8_t* p = &rgba[4 * (static_cast<std::size_t>(j) * w + i)];
  return {p[0], p[1], p[2]};
}


std::unique_ptr<pipeline::TileTexturer> texturer(const std::string& imagery = "") {
  auto made = pipeline::TileTexturer::create({}, imagery, kShenyangFrame, {-20000, -20000, 20000, 20000});
  EXPECT_TRUE(made.ok()) << made.error();
  return made.ok() ? std::move(*made) : nullptr;
}

}  // namespace

TEST(Bc1Encoder, SmoothImagesKeepMoreThan36DbPsnr) {
  // Terrain textures are smooth gradients with gentle noise; 36 dB is the quality BC1 encoders
  // reach on such content (the limit is the 565 end points and 4 levels per block).
  RgbaImage image(64, 64);
  std::mt19937 rng(1);
  for (std::uint32_t y = 0; y < 64; ++y)
    for (std::uint32_t x = 0; x < 64; ++x) {
      std::uint8_t* t = image.at(x, y);
      t[0] = static_cast<std::uint8_t>(60 + x + rng() % 4);
      t[1] = static_cast<std::uint8_t>(100 + (x + y) / 2 + rng() % 4);
      t[2] = static_cast<std::uint8_t>(40 + y / 2);
      t[3] = 255;
    }
  const auto blocks = pipeline::encode_bc1(image.texels, 64, 64);
  ASSERT_EQ(blocks.size(), formats::bc1_level_bytes(64, 64));
  EXPECT_GT(psnr(formats::decode_bc1_level(blocks, 64, 64), image.texels), 36.0);
}

TEST(Bc1Encoder, TwoColourBlocksAreExactAndSolidBlocksWithinQuantisation) {
  RgbaImage image(4, 4);
  for (std::uint32_t i = 0; i < 16; ++i) {
    std::uint8_t* t = image.at(i % 4, i / 4);
    const bool first = (i * 7) % 3 == 0;
    t[0] = first ? 255 : 0, t[1] = first ? 0 : 255, t[2] = 0, t[3] = 255;  // exact in 565
  }
  const auto decoded = formats::decode_bc1_level(pipeline::encode_bc1(image.texels, 4, 4), 4, 4);
  EXPECT_EQ(decoded, image.texels);
  RgbaImage solid(8, 4);
  for (std::uint32_t i = 0; i < 32; ++i) {
    std::uint8_t* t = solid.at(i % 8, i / 8);
    t[0] = 100, t[1] = 150, t[2] = 200, t[3] = 255;
  }
  const auto flat = formats::decode_bc1_level(pipeline::encode_bc1(solid.texels, 8, 4), 8, 4);
  for (std::size_t i = 0; i < flat.size(); ++i) EXPECT_NEAR(flat[i], solid.texels[i], 4) << i;  // 565: 8 / 4 steps
}

TEST(MipChain, IsCompleteAndKeepsAUniformColour) {
  RgbaImage base(16, 8);
  for (std::size_t i = 0; i < base.texels.size(); ++i) base.texels[i] = i % 4 == 3 ? 255 : 77;
  const auto chain = pipeline::mip_chain(base);
  ASSERT_EQ(chain.size(), 5u);  // 16x8, 8x4, 4x2, 2x1, 1x1
  EXPECT_EQ(chain[1].width, 8u);
  EXPECT_EQ(chain[3].height, 1u);
  EXPECT_EQ(chain[4].width, 1u);
  for (const auto& level : chain)
    for (std::size_t i = 0; i < level.texels.size(); ++i) ASSERT_EQ(level.texels[i], i % 4 == 3 ? 255 : 77);
}

TEST(MipChain, AveragesInLinearLight) {
  // Black and white texels average to sRGB 188 (linear 0.5), not to 128 (a gamma-space average
  // would darken distant terrain).
  RgbaImage base(2, 2);
  for (std::uint32_t i = 0; i < 4; ++i) {
    std::uint8_t* t = base.at(i % 2, i / 2);
    t[0] = t[1] = t[2] = (i % 2) ? 255 : 0;
    t[3] = 255;
  }
  const auto chain = pipeline::mip_chain(base);
  EXPECT_NEAR(chain[1].texels[0], 188, 1);
}

TEST(MipChain, EveryTexelIsTheRoundedSrgbOfTheLinearMean) {
  // The sRGB curve (IEC 61966-2-1) evaluated directly for every texel of every level: the
  // encoder's table search must give the same byte, including at the steps between bytes.
  const auto decode = [](int b) {
    const double c = b / 255.0;
    return static_cast<float>(c <= 0.04045 ? c / 12.92 : std::pow((c + 0.055) / 1.055, 2.4));
  };
  const auto encode = [](float linear) {
    const double c = std::clamp(static_cast<double>(linear), 0.0, 1.0);
    return std::lround(255 * (c <= 0.0031308 ? 12.92 * c : 1.055 * std::pow(c, 1 / 2.4) - 0.055));
  };
  std::mt19937 rng(3);
  RgbaImage base(64, 64);
  for (std::size_t i = 0; i < base.texels.size(); ++i) base.texels[i] = static_cast<std::uint8_t>(rng() % 256);
  const auto chain = pipeline::mip_chain(base);
  int checked = 0;
  for (std::size_t l = 1; l < chain.size(); ++l)
    for (std::uint32_t y = 0; y < chain[l].height; ++y)
      for (std::uint32_t x = 0; x < chain[l].width; ++x)
        for (int ch = 0; ch < 3; ++ch) {
          const RgbaImage& above = chain[l - 1];
          const float mean = (decode(above.at(2 * x, 2 * y)[ch]) + decode(above.at(2 * x + 1, 2 * y)[ch]) +
                              decode(above.at(2 * x, 2 * y + 1)[ch]) + decode(above.at(2 * x + 1, 2 * y + 1)[ch])) / 4;
          ASSERT_EQ(chain[l].at(x, y)[ch], encode(mean)) << "level " << l << " at " << x << ", " << y;
          ++checked;
        }
  EXPECT_EQ(checked, 3 * (32 * 32 + 16 * 16 + 8 * 8 + 4 * 4 + 2 * 2 + 1));
  // Every byte decodes and encodes back to itself (the steps sit between the bytes' values).
  for (int b = 0; b < 256; ++b) {
    RgbaImage grey(2, 2);
    for (std::size_t i = 0; i < grey.texels.size(); ++i) grey.texels[i] = static_cast<std::uint8_t>(b);
    ASSERT_EQ(pipeline::mip_chain(grey)[1].texels[0], b);
  }
}

TEST(TerrainTexture, ShowsWaterPlainsSnowAndRock) {
  const TileFootprint tile{0, 0, 7680};
  const auto grid = test::sample_tile_grid(tile, 257, [](double x, double y) {
    if (x < 1920) return 0.0;                             // sea
    if (x < 3840) return 60.0;                            // plain
    if (x < 5760) return 4500.0;                          // high plateau: snow
    return 1000.0 + (y > 3840 ? 1.5 * (x - 5760) : 0.0);  // north: 56 degree slope, south: flat
  });
  auto colours = pipeline::bake_terrain_colours(grid, tile, {});
  ASSERT_TRUE(colours.ok()) << colours.error();
  auto at = [&](double x, double y) {
    const double spacing = pipeline::texel_spacing_m(tile, 256);
    const std::uint8_t* t = colours->at(static_cast<std::uint32_t>(std::lround(x / spacing)),
                                        static_cast<std::uint32_t>(std::lround(y / spacing)));
    return std::array<int, 3>{t[0], t[1], t[2]};
  };
  const auto sea = at(900, 3000), plain = at(2900, 3000), snow = at(4800, 3000), rock = at(6700, 6000);
  EXPECT_GT(sea[2], sea[0] + 50) << "sea is blue";
  EXPECT_GT(plain[1], plain[0] + 15) << "lowland is green";
  EXPECT_GT(plain[1], plain[2] + 30);
  EXPECT_GT(snow[0], 200) << "above 3600 m is snow";
  EXPECT_GT(snow[2], 200);
  EXPECT_LT(std::abs(rock[0] - rock[2]), 45) << "a 56 degree slope is rock, not green: " << rock[0] << " " << rock[1]
                                              << " " << rock[2];
}

TEST(TerrainTexture, SlopesFacingTheSunAreBrighterThanSlopesAway) {
  const TileFootprint tile{0, 0, 7680};
  // A ridge along y = 3840 (north-south slope 0.2): the northern face looks north, toward the
  // north-western sun; the southern face looks away.
  const auto grid = test::sample_tile_grid(tile, 257, [](double, double y) { return 300 + 0.2 * (3840 - std::abs(y - 3840)); });
  auto colours = pipeline::bake_terrain_colours(grid, tile, {});
  ASSERT_TRUE(colours.ok()) << colours.error();
  // Row means, so the ground pattern (+-8%) averages out; Lambert with the sun at 45 degrees
  // gives the faces 0.79 and 0.60 of full light, 1.07 and 0.90 of the flat brightness.
  auto row_luminance = [&](std::uint32_t j) {
    double sum = 0;
    for (std::uint32_t i = 0; i < 256; ++i) sum += colours->at(i, j)[0] + colours->at(i, j)[1] + colours->at(i, j)[2];
    return sum / 256;
  };
  const double north_face = row_luminance(200), south_face = row_luminance(56);
  EXPECT_GT(north_face, 1.12 * south_face) << north_face << " vs " << south_face;
}

TEST(TerrainTexture, ForestOnModerateSlopesFarmlandOnTheFlat) {
  const TileFootprint tile{0, 0, 7680};
  // West half flat at 100 m, east half a 12-degree slope up to the east (0.2126 rise per metre),
  // facing west: lit more than the flat by the north-western sun, so darker only by its cover.
  const auto grid = test::sample_tile_grid(tile, 257, [](double x, double) { return x < 3840 ? 100.0 : 100.0 + 0.2126 * (x - 3840); });
  auto colours = pipeline::bake_terrain_colours(grid, tile, {});
  ASSERT_TRUE(colours.ok()) << colours.error();
  const std::uint8_t* flat = colours->at(60, 128);
  const std::uint8_t* slope = colours->at(200, 128);
  EXPECT_LT(slope[0] + slope[1] + slope[2], 0.75 * (flat[0] + flat[1] + flat[2])) << "forest is darker than fields";
  EXPECT_GT(slope[1], slope[0] + 15) << "forest is green";
  EXPECT_GT(slope[1], slope[2] + 15);
}

TEST(TerrainTexture, BuiltUpGroundFollowsTheBuildingDensity) {
  const TileFootprint tile{0, 0, 7680};
  const auto grid = test::sample_tile_grid(tile, 257, [](double, double) { return 60.0; });
  pipeline::TextureOptions options;
  // A town of the culture's kind at the tile's centre: 500 buildings/km2 falling off over 2 km.
  options.built_up_per_km2 = [](double x, double y) {
    const double r = std::hypot(x - 3840, y - 3840) / 2000;
    return 500 * std::exp(-r * r);
  };
  auto town = pipeline::bake_terrain_colours(grid, tile, options);
  auto country = pipeline::bake_terrain_colours(grid, tile, {});
  ASSERT_TRUE(town.ok() && country.ok());
  // The centre (1.1 km square, parks included) is grey: far less green than the same ground
  // without the town.
  auto greenness = [](const pipeline::RgbaImage& image, std::uint32_t i0, std::uint32_t i1, std::uint32_t j0,
                      std::uint32_t j1) {
    double sum = 0;
    for (std::uint32_t j = j0; j < j1; ++j)
      for (std::uint32_t i = i0; i < i1; ++i) sum += image.at(i, j)[1] - 0.5 * (image.at(i, j)[0] + image.at(i, j)[2]);
    return sum / ((i1 - i0) * (j1 - j0));
  };
  EXPECT_LT(greenness(*town, 110, 146, 110, 146), 0.4 * greenness(*country, 110, 146, 110, 146));
  // Streets run every 240 m from the frame's origin, arterials every 960 m: texel column 128
  // (x = 3855 m, 15 m past an arterial) is darker than column 132 (x = 3976 m, mid-block).
  auto column_brightness = [&](std::uint32_t i) {
    double sum = 0;
    for (std::uint32_t j = 110; j < 146; ++j) sum += town->at(i, j)[0] + town->at(i, j)[1] + town->at(i, j)[2];
    return sum / 36;
  };
  EXPECT_LT(column_brightness(128), 0.85 * column_brightness(132)) << "streets are darker than the blocks";
  // 6 km from the centre (under 0.01 buildings/km2) the ground is the farmland without a town.
  for (std::uint32_t c = 0; c < 3; ++c) EXPECT_EQ(town->at(5, 5)[c], country->at(5, 5)[c]);
}

TEST(TerrainTexture, NeighboursAgreeOnTheirSharedEdge) {
  auto height = [](double x, double y) { return 400 + 300 * std::sin(x / 900) * std::cos(y / 700); };
  const TileFootprint west{0, 0, 7680}, east{7680, 0, 7680};
  const auto a = pipeline::bake_terrain_colours(test::sample_tile_grid(west, 257, height), west, {});
  const auto b = pipeline::bake_terrain_colours(test::sample_tile_grid(east, 257, height), east, {});
  ASSERT_TRUE(a.ok() && b.ok());
  for (std::uint32_t j = 0; j < 256; ++j)
    for (int ch = 0; ch < 3; ++ch) ASSERT_EQ(a->at(255, j)[ch], b->at(0, j)[ch]) << "row " << j;
}

TEST(TerrainTexture, SectionTravelsInTheTileAndDecodes) {
  const TileFootprint tile{-3840, -3840, 7680};
  auto made = texturer();
  ASSERT_TRUE(made);
  auto section = made->texture_section(test::sample_tile_grid(tile, 257, [](double, double) { return 80.0; }), tile);
  ASSERT_TRUE(section.ok()) << section.error();
  formats::Tile tile_file;
  tile_file.key = {1, 0, 0};
  tile_file.sample_spacing_m = 30;
  tile_file.posts_per_side = 257;
  tile_file.mesh.height_step_m = 0.1;
  tile_file.mesh.vertices = {{0, 0, 0, {0, 0}}, {256, 0, 0, {0, 0}}, {0, 256, 0, {0, 0}}};
  tile_file.mesh.surface_vertex_count = 3;
  tile_file.mesh.indices = {0, 1, 2};
  tile_file.mesh.surface_index_count = 3;
  tile_file.extra_sections.push_back(*section);
  const auto decoded = formats::decode_tile(formats::encode_tile(tile_file));
  ASSERT_TRUE(decoded.ok()) << decoded.error();
  const formats::TileSection* found = formats::find_section(*decoded, formats::kSectionTexture);
  ASSERT_NE(found, nullptr);
  const auto texture = formats::decode_texture_section(found->bytes);
  ASSERT_TRUE(texture.ok()) << texture.error();
  EXPECT_EQ(texture->width, 256u);
  EXPECT_EQ(texture->levels.size(), 9u);
  EXPECT_NEAR(texture->texel_size_m, 7680.0 / 255, 1e-9);
  EXPECT_EQ(texture->origin, formats::TextureOrigin::kBakedFromElevation);
  const auto green = texel(*texture, 8, 0, 0);  // the 1 x 1 level is the tile's mean colour
  EXPECT_GT(green[1], green[0]);
}

TEST(Imagery, IsDrapedWhereItsGeoreferenceSays) {
  const auto dir = test::scratch_dir("imagery_drape");
  const std::string path = (dir / "quadrants.tif").string();
  // Four quadrants around the frame's origin (41.8 N, 123.4 E): NW red, NE green, SW blue, SE
  // yellow. x = 0 is the central meridian, so lon 123.4 maps to x = 0 at every latitude.
  test::write_geographic_rgb_tiff(path, 123.3, 41.75, 123.5, 41.85, 400, 200, [](double lon, double lat) {
    const bool north = lat > 41.8, east = lon > 123.4;
    return north ? (east ? 0x00ff00u : 0xff0000u) : (east ? 0xffff00u : 0x0000ffu);
  });
  auto made = texturer(path);
  ASSERT_TRUE(made);
  const TileFootprint tile{-3840, -3840, 7680};
  auto texture = made->texture(test::sample_tile_grid(tile, 257, [](double, double) { return 50.0; }), tile);
  ASSERT_TRUE(texture.ok()) << texture.error();
  EXPECT_EQ(texture->origin, formats::TextureOrigin::kDrapedImagery);
  // BC1 of uniform quadrants is exact to 565 quantisation (8 levels of red/blue, 4 of green).
  auto expect_colour = [&](double x, double y, std::array<int, 3> rgb) {
    const auto got = texel(*texture, 0, x + 3840, y + 3840);
    for (int ch = 0; ch < 3; ++ch) EXPECT_NEAR(got[ch], rgb[ch], 8) << "at " << x << ", " << y << " channel " << ch;
  };
  expect_colour(-2000, 2000, {255, 0, 0});
  expect_colour(2000, 2000, {0, 255, 0});
  expect_colour(-2000, -2000, {0, 0, 255});
  expect_colour(2000, -2000, {255, 255, 0});
}

TEST(Imagery, BadImageryIsOneClearError) {
  const auto dir = test::scratch_dir("imagery_errors");
  const std::string far = (dir / "far.tif").string();
  test::write_geographic_rgb_tiff(far, 10, 50, 11, 51, 16, 16, [](double, double) { return 0x808080u; });
  const std::string no_crs = (dir / "no_crs.tif").string();
  test::write_geographic_rgb_tiff(no_crs, 123.3, 41.7, 123.5, 41.9, 16, 16, [](double, double) { return 0u; }, false);
  const std::string text = (dir / "notes.txt").string();
  std::ofstream(text) << "not an image\n";
  const struct {
    std::string path;
    const char* expect;
  } cases[] = {{far, "does not overlap the database"},
               {no_crs, "declares no CRS"},
               {text, "is not a raster"},
               {(dir / "absent.tif").string(), "is not a raster"}};
  for (const auto& c : cases) {
    auto made = pipeline::TileTexturer::create({}, c.path, kShenyangFrame, {-20000, -20000, 20000, 20000});
    ASSERT_FALSE(made.ok()) << c.path;
    EXPECT_NE(made.error().find(c.expect), std::string::npos) << made.error();
    EXPECT_EQ(made.error().find('\n'), std::string::npos) << made.error();
  }
}
