// fvss-db convert, as a user follows the paper: Shenyang .img -> USGS .dem -> DTED .ded, each
// output a valid build input that keeps the elevations; the other conversions a region needs
// (ETOPO5 without a CRS, UTM to DTED, Albers to USGS DEM); and nothing written on failure.
#include <gtest/gtest.h>
#include <ogr_spatialref.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <memory>

#include "pipeline/ingest/dted_cells.h"
#include "pipeline/ingest/open_surface.h"
#include "pipeline/ingest/raster_probe.h"
#include "tests/pipeline/test_rasters.h"
#include "tests/support/process.h"
#include "tests/support/shared_data.h"

using fvss::pipeline::GridWindow;
using fvss::pipeline::open_surface;
using fvss::pipeline::SurfaceOptions;
using fvss::test::run_process;

namespace {

namespace fs = std::filesystem;
constexpr const char* kShenyang = "dem/shenyang/etopo5_shenyang_40-44N_120-126E";

// `frame` empty: the build's own choice (a projected source's own projection, else a local one).
std::unique_ptr<fvss::pipeline::ElevationSurface> surface_of(const std::vector<std::string>& inputs,
                                                             const std::string& bounds, const std::string& frame = "") {
  SurfaceOptions o;
  o.inputs = inputs;
  o.frame = frame;
  o.bounds = fvss::pipeline::parse_bounds(bounds, "").value();
  auto s = open_surface(o);
  EXPECT_TRUE(s.ok()) << (s.ok() ? "" : s.error());
  return s.ok() ? std::move(s.value()) : nullptr;
}

// The surface at a geographic point.
float height_at(const fvss::pipeline::ElevationSurface& s, double lon, double lat) {
  OGRSpatialReference geo, frame;
  geo.SetWellKnownGeogCS("WGS84");
  geo.SetAxisMappingStrategy(OAMS_TRADITIONAL_GIS_ORDER);
  frame.SetFromUserInput(s.info().frame.proj_definition.c_str());
  std::unique_ptr<OGRCoordinateTransformation> ct(OGRCreateCoordinateTransformation(&geo, &frame));
  double x = lon, y = lat;
  EXPECT_TRUE(ct->Transform(1, &x, &y));
  auto g = s.sample(GridWindow{x, y, 1.0, 1, 1});
  EXPECT_TRUE(g.ok());
  return g.ok() ? g->at(0, 0) : NAN;
}

bool only(const fs::path& dir, std::size_t n) {
  return static_cast<std::size_t>(std::distance(fs::directory_iterator(dir), fs::directory_iterator())) == n;
}

}  // namespace

