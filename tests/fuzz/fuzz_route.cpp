// libFuzzer target for the route parser (data/routes/*.json, format fvss-route-1): no crash or
// sanitizer report on any text; every refusal names its cause. The configuration a route
// overlays is the shipped one (data/configs/shenyang.json), its paths resolved against a folder
// that does not exist: parsing reads no file.
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <optional>
#include <sstream>
#include <string>

#include "runtime/flight/app_config.h"
#include "runtime/measure/route_file.h"

namespace {

std::string config_text;
std::optional<fvss::flight::AppConfig> config;

}  // namespace

extern "C" int LLVMFuzzerInitialize(int*, char***) {
  std::ifstream in(FVSS_SOURCE_DIR "/data/configs/shenyang.json", std::ios::binary);
  std::stringstream text;
  text << in.rdbuf();
  config_text = text.str();
  auto parsed = fvss::flight::parse_app_config(config_text, "/nonexistent/fuzz", "shenyang.json");
  if (!parsed) {
    std::fprintf(stderr, "fuzz_route: the shipped configuration does not parse: %s\n", parsed.error().c_str());
    std::abort();
  }
  config = std::move(*parsed);
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  const auto route = fvss::measure::parse_route(*config, config_text, text, "/nonexistent/fuzz/route.json");
  if (!route.ok() && route.error().empty()) std::abort();
  return 0;
}
