// Airfields and water in the build (fvss-db build --features): what the feature step costs.
// Each run is one `fvss-db build` child process (both cores, progress off), alternating the
// build without features and with them, FEATURE_BENCH_RUNS rounds (default 3); printed are
// medians of wall seconds, CPU seconds and triangles, and the feature step's share of the
// build's wall time, (with - without) / with (target: under 25 % with 1,000 features).
// Cases, all the Shenyang demo region from ETOPO5 (Debian's ferret-datasets) with the demo's
// options (30 m detail, textures, culture):
//   zytx     the shipped Shenyang Taoxian airfield and Hun River (data/features/shenyang_zytx.geojson)
//   1000     1,000 polygons written here, deterministic: 400 aprons, 300 taxiways, 200 lakes
//            and 100 runways scattered over the region (overlapping where they fall so)
#include <spawn.h>
#include <sys/resource.h>
#include <sys/wait.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <random>
#include <string>
#include <vector>

#include "formats/database.h"
#include "formats/file_read.h"
#include "formats/manifest_io.h"

namespace {

namespace fs = std::filesystem;

struct Run {
  double seconds = 0, cpu_seconds = 0;
  std::uint64_t triangles = 0, finest_triangles = 0;
};

bool run_build(std::vector<std::string> args, const fs::path& db, Run& out) {
  fs::remove_all(db);
  std::vector<char*> argv;
  for (auto& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);
  const auto start = std::chrono::steady_clock::now();
  pid_t pid = 0;
  if (posix_spawn(&pid, argv[0], nullptr, nullptr, argv.data(), environ) != 0) return false;
  int status = 0;
  rusage usage{};
  wait4(pid, &status, 0, &usage);
  out.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  out.cpu_seconds = static_cast<double>(usage.ru_utime.tv_sec + usage.ru_stime.tv_sec) +
                    static_cast<double>(usage.ru_utime.tv_usec + usage.ru_stime.tv_usec) * 1e-6;
  if (!WIFEXITED(status) || WEXITSTATUS(status) != 0) return false;
  auto text = fvss::formats::read_file(db / "manifest.json", fvss::formats::kMaxManifestBytes);
  if (!text) return false;
  auto m = fvss::formats::parse_manifest_json(std::string(text->begin(), text->end()));
  if (!m) return false;
  out.triangles = 0;
  for (const auto& l : m->levels) out.triangles += l.triangle_count;
  out.finest_triangles = m->levels.back().triangle_count;
  return true;
}

// A polygon as GeoJSON text: a rectangle or an ellipse around (lon, lat), sizes in metres.
std::string polygon(double lon, double lat, double along_m, double across_m, double heading, bool ellipse) {
  const double m_per_deg_lat = 111'000, m_per_deg_lon = 111'000 * std::cos(lat * M_PI / 180);
  std::vector<std::pair<double, double>> pts;
  if (ellipse) {
    for (int k = 0; k < 24; ++k) {
      const double a = 2 * M_PI * k / 24;
      pts.push_back({along_m / 2 * std::cos(a), across_m / 2 * std::sin(a)});
    }
  } else {
    pts = {{-along_m / 2, -across_m / 2}, {along_m / 2, -across_m / 2}, {along_m / 2, across_m / 2}, {-along_m / 2, across_m / 2}};
  }
  std::string out = "[[";
  for (std::size_t i = 0; i <= pts.size(); ++i) {
    const auto [a, b] = pts[i % pts.size()];
    const double e = a * std::cos(heading) - b * std::sin(heading), n = a * std::sin(heading) + b * std::cos(heading);
    char p[64];
    std::snprintf(p, sizeof p, "%s[%.7f, %.7f]", i ? ", " : "", lon + e / m_per_deg_lon, lat + n / m_per_deg_lat);
    out += p;
  }
  return out + "]]";
}

std::string thousand_features(const fs::path& path) {
  std::mt19937_64 random(20261221);
  std::uniform_real_distribution<double> lon(123.17, 123.93), lat(41.57, 42.03), unit(0, 1);
  std::ofstream out(path);
  out << R"({"type": "FeatureCollection", "features": [)" << "\n";
  for (int k = 0; k < 1000; ++k) {
    const char* kind = k < 400 ? "apron" : k < 700 ? "taxiway" : k < 900 ? "water" : "runway";
    const double h = unit(random) * M_PI;
    const double x = lon(random), y = lat(random);
    std::string geometry;
    if (k < 400) geometry = polygon(x, y, 100 + 300 * unit(random), 80 + 200 * unit(random), h, false);
    else if (k < 700) geometry = polygon(x, y, 400 + 1200 * unit(random), 23, h, false);
    else if (k < 900) geometry = polygon(x, y, 200 + 400 * unit(random), 150 + 300 * unit(random), h, true);
    else geometry = polygon(x, y, 2000 + 1500 * unit(random), 45, h, false);
    out << (k ? ",\n" : "") << R"({"type": "Feature", "properties": {"fvss_class": ")" << kind << R"(", "name": "f)" << k
        << R"("}, "geometry": {"type": "Polygon", "coordinates": )" << geometry << "}}";
  }
  out << "\n]}\n";
  return path.string();
}

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v.empty() ? 0 : v.size() % 2 ? v[v.size() / 2] : (v[v.size() / 2 - 1] + v[v.size() / 2]) / 2;
}

}  // namespace

