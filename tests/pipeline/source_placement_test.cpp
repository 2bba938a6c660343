// The build places source samples in the frame through PROJ at a lattice of nodes and bilinear
// in between (SourcePoints::Placement::kInterpolated); check --source places every one with
// PROJ. On real sources, through a datum change, a projection change and a geographic grid,
// the two give the same samples, each within kMaxPlacementErrorM of PROJ's position: St Helens
// resampled to 2.4 m pixels (as the bench's 4096 x 4096 input) is interpolated; sources of 30 m
// pixels and more fall back to PROJ for every sample.
#include <gdal_utils.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>

#include "pipeline/truth/source_points.h"
#include "tests/support/shared_data.h"

namespace {

using fvss::pipeline::truth::FrameRect;
using fvss::pipeline::truth::kMaxPlacementErrorM;
using fvss::pipeline::truth::SourcePoints;

// A local transverse Mercator on WGS-84 at (lat, lon), as the build's default frame.
fvss::formats::Frame local_frame(double lat, double lon) {
  fvss::formats::Frame f;
  f.origin_latitude_deg = lat;
  f.origin_longitude_deg = lon;
  f.proj_definition = "+proj=tmerc +lat_0=" + std::to_string(lat) + " +lon_0=" + std::to_string(lon) +
                      " +k=1 +x_0=0 +y_0=0 +datum=WGS84 +units=m";
  return f;
}

// Returns the largest distance between the two placements.
double expect_same_placement(const std::string& path, const fvss::formats::Frame& frame, double half_size_m) {
  auto points = SourcePoints::open({{path}, ""}, frame);
  EXPECT_TRUE(points) << points.error();
  if (!points) return -1;
  const FrameRect everywhere{-half_size_m, -half_size_m, half_size_m, half_size_m};
  auto exact = (*points)->in_rect(everywhere, SourcePoints::Placement::kExact);
  auto interpolated = (*points)->in_rect(everywhere, SourcePoints::Placement::kInterpolated);
  EXPECT_TRUE(exact && interpolated);
  if (!exact || !interpolated) return -1;
  EXPECT_GT(exact->points.size(), 4000u);
  EXPECT_EQ(exact->points.size(), interpolated->points.size());
  if (exact->points.size() != interpolated->points.size()) return -1;
  double worst = 0;
  for (std::size_t k = 0; k < exact->points.size(); ++k) {
    const auto& a = exact->points[k];
    const auto& b = interpolated->points[k];
    EXPECT_EQ(a.z_m, b.z_m) << "the same sample, in the same order";
    worst = std::max(worst, std::hypot(a.x_m - b.x_m, a.y_m - b.y_m));
  }
  EXPECT_LE(worst, kMaxPlacementErrorM);
  std::printf("%s: %zu samples, interpolated placement within %.3g m of PROJ\n", path.c_str(), exact->points.size(), worst);
  return worst;
}

// St Helens cubic-resampled to 2.4 m pixels over 1.2 x 1.2 km around the crater, in its own
// CRS (NAD27 UTM 10N), as the bench's input is.
std::string fine_saint_helens(const std::string& source) {
  const std::string out = fvss::test::scratch_dir("source_placement").string() + "/helens_2.4m.tif";
  GDALAllRegister();
  GDALDatasetH src = GDALOpen(source.c_str(), GA_ReadOnly);
  if (!src) return "";
  const char* args[] = {"-r", "cubic", "-ot", "Float32", "-tr", "2.4", "2.4", "-te", "561800", "5116600", "563000",
                        "5117800", "-of", "GTiff", nullptr};
  GDALWarpAppOptions* options = GDALWarpAppOptionsNew(const_cast<char**>(args), nullptr);
  int usage_error = 0;
  GDALDatasetH warped = GDALWarp(out.c_str(), nullptr, 1, &src, options, &usage_error);
  GDALWarpAppOptionsFree(options);
  GDALClose(src);
  if (!warped) return "";
  GDALClose(warped);
  return out;
}

TEST(SourcePlacement, FinePixelsAreInterpolatedWithinAMicrometreOfProj) {
  FVSS_SHARED_FILE_OR_SKIP(dem, "dem/usgsdem/SainteHelens.dem");
  const std::string fine = fine_saint_helens(dem.string());
  ASSERT_FALSE(fine.empty()) << "gdalwarp failed";
  const double worst = expect_same_placement(fine, local_frame(46.2, -122.19), 20000);
  EXPECT_GT(worst, 0) << "interpolated, not placed by PROJ sample by sample";
}

TEST(SourcePlacement, ThirtyMetrePixelsArePlacedByProj) {
  FVSS_SHARED_FILE_OR_SKIP(dem, "dem/usgsdem/SainteHelens.dem");
  EXPECT_EQ(expect_same_placement(dem.string(), local_frame(46.187, -122.189), 20000), 0);
}

TEST(SourcePlacement, LuxembourgGeographicIntoATransverseMercator) {
  FVSS_SHARED_FILE_OR_SKIP(dem, "dem/geotiff/terra_elev_luxembourg.tif");
  EXPECT_EQ(expect_same_placement(dem.string(), local_frame(49.8, 6.1), 200000), 0);
}

TEST(SourcePlacement, OlindaUtmSouthIntoATransverseMercator) {
  FVSS_SHARED_FILE_OR_SKIP(dem, "dem/geotiff/olinda_dem_utm25s.tif");
  EXPECT_EQ(expect_same_placement(dem.string(), local_frame(-8.0, -34.85), 50000), 0);
}

}  // namespace
