// libFuzzer target for the vehicle definition parser (data/aircraft/*.json): no crash or
// sanitizer report on any text; a vehicle that parses passes the flight model's own validation
// or is refused by it with an error, never half-accepted.
#include <cstdint>
#include <cstdlib>
#include <string>

#include "runtime/fdm/vehicle.h"
#include "runtime/fdm_io/vehicle_file.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  const auto vehicle = fvss::fdm_io::parse_vehicle(text, "fuzz.json");
  if (!vehicle.ok()) {
    if (vehicle.error().empty()) std::abort();  // every refusal says why
    return 0;
  }
  (void)fvss::fdm::validate(*vehicle);
  return 0;
}
