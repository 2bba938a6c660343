// Small databases the headless tests build with fvss-db, each test into its own scratch folder
// (ctest runs tests in parallel processes), and the configs and routes that fly over them.
#pragma once

#include <filesystem>
#include <string>

namespace fvss::test {

// Rolling hills of 450 +- 440 m near Shenyang, 20 x 20 km at 10 m posts within 2 m: 4 levels,
// 85 tiles, about 3 s of CPU to build.
std::filesystem::path build_hills_database(const std::filesystem::path& dir);

// The Shenyang demo region from ETOPO5 with detail synthesis at 240 m posts (the demo's are
// 30 m): the shipped routes' geography, built in seconds.
std::filesystem::path build_coarse_shenyang_database(const std::filesystem::path& dir);

// A config over `database` (the Kitty Hawk 500, an 800 x 450 view, 30 km visibility), with
// `paging` as its paging section.
std::filesystem::path write_test_config(const std::filesystem::path& dir, const std::filesystem::path& database,
                                        const std::string& paging = R"({"budget_MiB": 64})");

// A route over the hills database: level at 1200 m, 250 km/h, two legs over about 24 km.
std::filesystem::path write_hills_route(const std::filesystem::path& dir);

}  // namespace fvss::test
