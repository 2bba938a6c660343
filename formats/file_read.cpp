#include "formats/file_read.h"

#include <algorithm>
#include <fstream>
#include <system_error>

namespace fvss::formats {
namespace {

Result<std::vector<std::uint8_t>> read_bytes(const std::filesystem::path& path, std::uintmax_t limit,
                                             const std::string& given_name, bool prefix_only) {
  const std::string name = given_name.empty() ? path.string() : given_name;
  std::error_code ec;
  const auto status = std::filesystem::status(path, ec);
  if (ec || !std::filesystem::exists(status)) return Error{name + ": no such file"};
  if (!std::filesystem::is_regular_file(status)) return Error{name + ": not a regular file"};
  const std::uintmax_t size = std::filesystem::file_size(path, ec);
  if (ec) return Error{name + ": cannot read its size (" + ec.message() + ")"};
  if (size > limit && !prefix_only)
    return Error{name + ": " + std::to_string(size) + " bytes, more than the " + std::to_string(limit) + " allowed"};
  std::ifstream in(path, std::ios::binary);
  if (!in) return Error{name + ": cannot open it"};
  std::vector<std::uint8_t> bytes(static_cast<std::size_t>(std::min(size, limit)));
  in.read(reinterpret_cast<char*>(bytes.data()), static_cast<std::streamsize>(bytes.size()));
  if (in.bad() || in.gcount() != static_cast<std::streamsize>(bytes.size()))
    return Error{name + ": read " + std::to_string(in.gcount()) + " of " + std::to_string(bytes.size()) + " bytes"};
  return bytes;
}

}  // namespace

Result<std::vector<std::uint8_t>> read_file(const std::filesystem::path& path, std::uintmax_t limit_bytes,
                                            const std::string& name) {
  return read_bytes(path, limit_bytes, name, false);
}

Result<std::vector<std::uint8_t>> read_file_prefix(const std::filesystem::path& path, std::uintmax_t max_bytes,
                                                   const std::string& name) {
  return read_bytes(path, max_bytes, name, true);
}

Result<std::string> read_text_file(const std::filesystem::path& path, std::uintmax_t limit_bytes, const std::string& name) {
  auto bytes = read_bytes(path, limit_bytes, name, false);
  if (!bytes) return bytes.take_error();
  return std::string(bytes->begin(), bytes->end());
}

}  // namespace fvss::formats
