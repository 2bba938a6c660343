// The frame that puts posts on a projected source's samples (pipeline/ingest/aligned_frame.h):
// which sources get it and why the others do not, and that the runtime's placement of
// latitudes and longitudes in it (formats::GeoFrame with the fitted rotation and scale) agrees
// with PROJ over the whole of St Helens.
#include <gtest/gtest.h>

#include <ogr_spatialref.h>

#include <memory>

#include "formats/geo_frame.h"
#include "pipeline/ingest/aligned_frame.h"
#include "pipeline/ingest/gdal_session.h"
#include "pipeline/ingest/local_frame.h"
#include "tests/support/shared_data.h"

namespace {

using fvss::pipeline::aligned_frame;
using fvss::pipeline::CrsTransforms;
using fvss::pipeline::SourceGeoref;

SourceGeoref describe(const std::string& path) {
  auto ds = fvss::pipeline::open_raster(path);
  EXPECT_TRUE(ds.ok()) << ds.error();
  auto g = fvss::pipeline::describe_source(**ds, path, "");
  EXPECT_TRUE(g.ok()) << g.error();
  return *g;
}

TEST(AlignedFrame, StHelensPostsAreItsSamplesAndTheRuntimePlacesLatLonWithinAMetre) {
  FVSS_SHARED_FILE_OR_SKIP(dem, "dem/usgsdem/SainteHelens.dem");
  const SourceGeoref g = describe(dem.string());
  CrsTransforms transforms;
  std::string why;
  auto a = aligned_frame({g}, {}, transforms, &why);
  ASSERT_TRUE(a) << why;
  EXPECT_EQ(a->spacing_m, 30.0);
  // Sample (c, r) of the source lands on the frame point (i, j) * 30 m.
  OGRSpatialReference src, frame;
  src.importFromWkt(g.crs_wkt.c_str());
  src.SetAxisMappingStrategy(OAMS_TRADITIONAL_GIS_ORDER);
  frame.SetFromUserInput(a->frame.proj_definition.c_str());
  frame.SetAxisMappingStrategy(OAMS_TRADITIONAL_GIS_ORDER);
  auto to_frame = transforms.between(src, frame);
  ASSERT_TRUE(to_frame.ok());
  for (const auto& [c, r] : {std::pair{0, 0}, {326, 467}, {163, 234}, {17, 400}}) {
    double x = g.geotransform[0] + (c + 0.5) * g.geotransform[1], y = g.geotransform[3] + (r + 0.5) * g.geotransform[5];
    ASSERT_TRUE((*to_frame)->Transform(1, &x, &y));
    EXPECT_NEAR(x / 30.0, std::round(x / 30.0), 1e-6) << c << "," << r;
    EXPECT_NEAR(y / 30.0, std::round(y / 30.0), 1e-6) << c << "," << r;
  }
  // The runtime's placement against PROJ, over the source's extent (10 x 14 km).
  OGRSpatialReference wgs84;
  wgs84.SetWellKnownGeogCS("WGS84");
  wgs84.SetAxisMappingStrategy(OAMS_TRADITIONAL_GIS_ORDER);
  auto to_geo = transforms.between(frame, wgs84);
  ASSERT_TRUE(to_geo.ok());
  const fvss::formats::GeoFrame runtime(a->frame);
  double worst = 0;
  for (double fx = -5000; fx <= 5000; fx += 2500)
    for (double fy = -7000; fy <= 7000; fy += 3500) {
      double lon = fx, lat = fy;
      ASSERT_TRUE((*to_geo)->Transform(1, &lon, &lat));
      const auto p = runtime.forward({lat, lon});
      worst = std::max(worst, std::hypot(p.x_m - fx, p.y_m - fy));
      const auto back = runtime.inverse({fx, fy});
      EXPECT_NEAR(back.latitude_deg, lat, 1e-5);
      EXPECT_NEAR(back.longitude_deg, lon, 1e-5);
    }
  EXPECT_LT(worst, 1.0) << "metres, the projections' second-order difference";
}

TEST(AlignedFrame, SaysWhyPostsCannotFallOnTheSamples) {
  FVSS_SHARED_FILE_OR_SKIP(hgt, "dem/hgt/N10W110.hgt");
  FVSS_SHARED_FILE_OR_SKIP(dem, "dem/usgsdem/SainteHelens.dem");
  CrsTransforms transforms;
  std::string why;
  EXPECT_FALSE(aligned_frame({describe(hgt.string())}, {}, transforms, &why));
  EXPECT_NE(why.find("is on a geographic grid"), std::string::npos) << why;
  const SourceGeoref sh = describe(dem.string());
  SourceGeoref neighbour = sh;  // the next tile of the product: whole pixels east
  neighbour.geotransform[0] += 300 * 30.0;
  EXPECT_TRUE(aligned_frame({sh, neighbour}, {}, transforms, &why)) << why;
  SourceGeoref off_grid = neighbour;
  off_grid.geotransform[0] += 10.0;
  EXPECT_FALSE(aligned_frame({sh, off_grid}, {}, transforms, &why));
  EXPECT_NE(why.find("are not on"), std::string::npos) << why;
  SourceGeoref finer = neighbour;
  finer.geotransform[1] = 10.0, finer.geotransform[5] = -10.0;
  EXPECT_FALSE(aligned_frame({sh, finer}, {}, transforms, &why));
  EXPECT_NE(why.find("another pixel size"), std::string::npos) << why;
  SourceGeoref elsewhere = neighbour;
  OGRSpatialReference utm11;
  utm11.importFromEPSG(32611);
  char* wkt = nullptr;
  utm11.exportToWkt(&wkt);
  elsewhere.crs_wkt = wkt;
  CPLFree(wkt);
  EXPECT_FALSE(aligned_frame({sh, elsewhere}, {}, transforms, &why));
  EXPECT_NE(why.find("another CRS"), std::string::npos) << why;
  fvss::pipeline::SurfaceOptions detail;
  detail.detail.enabled = true;
  EXPECT_FALSE(aligned_frame({sh}, detail, transforms, &why));
  EXPECT_NE(why.find("--detail"), std::string::npos) << why;
  SourceGeoref stretched = sh;
  stretched.geotransform[5] = -20.0;
  EXPECT_FALSE(aligned_frame({stretched}, {}, transforms, &why));
  EXPECT_NE(why.find("not square"), std::string::npos) << why;
}

}  // namespace
