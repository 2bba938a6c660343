// The vector features' reader (pipeline/ingest/feature_reader.h): the shipped Shenyang Taoxian
// file lands in the demo's frame where our own transverse Mercator (formats::GeoFrame, Karney's
// series, not PROJ) puts the published thresholds, with OurAirports' length and width; bad
// files are one line naming the file, the feature and the fault.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>

#include "formats/geo_frame.h"
#include "pipeline/ingest/feature_reader.h"
#include "pipeline/ingest/local_frame.h"
#include "tests/support/shared_data.h"

namespace fvss::pipeline {
namespace {

const formats::Frame kDemoFrame = local_tmerc_frame(41.8, 123.55);  // the Shenyang demo database's

double distance(const formats::FramePoint& a, const formats::FramePoint& b) { return std::hypot(a.x_m - b.x_m, a.y_m - b.y_m); }

TEST(FeatureReader, ShenyangTaoxianLandsWhereItsPublishedThresholdsAre) {
  auto set = read_features(std::string(FVSS_SOURCE_DIR) + "/data/features/shenyang_zytx.geojson", std::nullopt, kDemoFrame);
  ASSERT_TRUE(set.ok()) << set.error();
  ASSERT_EQ(set->features.size(), 6u);
  const Feature& runway = set->features[0];
  ASSERT_EQ(runway.kind, FeatureClass::kRunway);
  ASSERT_EQ(runway.polygon.size(), 1u);
  const Ring& r = runway.polygon[0];
  ASSERT_EQ(r.size(), 4u) << "the closing point is dropped";
  // Counter-clockwise outer ring: positive area, 3200 m x 45 m (OurAirports: 10,499 ft x 148 ft).
  double twice_area = 0;
  for (std::size_t i = 0; i < r.size(); ++i)
    twice_area += r[i].x_m * r[(i + 1) % 4].y_m - r[(i + 1) % 4].x_m * r[i].y_m;
  EXPECT_NEAR(0.5 * twice_area, 3200.5 * 45, 3200 * 0.5);
  EXPECT_NEAR(distance(r[0], r[1]), 3200.5, 1.0);
  EXPECT_NEAR(distance(r[1], r[2]), 45.0, 0.1);
  // The profile: threshold 06 at 52.1 m, 24 at 60.0 m, each at the middle of a short edge, and
  // where GeoFrame puts OurAirports' coordinates (PROJ placed the file; GeoFrame is our own).
  ASSERT_EQ(runway.profile.size(), 2u);
  EXPECT_DOUBLE_EQ(runway.profile[0].elevation_m, 52.1);
  EXPECT_DOUBLE_EQ(runway.profile[1].elevation_m, 60.0);
  const formats::GeoFrame geo(kDemoFrame);
  const formats::FramePoint t06 = geo.forward({41.630402, 123.469002});
  const formats::FramePoint t24 = geo.forward({41.649300, 123.498001});
  EXPECT_LT(distance(runway.profile[0].at, t06), 0.001);
  EXPECT_LT(distance(runway.profile[1].at, t24), 0.001);
  const auto mid = [](const formats::FramePoint& a, const formats::FramePoint& b) {
    return formats::FramePoint{0.5 * (a.x_m + b.x_m), 0.5 * (a.y_m + b.y_m)};
  };
  EXPECT_LT(std::min(distance(mid(r[3], r[0]), t06), distance(mid(r[1], r[2]), t06)), 0.5);
  EXPECT_LT(std::min(distance(mid(r[3], r[0]), t24), distance(mid(r[1], r[2]), t24)), 0.5);
  EXPECT_NEAR(t06.y_m, -18970, 200) << "about 19 km south of the demo's centre";
  const Feature& river = set->features.back();
  EXPECT_EQ(river.kind, FeatureClass::kRiver);
  EXPECT_EQ(river.line.size(), 5u);
  EXPECT_EQ(river.width_m, 300.0);
  // Widened into its water: about 300 m times its length, the ends rounded.
  ASSERT_EQ(river.polygon.size(), 1u);
  double length = 0, twice = 0;
  for (std::size_t i = 1; i < river.line.size(); ++i) length += distance(river.line[i - 1], river.line[i]);
  const Ring& w = river.polygon[0];
  for (std::size_t i = 0; i < w.size(); ++i)
    twice += w[i].x_m * w[(i + 1) % w.size()].y_m - w[(i + 1) % w.size()].x_m * w[i].y_m;
  EXPECT_NEAR(0.5 * twice, 300.0 * length + 3.14159 * 150 * 150, 0.01 * 300.0 * length);
}

class BadFeatures : public ::testing::Test {
 protected:
  std::string write(const std::string& name, const std::string& text) {
    const auto dir = test::scratch_dir(std::string("features_") +
                                       ::testing::UnitTest::GetInstance()->current_test_info()->name());
    const std::string path = (dir / name).string();
    std::ofstream(path) << text;
    return path;
  }
  std::string geojson(const std::string& properties, const std::string& geometry) {
    return write("f.geojson", R"({"type": "FeatureCollection", "features": [{"type": "Feature", "properties": )" +
                                  properties + R"(, "geometry": )" + geometry + "}]}");
  }
  std::string refused(const std::string& path, const std::optional<std::string>& crs = std::nullopt) {
    auto set = read_features(path, crs, kDemoFrame);
    EXPECT_FALSE(set.ok());
    if (set.ok()) return "";
    EXPECT_EQ(set.error().find('\n'), std::string::npos) << "one line";
    EXPECT_EQ(set.error().rfind(path, 0), 0u) << "it starts with the file: " << set.error();
    return set.error();
  }
  const std::string square_ = R"({"type": "Polygon", "coordinates": [[[123.5, 41.7], [123.51, 41.7], [123.51, 41.71], [123.5, 41.71], [123.5, 41.7]]]})";
};

TEST_F(BadFeatures, EachFaultIsOneLineNamingTheFeature) {
  const std::string bowtie = R"({"type": "Polygon", "coordinates": [[[123.5, 41.7], [123.51, 41.71], [123.51, 41.7], [123.5, 41.71], [123.5, 41.7]]]})";
  EXPECT_NE(refused(geojson(R"({"fvss_class": "lake", "name": "L"})", square_)).find("feature 'L' unknown fvss_class 'lake'"),
            std::string::npos);
  EXPECT_NE(refused(geojson(R"({"name": "N"})", square_)).find("has no fvss_class"), std::string::npos);
  EXPECT_NE(refused(geojson(R"({"fvss_class": "apron", "name": "X"})", bowtie)).find("'X' has an invalid geometry"),
            std::string::npos);
  const std::string line = R"({"type": "LineString", "coordinates": [[123.5, 41.7], [123.6, 41.75]]})";
  EXPECT_NE(refused(geojson(R"({"fvss_class": "river", "name": "R"})", line)).find("river line without width_m"),
            std::string::npos);
  EXPECT_NE(refused(geojson(R"({"fvss_class": "runway", "name": "W"})", line)).find("is a line; a runway is a polygon"),
            std::string::npos);
  EXPECT_NE(refused(geojson(R"({"fvss_class": "shore", "name": "S"})", square_)).find("is a polygon; a shore is a line"),
            std::string::npos);
  EXPECT_NE(refused(geojson(R"({"fvss_class": "runway", "name": "F", "elevation_m": 17100})", square_))
                .find("feet given as metres?"),
            std::string::npos);
  EXPECT_NE(refused(geojson(R"({"fvss_class": "runway", "name": "P", "profile": [[123.5, 41.7, 52]]})", square_))
                .find("profile must be two or more points"),
            std::string::npos);
  EXPECT_NE(refused(geojson(R"({"fvss_class": "water", "name": "Q", "elevation_m": "high"})", square_))
                .find("elevation_m is not a number"),
            std::string::npos);
  EXPECT_NE(refused(write("empty.geojson", R"({"type": "FeatureCollection", "features": []})")).find("no features"),
            std::string::npos);
  EXPECT_NE(refused(write("text.geojson", "this is not a vector file")).find("not a vector file OGR reads"),
            std::string::npos);
}

TEST_F(BadFeatures, AFileWithoutACrsNeedsOneAndAnUnknownCrsIsRefused) {
  const std::string csv = write("apron.csv", "WKT,fvss_class,name\n"
                                             "\"POLYGON ((123.5 41.7,123.51 41.7,123.51 41.71,123.5 41.71,123.5 41.7))\",apron,A\n");
  EXPECT_NE(refused(csv).find("has no coordinate reference system"), std::string::npos);
  auto given = read_features(csv, std::string("EPSG:4326"), kDemoFrame);
  ASSERT_TRUE(given.ok()) << given.error();
  ASSERT_EQ(given->features.size(), 1u);
  EXPECT_EQ(given->features[0].kind, FeatureClass::kApron);
  auto unknown = read_features(csv, std::string("EPSG:999999"), kDemoFrame);
  ASSERT_FALSE(unknown.ok());
  EXPECT_NE(unknown.error().find("features CRS"), std::string::npos) << unknown.error();
}

}  // namespace
}  // namespace fvss::pipeline
