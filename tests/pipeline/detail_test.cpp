// Fractal detail below a coarse source: it honours the source (every coarse value stays the mean
// of its cell), is reproducible from its seed, is the same whichever window asks, and is
// recorded as synthetic.
#include <gtest/gtest.h>

#include <cmath>

#include "pipeline/ingest/fractal_detail.h"
#include "pipeline/ingest/open_surface.h"
#include "tests/pipeline/test_rasters.h"
#include "tests/support/shared_data.h"

using fvss::pipeline::DetailParams;
using fvss::pipeline::DetailPlacement;
using fvss::pipeline::FractalDetail;
using fvss::pipeline::GridWindow;
using fvss::pipeline::open_surface;
using fvss::pipeline::PixelRect;
using fvss::pipeline::RectGrid;
using fvss::pipeline::SurfaceOptions;

namespace {

double hilly(int c, int r) { return 400.0 + 300.0 * std::sin(0.9 * c) * std::cos(0.7 * r) + 25.0 * ((c * 7 + r * 3) % 5); }

constexpr double kCoarseM = 960.0, kX0 = 500000.0, kY0 = 4600000.0;
constexpr int kCoarseN = 16;

std::filesystem::path coarse_dem(const std::string& name) {
  const auto dir = fvss::test::scratch_dir(name);
  fvss::test::RasterSpec spec;
  spec.width = spec.height = kCoarseN;
  spec.geotransform = {kX0, kCoarseM, 0, kY0, 0, -kCoarseM};
  write_raster((dir / "coarse.tif").string(), spec, hilly);
  return dir / "coarse.tif";
}

SurfaceOptions detailed(const std::filesystem::path& path, std::uint64_t seed) {
  SurfaceOptions o;
  o.inputs = {path.string()};
  o.frame = "EPSG:32651";
  o.detail.enabled = true;
  o.detail.spacing_m = 30.0;  // 960 / 2^5: five levels of subdivision, cells exactly 30 m
  o.detail.seed = seed;
  return o;
}

// Posts at the centres of the 30 m detail cells over the whole coarse raster.
const GridWindow kFinePosts{kX0 + 15.0, kY0 - kCoarseN * kCoarseM + 15.0, 30.0, kCoarseN * 32, kCoarseN * 32};

}  // namespace

TEST(FractalDetail, EveryCoarseValueStaysTheMeanOfItsCell) {
  const int w = 7, h = 5, m = 4;
  RectGrid<float> coarse;
  coarse.reset({0, 0, w, h});
  for (int r = 0; r < h; ++r)
    for (int c = 0; c < w; ++c) coarse.at(c, r) = static_cast<float>(hilly(c, r));
  FractalDetail detail({m, 42, 0.3, 0.8}, DetailPlacement{w, h, 100, 200, 0});
  const PixelRect all{0, 0, static_cast<long long>(w) << m, static_cast<long long>(h) << m};
  RectGrid<double> fine;
  detail.synthesize(coarse, all, fine);
  double spread = 0;
  for (int r = 0; r < h; ++r)
    for (int c = 0; c < w; ++c) {
      double sum = 0, lo = INFINITY, hi = -INFINITY;
      for (int dr = 0; dr < (1 << m); ++dr)
        for (int dc = 0; dc < (1 << m); ++dc) {
          const double v = fine.at((c << m) + dc, (r << m) + dr);
          sum += v, lo = std::min(lo, v), hi = std::max(hi, v);
        }
      // In exact arithmetic the mean is the coarse value; in doubles each of the 4 levels adds a
      // few roundings of ~1e-16 relative to heights of ~1e3 m: 1e-9 m is a wide margin.
      EXPECT_NEAR(sum / (1 << (2 * m)), coarse.at(c, r), 1e-9) << c << "," << r;
      spread = std::max(spread, hi - lo);
    }
  EXPECT_GT(spread, 10.0) << "the detail must add relief, not only the smooth correction";
}

TEST(FractalDetail, TheSurfaceKeepsEachSourceValueAsItsCellMean) {
  const auto path = coarse_dem("detail_mean");
  auto s = open_surface(detailed(path, 7));
  ASSERT_TRUE(s.ok()) << s.error();
  const auto& info = (*s)->info();
  EXPECT_TRUE(info.synthetic_detail);
  // Measured through PROJ (an identity here) by finite differences: 1e-9 relative.
  EXPECT_NEAR(info.detail_spacing_m, 30.0, 1e-6);
  EXPECT_NEAR(info.native_spacing_m, kCoarseM, 1e-6);
  auto g = (*s)->sample(kFinePosts);
  ASSERT_TRUE(g.ok()) << g.error();
  for (int r = 0; r < kCoarseN; ++r)
    for (int c = 0; c < kCoarseN; ++c) {
      double sum = 0;
      for (int j = 0; j < 32; ++j)
        for (int i = 0; i < 32; ++i) sum += g->at(c * 32 + i, (kCoarseN - 1 - r) * 32 + j);
      // Posts sit on detail cell centres (the frame is the source's CRS), so each post is a cell
      // value rounded to float: 0.5 ulp, 3e-5 m at 700 m; a mean of 1024 of them errs less.
      EXPECT_NEAR(sum / 1024.0, static_cast<float>(hilly(c, r)), 1e-4) << c << "," << r;
    }
}