TEST(Convert, ThePapersChainKeepsTheElevations) {
  FVSS_SHARED_FILE_OR_SKIP(img, std::string(kShenyang) + ".img");
  const auto dir = fvss::test::scratch_dir("convert_chain");
  const std::string dem = (dir / "shenyang.dem").string(), ded = (dir / "shenyang.ded").string();
  auto r = run_process(FVSS_DB_EXE, {"convert", img.string(), dem});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  r = run_process(FVSS_DB_EXE, {"convert", dem, ded, "--bounds", "120,40,126,44"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(fvss::test::count_lines(r.out), 24) << "one DTED cell per degree of 40-44 N, 120-126 E:\n" << r.out;
  const auto cell = fvss::pipeline::probe_raster((dir / "shenyang_e123n41.ded").string());
  ASSERT_TRUE(cell.ok()) << cell.error();
  EXPECT_EQ(cell->driver, "DTED");
  EXPECT_EQ(cell->width_px, 121) << "5' source: DTED level 0 (30\" posts)";

  const std::string region = "121,40.5,125,43.5";
  auto from_img = surface_of({img.string()}, region);
  auto from_dem = surface_of({dem}, region);
  auto from_ded = surface_of({(dir / "*.ded").string()}, region);
  ASSERT_TRUE(from_img && from_dem && from_ded);
  // The region's box in the frame (a transverse Mercator) bulges past 121-125 E: all 24 cells.
  EXPECT_EQ(from_ded->info().sources.size(), 24u);
  const auto raw = fvss::test::read_samples(img.string(), 0, 0, 73, 49);
  for (int row = 7; row < 43; row += 5)
    for (int col = 13; col < 61; col += 5) {
      const double lon = 120.0 + col / 12.0, lat = 44.0 - row / 12.0;
      const float h = raw[row * 73 + col];
      // The .dem has the .img's grid and whole-metre values (ETOPO5 is whole metres): identical.
      EXPECT_EQ(height_at(*from_dem, lon, lat), height_at(*from_img, lon, lat)) << lon << "," << lat;
      // Every tenth DTED post is an original post, copied exactly (bilinear at a sample centre).
      // Sampling it back places the post within 1/64 DTED pixel: at most 1/64 of a 30" step,
      // itself a tenth of the 5' neighbour difference (under 400 m here): 0.7 m.
      EXPECT_NEAR(height_at(*from_ded, lon, lat), h, 0.7) << lon << "," << lat;
    }
}

TEST(Convert, Etopo5NeedsItsCrsAndThenMatchesTheShenyangCrop) {
  FVSS_SHARED_FILE_OR_SKIP(crop, std::string(kShenyang) + ".tif");
  const auto dir = fvss::test::scratch_dir("convert_etopo5");
  const std::string out = (dir / "crop.tif").string();
  const std::vector<std::string> args = {"convert", fvss::test::etopo5_path().string(), out, "--bounds",
                                         "119.9584,39.9584,126.0416,44.0416"};
  auto r = run_process(FVSS_DB_EXE, args);
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_EQ(fvss::test::count_lines(r.err), 1) << r.err;
  EXPECT_NE(r.err.find("--source-crs"), std::string::npos) << r.err;
  EXPECT_TRUE(only(dir, 0)) << "nothing written";
  auto with_crs = args;
  with_crs.insert(with_crs.end(), {"--source-crs", "EPSG:4326"});
  r = run_process(FVSS_DB_EXE, with_crs);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto got = fvss::pipeline::probe_raster(out), want = fvss::pipeline::probe_raster(crop.string());
  ASSERT_TRUE(got.ok() && want.ok());
  EXPECT_EQ(got->width_px, 73);
  EXPECT_EQ(got->height_px, 49);
  for (int k : {0, 1, 3, 5}) EXPECT_NEAR(got->geotransform[k], want->geotransform[k], 1e-7) << k;
  EXPECT_EQ(fvss::test::read_samples(out, 0, 0, 73, 49), fvss::test::read_samples(crop.string(), 0, 0, 73, 49));
}

TEST(Convert, UtmToDtedLevel2KeepsTheSurface) {
  FVSS_SHARED_FILE_OR_SKIP(dem, "dem/usgsdem/SainteHelens.dem");
  const auto dir = fvss::test::scratch_dir("convert_utm_dted");
  const std::string out = (dir / "helens.dt2").string();
  auto r = run_process(FVSS_DB_EXE, {"convert", dem.string(), out});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const std::string region = "-122.24,46.14,-122.14,46.24";
  // One frame for both, so the same posts are compared.
  auto a = surface_of({dem.string()}, region, "46.19,-122.19"), b = surface_of({out}, region, "46.19,-122.19");
  ASSERT_TRUE(a && b);
  const auto& i = a->info();
  auto ga = a->sample({i.data_min_x_m, i.data_min_y_m, 20.0, 300, 400});
  auto gb = b->sample({i.data_min_x_m, i.data_min_y_m, 20.0, 300, 400});
  ASSERT_TRUE(ga.ok() && gb.ok());
  double sum = 0, worst = 0;
  for (std::size_t k = 0; k < ga->heights_m.size(); ++k) {
    const double d = std::abs(double(ga->heights_m[k]) - gb->heights_m[k]);
    sum += d, worst = std::max(worst, d);
  }
  // Resampled twice (30 m UTM NAD27 -> 1" WGS 84 -> 20 m posts) and rounded to whole metres:
  // the error is the bilinear error of a 30 m grid, under a metre on average, and largest on
  // the crater's walls (700 m of relief in 1 km, about 20 m per post).
  EXPECT_LT(sum / ga->heights_m.size(), 1.0);
  EXPECT_LT(worst, 25.0);
}

TEST(Convert, AlbersHfaBecomesAGeographicUsgsDem) {
  FVSS_SHARED_FILE_OR_SKIP(img, "dem/hfa/misc/dem_azimuth50_pa.img");
  const auto dir = fvss::test::scratch_dir("convert_albers");
  const std::string out = (dir / "pa.dem").string();
  auto r = run_process(FVSS_DB_EXE, {"convert", img.string(), out});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto p = fvss::pipeline::probe_raster(out);
  ASSERT_TRUE(p.ok()) << p.error();
  EXPECT_EQ(p->driver, "USGSDEM");
  OGRSpatialReference srs;
  srs.importFromWkt(p->crs_wkt.c_str());
  EXPECT_TRUE(srs.IsGeographic()) << "USGS DEMs are geographic or UTM, not Albers";
  SurfaceOptions o;
  o.inputs = {out};
  auto s = open_surface(o);
  ASSERT_TRUE(s.ok()) << s.error();
  EXPECT_GE((*s)->info().min_height_m, 177.0);
  EXPECT_LE((*s)->info().max_height_m, 182.0);
}

TEST(Convert, BadInputsAndOutputsAreOneLineAndLeaveNothing) {
  FVSS_SHARED_FILE_OR_SKIP(img, std::string(kShenyang) + ".img");
  const auto dir = fvss::test::scratch_dir("convert_bad");
  { std::ofstream(dir / "notes.img") << "not a raster\n"; }
  struct Case {
    std::vector<std::string> args;
    const char* says;
  };
  const std::vector<Case> cases = {
      {{"convert", (dir / "notes.img").string(), (dir / "out.dem").string()}, "not a raster"},
      {{"convert", img.string(), (dir / "out.xyz").string()}, "unknown output format"},
      {{"convert", img.string(), "/nonexistent/out.dem"}, "does not exist"},
      {{"convert", img.string(), "/proc/out.dem"}, "cannot write"},
      {{"convert", img.string(), (dir / "out.tif").string(), "--bounds", "5,45,6,46"}, "outside"},
      {{"convert", img.string(), (dir / "out.tif").string(), "--bounds", "126,44,120,40"}, "west < east"},
  };
  for (const Case& c : cases) {
    const auto r = run_process(FVSS_DB_EXE, c.args);
    EXPECT_EQ(r.exit_code, 1) << c.says;
    EXPECT_EQ(fvss::test::count_lines(r.err), 1) << r.err;
    EXPECT_EQ(r.err.rfind("fvss-db: error: ", 0), 0u) << r.err;
    EXPECT_NE(r.err.find(c.says), std::string::npos) << r.err;
  }
  EXPECT_TRUE(only(dir, 1)) << "only the bad input remains: no output, no temporary";
}

TEST(Convert, DtedCellGridsFollowTheLatitudeZones) {
  // MIL-PRF-89020B: longitude posts thin out towards the poles (x1 below 50, x2 to 70, x3 to 75,
  // x4 to 80, x6 beyond), for every level; GDAL's writer checks the same rule.
  using fvss::pipeline::dted_columns;
  using fvss::pipeline::dted_rows;
  EXPECT_EQ(dted_rows(0), 121);
  EXPECT_EQ(dted_rows(1), 1201);
  EXPECT_EQ(dted_rows(2), 3601);
  EXPECT_EQ(dted_columns(1, 41), 1201);
  EXPECT_EQ(dted_columns(1, 49), 1201);
  EXPECT_EQ(dted_columns(1, 50), 601);
  EXPECT_EQ(dted_columns(1, 69), 601);
  EXPECT_EQ(dted_columns(1, 70), 401);
  EXPECT_EQ(dted_columns(1, 75), 301);
  EXPECT_EQ(dted_columns(1, 80), 201);
  EXPECT_EQ(dted_columns(2, -51), 1801);
  EXPECT_EQ(dted_columns(0, 85), 21);
}

TEST(Convert, HighLatitudeDtedCellHasHalfTheColumns) {
  const auto dir = fvss::test::scratch_dir("convert_dted_north");
  const std::string src = (dir / "norway.tif").string(), out = (dir / "norway.dt0").string();
  auto r = run_process(FVSS_DB_EXE, {"synth", "-o", src, "--size", "300", "--spacing", "150", "--centre", "60.5,10.5"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  r = run_process(FVSS_DB_EXE, {"convert", src, out, "--bounds", "10,60,11,61"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto p = fvss::pipeline::probe_raster(out);
  ASSERT_TRUE(p.ok()) << p.error();
  EXPECT_EQ(p->height_px, 121);
  EXPECT_EQ(p->width_px, 61) << "60 N: one longitude post every 60\" at level 0";
  auto s = surface_of({out}, "10.2,60.2,10.8,60.8");
  ASSERT_TRUE(s);
  auto t = surface_of({src}, "10.2,60.2,10.8,60.8");
  ASSERT_TRUE(t);
  // Level 0 posts are 0.5 x 0.9 km apart here against 150 m source samples: the DTED cell is a
  // smoothed copy; its mean height over the region agrees with the source's to a few metres.
  const auto& i = t->info();
  auto a = s->sample({i.data_min_x_m, i.data_min_y_m, 500, 60, 120});
  auto b = t->sample({i.data_min_x_m, i.data_min_y_m, 500, 60, 120});
  ASSERT_TRUE(a.ok() && b.ok());
  double da = 0, db = 0;
  for (std::size_t k = 0; k < a->heights_m.size(); ++k) da += a->heights_m[k], db += b->heights_m[k];
  EXPECT_NEAR(da / a->heights_m.size(), db / b->heights_m.size(), 5.0);
}
