#include "formats/path_safety.h"

#include <string>

namespace fvss::formats {

namespace {

Error bad_path(std::string_view path, const char* why) {
  std::string shown(path.substr(0, 80));
  for (char& c : shown)
    if (static_cast<unsigned char>(c) < 0x20 || c == 0x7f) c = '?';
  return Error{"reference path \"" + shown + (path.size() > 80 ? "...\"" : "\"") + " " + why};
}

}  // namespace

Status check_reference_path(std::string_view path) {
  if (path.empty()) return Error{"reference path is empty"};
  if (path.size() > kMaxReferencePathBytes) return bad_path(path, "is too long");
  if (path.front() == '/') return bad_path(path, "is absolute");
  for (const char c : path) {
    const auto byte = static_cast<unsigned char>(c);
    if (byte < 0x20 || byte == 0x7f) return bad_path(path, "holds a control character");
    if (c == '\\') return bad_path(path, "holds a backslash");
    if (c == ':') return bad_path(path, "holds a colon");
  }
  std::size_t start = 0;
  while (start <= path.size()) {
    const std::size_t end = std::min(path.find('/', start), path.size());
    const std::string_view part = path.substr(start, end - start);
    if (part.empty()) return bad_path(path, "has an empty component");
    if (part == "." || part == "..") return bad_path(path, "leaves its directory (\".\" or \"..\")");
    start = end + 1;
  }
  return Ok{};
}

}  // namespace fvss::formats
