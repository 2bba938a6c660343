// A realistic manifest for the formats tests and fuzz seeds: three levels over a Shenyang-like
// region, every field set to a value distinct from its default.
#pragma once

#include "formats/manifest.h"

namespace fvss::test {

formats::Manifest sample_manifest();

}  // namespace fvss::test
