#include "tests/formats/manifest_fixtures.h"

namespace fvss::test {

formats::Manifest sample_manifest() {
  formats::Manifest m;
  m.name = "Shenyang \xe6\xb2\x88\xe9\x98\xb3 (test)";
  m.frame.origin_latitude_deg = 41.8;
  m.frame.origin_longitude_deg = 123.4;
  m.frame.proj_definition = "+proj=tmerc +lat_0=41.8 +lon_0=123.4 +k=1 +x_0=0 +y_0=0 +datum=WGS84 +units=m";
  m.root_origin_x_m = -30720.5;
  m.root_origin_y_m = -30720.25;
  m.root_size_m = 61440;
  m.posts_per_side = 257;
  m.data_min_x_m = -30000.125;
  m.data_min_y_m = -29000;
  m.data_max_x_m = 30000.1;
  m.data_max_y_m = 29999.9;
  m.min_height_m = 12.5;
  m.max_height_m = 870.75;
  for (int level = 0; level < 3; ++level) {
    formats::LevelInfo info;
    info.level = level;
    info.error_budget_m = 4.0 / (1 << level);
    info.tile_size_m = m.root_size_m / (1 << level);
    info.post_spacing_m = info.tile_size_m / 256;
    info.tile_count = std::uint64_t{1} << (2 * level);
    info.triangle_count = 15000 * info.tile_count;
    info.bytes = 60000 * info.tile_count;
    info.max_measured_error_m = info.error_budget_m * 0.97;
    m.levels.push_back(info);
  }
  // Level 2's 4 x 4 tiles with the north-east corner missing (16 - 1 = 15 finest tiles).
  m.finest_tile_runs = {{0, 0, 4}, {1, 0, 4}, {2, 0, 4}, {3, 0, 3}};
  m.tile_count = 21;
  m.root_tile = "tiles/0/0/0.fvt";
  m.sources = {{"/data/dem/shenyang.img", std::string(64, 'a'), "HFA"},
               {"etopo5.cdf", "0123456789abcdef0123456789abcdef0123456789abcdef0123456789abcdef", "netCDF"}};
  m.synthetic_detail = true;
  m.build_options = "--max-error 1 --bounds 123,41.5,123.8,42.1";
  m.created_by = "fvss-db 0.1.0";
  return m;
}

}  // namespace fvss::test
