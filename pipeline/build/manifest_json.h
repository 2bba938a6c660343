// manifest.json text for a formats::Manifest, both ways, with keys named as the struct's
// fields. Parsing fails with one line on malformed JSON, missing fields or a newer version.
#pragma once

#include <string>

#include "formats/manifest.h"
#include "formats/result.h"

namespace fvss::pipeline {

std::string manifest_to_json(const formats::Manifest& manifest);
Result<formats::Manifest> manifest_from_json(const std::string& text);

}  // namespace fvss::pipeline
