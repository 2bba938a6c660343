// libFuzzer target for the initial-state parser (NASA check-case states, data/checkcases/):
// no crash or sanitizer report on any text; every refusal names its cause.
#include <cstdint>
#include <cstdlib>
#include <string>

#include "runtime/fdm_io/initial_state_file.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  const auto state = fvss::fdm_io::parse_initial_state(text, "fuzz.json");
  if (!state.ok() && state.error().empty()) std::abort();
  return 0;
}