TEST(FractalDetail, ReproducibleFromItsSeedAndDifferentAcrossSeeds) {
  const auto path = coarse_dem("detail_seed");
  auto a = open_surface(detailed(path, 7)), b = open_surface(detailed(path, 7)), c = open_surface(detailed(path, 8));
  ASSERT_TRUE(a.ok() && b.ok() && c.ok());
  auto ga = (*a)->sample(kFinePosts), gb = (*b)->sample(kFinePosts), gc = (*c)->sample(kFinePosts);
  ASSERT_TRUE(ga.ok() && gb.ok() && gc.ok());
  EXPECT_EQ(ga->heights_m, gb->heights_m);
  std::size_t differ = 0;
  for (std::size_t k = 0; k < ga->heights_m.size(); ++k) differ += ga->heights_m[k] != gc->heights_m[k];
  EXPECT_GT(differ, ga->heights_m.size() * 9 / 10);
}

TEST(FractalDetail, WindowsInPiecesGiveTheSameValues) {
  const auto path = coarse_dem("detail_pieces");
  auto s = open_surface(detailed(path, 3));
  ASSERT_TRUE(s.ok());
  // 13 m posts (not aligned with anything), a window and its four overlapping quarters.
  const double sp = 13.0, x0 = kX0 + 1234.5, y0 = kY0 - 14000.0;
  const int n = 700, half = 350;
  auto whole = (*s)->sample({x0, y0, sp, n, n});
  ASSERT_TRUE(whole.ok());
  for (int b = 0; b < 2; ++b)
    for (int a = 0; a < 2; ++a) {
      auto piece = (*s)->sample({x0 + a * half * sp, y0 + b * half * sp, sp, half + 1 - a, half + 1 - b});
      ASSERT_TRUE(piece.ok());
      for (int j = 0; j < piece->window.rows; ++j)
        for (int i = 0; i < piece->window.columns; ++i)
          ASSERT_EQ(piece->at(i, j), whole->at(a * half + i, b * half + j)) << a << b << " " << i << "," << j;
    }
  // A sparse window (posts 40 detail cells apart) agrees with the dense one where they meet.
  auto sparse = (*s)->sample({x0, y0, sp * 50, n / 50, n / 50});
  ASSERT_TRUE(sparse.ok());
  for (int j = 0; j < n / 50; ++j)
    for (int i = 0; i < n / 50; ++i) ASSERT_EQ(sparse->at(i, j), whole->at(i * 50, j * 50));
}

TEST(FractalDetail, ShenyangFromEtopo5At30Metres) {
  SurfaceOptions o;
  o.inputs = {fvss::test::etopo5_path().string()};
  o.source_crs = "EPSG:4326";
  o.bounds = fvss::pipeline::parse_bounds("123.0,41.5,123.8,42.1", "").value();
  o.detail.enabled = true;
  auto s = open_surface(o);
  ASSERT_TRUE(s.ok()) << s.error();
  const auto& info = (*s)->info();
  EXPECT_TRUE(info.synthetic_detail);
  // ~8 km cells halved 9 times: 15.7 m, the first size at or below the 30 m asked.
  EXPECT_LE(info.detail_spacing_m, 30.0);
  EXPECT_GT(info.detail_spacing_m, 15.0);
  const auto relief = [&](double x, double y) {
    auto g = (*s)->sample({x - 3000, y - 3000, 30, 201, 201});
    EXPECT_TRUE(g.ok());
    double lo = INFINITY, hi = -INFINITY;
    for (float h : g->heights_m) lo = std::min<double>(lo, h), hi = std::max<double>(hi, h);
    return hi - lo;
  };
  // Shenyang itself is on the Liao plain, flat at 91 m in ETOPO5 for 30 km around; the hills
  // start 20 km east. A 6 km square gets gentle relief on the plain and more in the hills.
  const double plain = relief(0, 0), hills = relief(30000, 10000);
  EXPECT_GT(plain, 2.0) << "not a bilinear plane";
  EXPECT_LT(plain, 40.0);
  EXPECT_GT(hills, 2 * plain);
}
