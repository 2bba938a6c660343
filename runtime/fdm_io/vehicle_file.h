// Vehicle definition files (data/aircraft/*.json) parsed into fdm::Vehicle. Keys carry their
// units (mass_kg, span_m, alpha_deg, spring_N_m); every value is converted to SI here and the
// result is checked with fdm::validate(). Any problem is one line naming the file and the
// field: "kitty_hawk_500.json: aerodynamics.lift.cl: expected an array of at least 2 numbers".
// The format is described in data/aircraft/README.md.
#pragma once

#include <cstdint>
#include <filesystem>
#include <string>

#include "formats/result.h"
#include "runtime/fdm/vehicle.h"

namespace fvss::fdm_io {

// JSON definitions (vehicles, initial states, configurations, routes): far above any real one.
inline constexpr std::uintmax_t kMaxDefinitionFileBytes = 16u << 20;

inline constexpr const char* kVehicleFormat = "fvss-vehicle-1";

// DAVE-ML model files named in the text are found relative to `base` (the vehicle file's folder).
Result<fdm::Vehicle> parse_vehicle(const std::string& json_text, const std::string& source_name,
                                   const std::filesystem::path& base = {});
Result<fdm::Vehicle> load_vehicle_file(const std::filesystem::path& path);

// Reads a whole definition file, at most kMaxDefinitionFileBytes (formats/file_read.h errors).
Result<std::string> read_text_file(const std::filesystem::path& path);

}  // namespace fvss::fdm_io
