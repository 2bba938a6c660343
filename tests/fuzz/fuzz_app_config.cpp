// libFuzzer target for the application configuration parser (data/configs/*.json, and the
// routes' overlays of it): no crash or sanitizer report on any text; every refusal names its
// cause. Paths resolve against a folder that does not exist: parsing reads no file.
#include <cstdint>
#include <cstdlib>
#include <string>

#include "runtime/flight/app_config.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  const auto config = fvss::flight::parse_app_config(text, "/nonexistent/fuzz", "fuzz.json");
  if (!config.ok() && config.error().empty()) std::abort();
  return 0;
}
