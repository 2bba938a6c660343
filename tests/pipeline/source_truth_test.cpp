// The error bound against the user's own samples, measured by this test's own sampler and not
// by the code that makes or checks the promise: every pixel of the source file read with GDAL
// (band scale and offset, no-data, a declared unit of feet), its centre transformed into the
// database's frame with OGR, and the database's surface there from formats::TileHeightField
// (the runtime's ground query, what a client sees), at every level. Nothing of pipeline/truth
// or the build's caches is used. A sample must be within its tile's recorded error.
#include <gdal_priv.h>
#include <gtest/gtest.h>
#include <ogr_spatialref.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "formats/database.h"
#include "formats/height_query.h"
#include "formats/tile_key.h"
#include "tests/pipeline/posts_only_build.h"
#include "tests/pipeline/test_rasters.h"
#include "tests/support/process.h"
#include "tests/support/shared_data.h"

namespace {

namespace fs = std::filesystem;
const std::string kDb = FVSS_DB_EXE;

struct Sample {
  double x = 0, y = 0, z = 0;
};

// Every real pixel of band 1, at its centre, in the frame of `proj_definition`.
std::vector<Sample> read_source(const std::string& path, const std::string& proj_definition) {
  GDALAllRegister();
  std::unique_ptr<GDALDataset> ds(GDALDataset::Open(path.c_str(), GDAL_OF_RASTER | GDAL_OF_READONLY));
  EXPECT_NE(ds, nullptr) << path;
  if (!ds) return {};
  GDALRasterBand* band = ds->GetRasterBand(1);
  int has_nodata = 0, has_scale = 0, has_offset = 0;
  const double nodata = band->GetNoDataValue(&has_nodata);
  const double scale = band->GetScale(&has_scale), offset = band->GetOffset(&has_offset);
  const std::string unit = band->GetUnitType();
  const double to_metres = unit == "ft" || unit == "foot" || unit == "feet" ? 0.3048
                           : unit == "US survey foot"                      ? 1200.0 / 3937.0
                                                                           : 1.0;
  double gt[6];
  EXPECT_EQ(ds->GetGeoTransform(gt), CE_None);
  OGRSpatialReference source, frame;
  EXPECT_NE(ds->GetSpatialRef(), nullptr) << path << " declares no CRS";
  if (!ds->GetSpatialRef()) return {};
  source = *ds->GetSpatialRef();
  EXPECT_EQ(frame.SetFromUserInput(proj_definition.c_str()), OGRERR_NONE) << proj_definition;
  source.SetAxisMappingStrategy(OAMS_TRADITIONAL_GIS_ORDER);
  frame.SetAxisMappingStrategy(OAMS_TRADITIONAL_GIS_ORDER);
  std::unique_ptr<OGRCoordinateTransformation> ct(OGRCreateCoordinateTransformation(&source, &frame));
  EXPECT_NE(ct, nullptr);
  if (!ct) return {};
  const int w = ds->GetRasterXSize(), h = ds->GetRasterYSize();
  std::vector<double> row(static_cast<std::size_t>(w)), xs(row.size()), ys(row.size());
  std::vector<Sample> out;
  for (int r = 0; r < h; ++r) {
    EXPECT_EQ(band->RasterIO(GF_Read, 0, r, w, 1, row.data(), w, 1, GDT_Float64, 0, 0), CE_None);
    for (int c = 0; c < w; ++c) {
      xs[c] = gt[0] + (c + 0.5) * gt[1] + (r + 0.5) * gt[2];
      ys[c] = gt[3] + (c + 0.5) * gt[4] + (r + 0.5) * gt[5];
    }
    EXPECT_TRUE(ct->Transform(w, xs.data(), ys.data()));
    for (int c = 0; c < w; ++c) {
      if ((has_nodata && row[c] == nodata) || !std::isfinite(row[c])) continue;
      const double z = (row[c] * (has_scale ? scale : 1.0) + (has_offset ? offset : 0.0)) * to_metres;
      if (z < -12000 || z > 9500) continue;  // no ground is there (a void by another name)
      out.push_back({xs[c], ys[c], z});
    }
  }
  return out;
}

struct LevelResult {
  std::uint64_t measured = 0, over = 0;
  double worst_excess_m = -1e9;  // largest error minus the tile's recorded error
};

// Every sample inside the data box against the tile of each level that holds it.
std::vector<LevelResult> measure(const fvss::formats::Database& db, const std::vector<Sample>& samples) {
  const auto& m = db.manifest();
  const double tolerance = 1e-6 + std::ldexp(std::max(std::abs(m.min_height_m), std::abs(m.max_height_m)), -22);
  std::vector<LevelResult> levels;
  for (const auto& level : m.levels) {
    LevelResult result;
    std::map<std::pair<long, long>, std::unique_ptr<std::pair<fvss::formats::TileHeightField, float>>> tiles;
    const long side = 1L << level.level;
    for (const Sample& s : samples) {
      if (s.x < m.data_min_x_m || s.x > m.data_max_x_m || s.y < m.data_min_y_m || s.y > m.data_max_y_m) continue;
      const long i0 = std::clamp(static_cast<long>(std::floor((s.x - m.root_origin_x_m) / level.tile_size_m)), 0L, side - 1);
      const long j0 = std::clamp(static_cast<long>(std::floor((s.y - m.root_origin_y_m) / level.tile_size_m)), 0L, side - 1);
      std::optional<double> h;
      float recorded = 0;
      // The tile the sample falls in, or on an edge (rounding) the neighbour that holds it.
      for (long k = 0; k < 9 && !h; ++k) {
        const long i = i0 + (k % 3 == 2 ? -1 : k % 3), j = j0 + (k / 3 == 2 ? -1 : k / 3);
        if (i < 0 || j < 0 || i >= side || j >= side) continue;
        auto& entry = tiles[{i, j}];
        if (!entry) {
          auto tile = db.read_tile(fvss::formats::TileKey{level.level, static_cast<std::uint32_t>(i), static_cast<std::uint32_t>(j)});
          if (!tile) continue;  // no source reaches there
          entry = std::make_unique<std::pair<fvss::formats::TileHeightField, float>>(fvss::formats::TileHeightField(*tile),
                                                                                   tile->measured_error_m);
        }
        h = entry->first.height_at(s.x, s.y);
        recorded = entry->second;
      }
      if (!h) continue;  // beyond every tile: not in the database
      ++result.measured;
      const double excess = std::abs(*h - s.z) - recorded;
      result.worst_excess_m = std::max(result.worst_excess_m, excess);
      if (excess > tolerance) ++result.over;
    }
    levels.push_back(result);
  }
  return levels;
}

// The mosaic rule for sources of one spacing, as the user reads it: where two overlap, the one
// given first is used. A later file's sample inside an earlier one's footprint is not a
// sample of the surface (the rasters this is used for have no voids).
std::vector<Sample> read_mosaic(const std::vector<fs::path>& sources, const std::string& proj_definition) {
  GDALAllRegister();
  std::vector<Sample> all;
  std::vector<std::array<double, 4>> footprints;  // source x0, y0, x1, y1, in the source's CRS
  for (const fs::path& path : sources) {
    std::unique_ptr<GDALDataset> ds(GDALDataset::Open(path.c_str(), GDAL_OF_RASTER | GDAL_OF_READONLY));
    double gt[6];
    EXPECT_TRUE(ds && ds->GetGeoTransform(gt) == CE_None) << path;
    if (!ds) return {};
    const std::array<double, 4> box{gt[0], gt[3] + ds->GetRasterYSize() * gt[5], gt[0] + ds->GetRasterXSize() * gt[1], gt[3]};
    // The footprints are in the sources' CRS; the samples' centres are compared there.
    const auto in_frame = read_source(path.string(), proj_definition);
    char* wkt = nullptr;
    ds->GetSpatialRef()->exportToWkt(&wkt);
    const auto own = read_source(path.string(), wkt);
    CPLFree(wkt);
    for (std::size_t k = 0; k < own.size(); ++k) {
      bool taken = false;
      for (const auto& f : footprints) taken = taken || (own[k].x >= f[0] && own[k].x < f[2] && own[k].y >= f[1] && own[k].y < f[3]);
      if (!taken) all.push_back(in_frame[k]);
    }
    footprints.push_back(box);
  }
  return all;
}

void expect_mosaic_within_recorded_error(const std::string& name, const std::vector<fs::path>& sources,
                                         const std::vector<std::string>& options, const std::string& frame_says = "") {
  const fs::path dir = fvss::test::scratch_dir("truth_" + name) / "db";
  std::vector<std::string> args{"build"};
  for (const fs::path& s : sources) args.push_back(s.string());
  args.insert(args.end(), {"-o", dir.string(), "-q"});
  args.insert(args.end(), options.begin(), options.end());
  const auto built = fvss::test::run_process(kDb, args);
  ASSERT_EQ(built.exit_code, 0) << built.err;
  if (!frame_says.empty()) {
    EXPECT_NE(built.out.find(frame_says), std::string::npos) << built.out;
  }
  auto db = fvss::formats::Database::open(dir);
  ASSERT_TRUE(db.ok()) << db.error();
  const auto samples = read_mosaic(sources, db->manifest().frame.proj_definition);
  ASSERT_FALSE(samples.empty());
  const auto levels = measure(*db, samples);
  for (std::size_t l = 0; l < levels.size(); ++l) {
    std::printf("%s level %zu: %llu samples measured, the worst %.4f m from the surface beyond its tile's recorded error\n",
                name.c_str(), l, static_cast<unsigned long long>(levels[l].measured), levels[l].worst_excess_m);
    EXPECT_GT(levels[l].measured, samples.size() / 2) << name << " level " << l;
    EXPECT_EQ(levels[l].over, 0u) << name << " level " << l << ": worst excess " << levels[l].worst_excess_m << " m";
  }
}

void expect_within_recorded_error(const std::string& name, const fs::path& source, const std::vector<std::string>& options) {
  expect_mosaic_within_recorded_error(name, {source}, options);
}

// Four 300 x 300 tiles of a 30 m UTM product, 20 columns and rows of overlap, on one grid, with
// a one-sample ripple of 12 m (the noise that makes slivers steep). `shift_px` moves the
// eastern tiles off the grid by a fraction of a pixel; `disagree` gives every tile the same
// ripple in its own pixel coordinates, so the tiles differ where they overlap.
std::vector<fs::path> utm_tiles(const std::string& name, double shift_px, bool disagree) {
  const fs::path dir = fvss::test::scratch_dir("truth_" + name + "_sources");
  std::vector<fs::path> out;
  for (int k = 0; k < 4; ++k) {
    fvss::test::RasterSpec spec;
    spec.width = spec.height = 300;
    const int east = k % 2, south = k / 2;
    spec.geotransform = {500000.0 + east * (8400.0 + shift_px * 30.0), 30.0, 0.0, 4600000.0 - south * 8400.0, 0.0, -30.0};
    const int dc = disagree ? 0 : east * 280, dr = disagree ? 0 : south * 280;
    out.push_back(dir / ("tile_" + std::to_string(k) + ".tif"));
    fvss::test::write_raster(out.back().string(), spec, [&](int c, int r) {
      const int gc = c + dc, gr = r + dr;
      return 100.0 + 0.05 * gc + 0.03 * gr + 3.0 * ((gc * 7 + gr * 13) % 5);
    });
  }
  return out;
}

TEST(SourceTruth, TilesOfOneGridHavePostsOnTheirSamples) {
  expect_mosaic_within_recorded_error("tiles_agree", utm_tiles("tiles_agree", 0, false), {"--max-error", "2", "--no-culture"},
                                      "posts on the source's samples");
  expect_mosaic_within_recorded_error("tiles_disagree", utm_tiles("tiles_disagree", 0, true),
                                      {"--max-error", "2", "--no-culture"}, "posts on the source's samples");
}

// Off the grid by a third of a pixel, the samples lie between the posts of a turned frame, and
// the rows along the data's edges meet nothing beyond them: the triangles between their
// samples are slivers 12 m steep within 2 cm (the build once refused such a tile).
TEST(SourceTruth, TilesOffOneGridAreMetAtTheirOwnPositions) {
  expect_mosaic_within_recorded_error("tiles_off_grid", utm_tiles("tiles_off_grid", 1.0 / 3.0, true),
                                      {"--max-error", "2", "--no-culture"}, "grids do not coincide");
}

TEST(SourceTruth, OneNoisyTileInAGivenFrame) {
  const auto tiles = utm_tiles("tile_framed", 0, false);
  expect_mosaic_within_recorded_error("tile_framed", {tiles.front()}, {"--max-error", "2", "--no-culture", "--frame", "41.5,123.2"},
                                      "the frame was given with --frame");
}

// A runway over a geographic source (SRTM-like: its samples lie between the posts). Inside the
// runway and its band the surface is the runway's by design; everywhere else the samples hold.
// The sampler tells the two apart by its own geometry: the runway's corners in the frame; a
// sample within the band plus one post of its outline is neither (the blend).
TEST(SourceTruth, ARunwayOverAGeographicSourceKeepsTheSamplesOutsideItsBand) {
  const fs::path dir = fvss::test::scratch_dir("truth_runway_geo");
  fvss::test::RasterSpec spec;
  spec.width = spec.height = 300;
  spec.crs = "EPSG:4326";
  spec.geotransform = {123.40, 1.0 / 1200, 0.0, 41.72, 0.0, -1.0 / 1200};  // 3 arc-seconds
  const fs::path dem = dir / "geo.tif";
  fvss::test::write_raster(dem.string(), spec,
                           [](int c, int r) { return 60.0 + 0.1 * c + 0.05 * r + 3.0 * ((c * 7 + r * 13) % 5); });
  const std::vector<std::array<double, 2>> corners{{123.4690, 41.6300}, {123.4710, 41.6290}, {123.5010, 41.6483}, {123.4990, 41.6493}};
  std::string ring;
  for (std::size_t k = 0; k <= corners.size(); ++k)
    ring += (k ? ", [" : "[") + std::to_string(corners[k % 4][0]) + ", " + std::to_string(corners[k % 4][1]) + "]";
  const fs::path features = dir / "runway.geojson";
  {
    std::FILE* f = std::fopen(features.c_str(), "w");
    ASSERT_NE(f, nullptr);
    std::fprintf(f, R"({"type": "FeatureCollection", "features": [{"type": "Feature", "properties": {"fvss_class": "runway",
 "elevation_m": 56.0}, "geometry": {"type": "Polygon", "coordinates": [[%s]]}}]})", ring.c_str());
    std::fclose(f);
  }
  const fs::path db_dir = dir / "db";
  const double band_m = 60;
  const auto built = fvss::test::run_process(kDb, {"build", dem.string(), "-o", db_dir.string(), "-q", "--max-error", "2", "--no-culture",
                                                   "--features", features.string(), "--feature-band", std::to_string(band_m)});
  ASSERT_EQ(built.exit_code, 0) << built.err;
  EXPECT_NE(built.out.find("geo.tif is on a geographic grid"), std::string::npos) << built.out;
  const auto checked = fvss::test::run_process(kDb, {"check", db_dir.string(), "--source", dem.string(), "--against", "both", "-q"});
  EXPECT_EQ(checked.exit_code, 0) << checked.out << checked.err;
  EXPECT_NE(checked.out.find("samples inside features and their bands"), std::string::npos) << checked.out;
  auto db = fvss::formats::Database::open(db_dir);
  ASSERT_TRUE(db.ok()) << db.error();
  const std::string frame = db->manifest().frame.proj_definition;
  // The runway's corners in the frame, with OGR.
  OGRSpatialReference geo, in_frame;
  geo.SetWellKnownGeogCS("WGS84");
  geo.SetAxisMappingStrategy(OAMS_TRADITIONAL_GIS_ORDER);
  in_frame.SetFromUserInput(frame.c_str());
  in_frame.SetAxisMappingStrategy(OAMS_TRADITIONAL_GIS_ORDER);
  std::unique_ptr<OGRCoordinateTransformation> ct(OGRCreateCoordinateTransformation(&geo, &in_frame));
  ASSERT_NE(ct, nullptr);
  std::vector<std::array<double, 2>> frame_corners;
  for (auto [lon, lat] : corners) {
    ASSERT_TRUE(ct->Transform(1, &lon, &lat));
    frame_corners.push_back({lon, lat});
  }
  // Signed distance from the convex runway's outline (negative inside).
  auto outside_m = [&](double x, double y) {
    double nearest = 1e300;
    int left = 0;
    for (std::size_t k = 0; k < 4; ++k) {
      const auto& a = frame_corners[k];
      const auto& b = frame_corners[(k + 1) % 4];
      const double ex = b[0] - a[0], ey = b[1] - a[1];
      const double t = std::clamp(((x - a[0]) * ex + (y - a[1]) * ey) / (ex * ex + ey * ey), 0.0, 1.0);
      nearest = std::min(nearest, std::hypot(x - a[0] - t * ex, y - a[1] - t * ey));
      left += ex * (y - a[1]) - ey * (x - a[0]) > 0 ? 1 : 0;
    }
    return left == 0 || left == 4 ? -nearest : nearest;
  };
  const double spacing = db->manifest().levels.back().post_spacing_m;
  std::vector<Sample> terrain, runway;
  for (const Sample& p : read_source(dem.string(), frame)) {
    const double d = outside_m(p.x, p.y);
    if (d > band_m + spacing) terrain.push_back(p);
    else if (d < -1) runway.push_back(p);
  }
  ASSERT_GT(runway.size(), 50u) << "samples well inside the runway";
  const auto levels = measure(*db, terrain);
  for (std::size_t l = 0; l < levels.size(); ++l) {
    EXPECT_GT(levels[l].measured, terrain.size() / 2) << "level " << l;
    EXPECT_EQ(levels[l].over, 0u) << "level " << l << ": worst excess " << levels[l].worst_excess_m << " m";
  }
  // Inside, the finest surface is the runway's level, whatever the samples under it say.
  const int finest = static_cast<int>(db->manifest().levels.size()) - 1;
  double worst = 0;
  for (const Sample& p : runway) {
    const auto& m = db->manifest();
    const double size = m.levels.back().tile_size_m;
    const fvss::formats::TileKey key{finest, static_cast<std::uint32_t>(std::floor((p.x - m.root_origin_x_m) / size)),
                                     static_cast<std::uint32_t>(std::floor((p.y - m.root_origin_y_m) / size))};
    auto tile = db->read_tile(key);
    ASSERT_TRUE(tile.ok()) << tile.error();
    const auto h = fvss::formats::TileHeightField(*tile).height_at(p.x, p.y);
    ASSERT_TRUE(h);
    worst = std::max(worst, std::abs(*h - 56.0));
  }
  EXPECT_LT(worst, 0.05) << "metres off the runway's 56 m";
}

