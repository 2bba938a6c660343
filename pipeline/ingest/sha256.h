// SHA-256 of a file's bytes, streamed (bounded memory), as 64 lowercase hex digits: the
// manifest records each source this way so a database names exactly what it was built from.
#pragma once

#include <string>

#include "formats/result.h"

namespace fvss::pipeline {

Result<std::string> file_sha256(const std::string& path);

}  // namespace fvss::pipeline