int main() {
  const std::string etopo5 = "/usr/share/ferret-vis/data/etopo5.cdf";
  if (!fs::exists(etopo5)) {
    std::printf("feature_bench: skipped: %s is absent (make deps installs ferret-datasets)\n", etopo5.c_str());
    return 0;
  }
  const fs::path scratch = fs::path(FVSS_BENCH_SCRATCH_DIR) / "features";
  fs::create_directories(scratch);
  const int rounds = std::max(1, std::getenv("FEATURE_BENCH_RUNS") ? std::atoi(std::getenv("FEATURE_BENCH_RUNS")) : 3);
  const std::vector<std::string> demo{FVSS_DB_EXE, "build", etopo5, "--source-crs", "EPSG:4326", "--bounds",
                                      "123.15,41.55,123.95,42.05", "--detail", "--spacing", "30", "--detail-spacing", "30",
                                      "--city", "Shenyang,41.80,123.43", "-q"};
  struct Case {
    const char* name;
    std::string features;
  };
  const std::vector<Case> cases{{"zytx", std::string(FVSS_SOURCE_DIR) + "/data/features/shenyang_zytx.geojson"},
                                {"1000", thousand_features(scratch / "thousand.geojson")}};
  std::printf("feature_bench: the Shenyang demo region (ETOPO5, 30 m detail, textures, culture), %d rounds, medians\n", rounds);
  std::printf("%-6s %10s %10s %10s %10s %12s %12s %9s\n", "case", "wall_s", "wall_s+f", "cpu_s", "cpu_s+f", "triangles",
              "triangles+f", "f_share");
  for (const Case& c : cases) {
    std::vector<double> wall[2], cpu[2];
    Run last[2];
    for (int r = 0; r < rounds; ++r)
      for (int with = 0; with < 2; ++with) {
        std::vector<std::string> args = demo;
        const fs::path db = scratch / (std::string(c.name) + (with ? "_with" : "_without"));
        args.insert(args.end(), {"-o", db.string()});
        if (with) args.insert(args.end(), {"--features", c.features});
        if (!run_build(args, db, last[with])) {
          std::fprintf(stderr, "feature_bench: the %s build (%s features) failed\n", c.name, with ? "with" : "without");
          return 1;
        }
        wall[with].push_back(last[with].seconds);
        cpu[with].push_back(last[with].cpu_seconds);
      }
    const double without = median(wall[0]), with = median(wall[1]);
    std::printf("%-6s %10.2f %10.2f %10.2f %10.2f %12llu %12llu %8.1f%%\n", c.name, without, with, median(cpu[0]),
                median(cpu[1]), static_cast<unsigned long long>(last[0].triangles),
                static_cast<unsigned long long>(last[1].triangles), 100 * (with - without) / with);
  }
  return 0;
}