TEST(SourceTruth, SaintHelensOnItsOwnPixels) {
  FVSS_SHARED_FILE_OR_SKIP(dem, "dem/usgsdem/SainteHelens.dem");
  expect_within_recorded_error("sainthelens", dem, {"--max-error", "1"});
}

TEST(SourceTruth, SaintHelensInALocalTransverseMercator) {
  FVSS_SHARED_FILE_OR_SKIP(dem, "dem/usgsdem/SainteHelens.dem");
  expect_within_recorded_error("sainthelens_tm", dem, {"--max-error", "1", "--frame", "46.187,-122.189"});
}

TEST(SourceTruth, OlindaUtm) {
  FVSS_SHARED_FILE_OR_SKIP(tif, "dem/geotiff/olinda_dem_utm25s.tif");
  expect_within_recorded_error("olinda", tif, {"--max-error", "0.5"});
}

TEST(SourceTruth, LuxembourgGeographic) {
  FVSS_SHARED_FILE_OR_SKIP(tif, "dem/geotiff/terra_elev_luxembourg.tif");
  expect_within_recorded_error("luxembourg", tif, {});
}

TEST(SourceTruth, ShenyangImgAndDemCrops) {
  FVSS_SHARED_FILE_OR_SKIP(img, "dem/shenyang/etopo5_shenyang_40-44N_120-126E.img");
  FVSS_SHARED_FILE_OR_SKIP(dem, "dem/shenyang/etopo5_shenyang_40-44N_120-126E.dem");
  expect_within_recorded_error("shenyang_img", img, {});
  expect_within_recorded_error("shenyang_dem", dem, {"--max-error", "20"});
}

