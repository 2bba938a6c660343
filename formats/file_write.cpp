#include "formats/file_write.h"

#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>

namespace fvss::formats {

std::filesystem::path partial_path(const std::filesystem::path& final_path) {
  // Appended piece by piece: GCC 12 warns (-Wrestrict, falsely) on "." + a temporary string.
  std::string name = ".";
  name += final_path.stem().string();
  name += ".partial-";
  name += std::to_string(::getpid());
  name += final_path.extension().string();
  return final_path.parent_path() / name;
}

bool is_partial_path(const std::filesystem::path& path) {
  const std::string name = path.filename().string();
  return name.size() > 1 && name[0] == '.' && name.find(".partial-") != std::string::npos;
}

Status write_file_atomically(const std::filesystem::path& path, std::span<const std::uint8_t> bytes) {
  const std::string temp = partial_path(path).string();
  std::FILE* f = std::fopen(temp.c_str(), "wb");
  if (!f) return Error{"cannot write " + path.string() + ": " + std::strerror(errno)};
  const bool written = bytes.empty() || std::fwrite(bytes.data(), 1, bytes.size(), f) == bytes.size();
  const int saved = errno;
  if (std::fclose(f) != 0 || !written) {
    const int e = written ? errno : saved;
    std::remove(temp.c_str());
    return Error{"cannot write " + path.string() + ": " + std::strerror(e)};
  }
  if (std::rename(temp.c_str(), path.c_str()) != 0) {
    const int e = errno;
    std::remove(temp.c_str());
    return Error{"cannot write " + path.string() + " (rename: " + std::strerror(e) + ")"};
  }
  return Ok{};
}

Status write_file_atomically(const std::filesystem::path& path, const std::string& text) {
  return write_file_atomically(path, std::span(reinterpret_cast<const std::uint8_t*>(text.data()), text.size()));
}

}  // namespace fvss::formats
