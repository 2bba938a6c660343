// The rule for every path a database file refers to (a tile's children, shared model files):
// relative to the database directory and staying inside it, so a hostile file can never make a
// reader open /etc/passwd or ../../secret.
#pragma once

#include <string_view>

#include "formats/result.h"

namespace fvss::formats {

inline constexpr std::size_t kMaxReferencePathBytes = 1024;

// Ok when `path` is non-empty, at most kMaxReferencePathBytes, uses '/' separators, is not
// absolute, has no empty, "." or ".." component, and holds no control character, backslash or
// colon (a drive letter). The error names the path and what is wrong with it.
Status check_reference_path(std::string_view path);

}  // namespace fvss::formats
