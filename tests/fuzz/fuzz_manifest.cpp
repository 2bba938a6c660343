// libFuzzer target for the manifest parser: no crash or sanitizer report, and a parsed manifest
// writes to JSON that parses back to the same manifest (compared through its JSON bytes).
#include <cstdint>
#include <cstdlib>
#include <string_view>

#include "formats/manifest_io.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  const auto manifest = fvss::formats::parse_manifest_json(text);
  if (!manifest.ok()) return 0;
  const std::string written = fvss::formats::write_manifest_json(*manifest);
  const auto again = fvss::formats::parse_manifest_json(written);
  if (!again.ok() || fvss::formats::write_manifest_json(*again) != written) std::abort();
  return 0;
}
