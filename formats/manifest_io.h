// manifest.json: the Manifest as pretty JSON with a fixed key order (same Manifest, same bytes)
// and its typed parse. A bad, missing or mistyped field is one error naming the field
// ("levels[2].error_budget_m is not a number"); unknown fields are ignored, so a later build
// may add fields without breaking older readers.
#pragma once

#include <string>
#include <string_view>

#include "formats/manifest.h"
#include "formats/result.h"

namespace fvss::formats {

// Pretty-printed (two-space indent), keys in the order of the Manifest struct, ending in a
// newline. Doubles are written with the shortest text that reads back to the same double.
std::string write_manifest_json(const Manifest& manifest);

// Parses and checks: format version supported, every field present with its type (integers
// where the struct has integers, finite numbers, strings, booleans), latitude/longitude in
// range, posts_per_side in 2..65535, positive root size, ordered bounds and heights,
// levels[i].level == i, and a root_tile that is a safe reference path.
Result<Manifest> parse_manifest_json(std::string_view text);

}  // namespace fvss::formats
