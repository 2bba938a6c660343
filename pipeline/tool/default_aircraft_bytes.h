// The default aircraft's .fvm file, optimised when fvss-db was compiled
// (pipeline/model/bake_default_aircraft.cpp); `fvss-db build` writes it into every database.
#pragma once

#include <cstddef>
#include <cstdint>

namespace fvss::pipeline::tool {

extern const std::uint8_t kDefaultAircraftFvm[];
extern const std::size_t kDefaultAircraftFvmBytes;

}  // namespace fvss::pipeline::tool
