// fvss-db synth: fractal DEMs of the size and format asked, reproducible from the seed, the
// same terrain in every format, readable by the build; absurd requests refused in one line.
#include <gtest/gtest.h>
#include <ogr_spatialref.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <iterator>

#include "pipeline/ingest/open_surface.h"
#include "pipeline/ingest/raster_probe.h"
#include "tests/pipeline/test_rasters.h"
#include "tests/support/process.h"
#include "tests/support/shared_data.h"

using fvss::test::run_process;

namespace {

namespace fs = std::filesystem;

std::string bytes_of(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

void synth(const fs::path& out, int size, int seed, const std::vector<std::string>& extra = {}) {
  std::vector<std::string> args = {"synth", "-o", out.string(), "--size", std::to_string(size), "--seed", std::to_string(seed)};
  args.insert(args.end(), extra.begin(), extra.end());
  const auto r = run_process(FVSS_DB_EXE, args);
  ASSERT_EQ(r.exit_code, 0) << r.err;
}

}  // namespace

TEST(Synth, SizesAndFormatsAsAsked) {
  const auto dir = fvss::test::scratch_dir("synth_formats");
  synth(dir / "a.tif", 301, 5);
  synth(dir / "a.img", 301, 5);
  synth(dir / "a.dem", 301, 5);
  synth(dir / "b.dat", 64, 5, {"--format", "HFA"});
  const auto tif = fvss::test::read_samples((dir / "a.tif").string(), 0, 0, 301, 301);
  for (const auto& [name, driver] : {std::pair{"a.tif", "GTiff"}, std::pair{"a.img", "HFA"}, std::pair{"a.dem", "USGSDEM"}}) {
    const auto p = fvss::pipeline::probe_raster((dir / name).string());
    ASSERT_TRUE(p.ok()) << p.error();
    EXPECT_EQ(p->driver, driver);
    EXPECT_EQ(p->width_px, 301);
    EXPECT_EQ(p->height_px, 301);
    EXPECT_NEAR(p->geotransform[1], 30.0, 1e-9);
    OGRSpatialReference srs;
    srs.importFromWkt(p->crs_wkt.c_str());
    int north = 0;
    EXPECT_EQ(srs.GetUTMZone(&north), 51) << "Shenyang's zone by default";
    EXPECT_TRUE(north);
    const auto v = fvss::test::read_samples((dir / name).string(), 0, 0, 301, 301);
    double worst = 0;
    for (std::size_t k = 0; k < v.size(); ++k) worst = std::max(worst, std::abs(double(v[k]) - tif[k]));
    // The same terrain in every format: Float32 in GeoTIFF and HFA, whole metres in a USGS DEM.
    EXPECT_LE(worst, std::string(driver) == "USGSDEM" ? 0.5 : 0.0) << name;
    fvss::pipeline::SurfaceOptions o;
    o.inputs = {(dir / name).string()};
    auto s = fvss::pipeline::open_surface(o);
    EXPECT_TRUE(s.ok()) << name << ": " << (s.ok() ? "" : s.error());
  }
  EXPECT_EQ(fvss::pipeline::probe_raster((dir / "b.dat").string())->driver, "HFA");
}

TEST(Synth, TheSeedDecides) {
  const auto dir = fvss::test::scratch_dir("synth_seed");
  synth(dir / "a.tif", 200, 11);
  synth(dir / "b.tif", 200, 11);
  synth(dir / "c.tif", 200, 12);
  EXPECT_EQ(bytes_of(dir / "a.tif"), bytes_of(dir / "b.tif")) << "byte-identical files from one seed";
  const auto a = fvss::test::read_samples((dir / "a.tif").string(), 0, 0, 200, 200);
  const auto c = fvss::test::read_samples((dir / "c.tif").string(), 0, 0, 200, 200);
  std::size_t differ = 0;
  double lo = INFINITY, hi = -INFINITY;
  for (std::size_t k = 0; k < a.size(); ++k) {
    differ += a[k] != c[k];
    lo = std::min<double>(lo, a[k]), hi = std::max<double>(hi, a[k]);
  }
  EXPECT_GT(differ, a.size() * 9 / 10);
  EXPECT_GT(hi - lo, 50.0) << "6 km of fractal terrain has relief";
}

TEST(Synth, AbsurdRequestsAreOneLineAndLeaveNothing) {
  const auto dir = fvss::test::scratch_dir("synth_bad");
  const std::string out = (dir / "x.tif").string();
  const std::vector<std::pair<std::vector<std::string>, const char*>> cases = {
      {{"synth", "-o", out, "--size", "10000000"}, "out of range"},
      {{"synth", "-o", out, "--size", "1"}, "out of range"},
      {{"synth", "-o", (dir / "x.dem").string(), "--size", "20000"}, "too large for a USGS DEM"},
      {{"synth", "-o", out, "--size", "64", "--format", "PNG"}, "not one of"},
      {{"synth", "-o", (dir / "x.xyz").string(), "--size", "64"}, "cannot tell the format"},
      {{"synth", "-o", "/proc/x.tif", "--size", "64"}, "cannot write"},
      {{"synth", "-o", out, "--size", "64", "--spacing", "-3"}, "--spacing"},
  };
  for (const auto& [args, says] : cases) {
    const auto r = run_process(FVSS_DB_EXE, args);
    EXPECT_NE(r.exit_code, 0) << says;
    EXPECT_EQ(fvss::test::count_lines(r.err), 1) << r.err;
    EXPECT_NE(r.err.find(says), std::string::npos) << r.err;
  }
  EXPECT_TRUE(fs::is_empty(dir));
}