TEST(SourceTruth, SrtmN10W110) {
  FVSS_SHARED_FILE_OR_SKIP(hgt, "dem/hgt/N10W110.hgt");
  expect_within_recorded_error("srtm", hgt, {"--max-error", "1"});
}

// The sampler can fail: St Helens meshed from its posts alone in a local transverse Mercator
// (the library's build of a surface without its files) records 1 m, and the 2125 m crest
// between neighbours at 2087 and 2084 m is 21 m above its surface.
TEST(SourceTruth, APostsOnlyDatabaseFailsTheSampler) {
  FVSS_SHARED_FILE_OR_SKIP(dem, "dem/usgsdem/SainteHelens.dem");
  const fs::path dir = fvss::test::scratch_dir("truth_posts_only") / "db";
  const fvss::Status built = fvss::test::build_posts_only(dem, dir, "46.187,-122.189", 1);
  ASSERT_TRUE(built.ok()) << built.error();
  auto db = fvss::formats::Database::open(dir);
  ASSERT_TRUE(db.ok()) << db.error();
  const auto levels = measure(*db, read_source(dem.string(), db->manifest().frame.proj_definition));
  ASSERT_EQ(levels.size(), 2u);
  EXPECT_GT(levels[1].over, 10000u);
  EXPECT_GT(levels[1].worst_excess_m, 15.0);
}

}  // namespace
