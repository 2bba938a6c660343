// Writing a file whole or not at all, by one convention for every writer of the project (tiles,
// manifests, models, converted rasters, reports, screenshots): the bytes go to a hidden
// temporary name in the destination's directory (".NAME.partial-PID.EXT": the same file system,
// so the final rename is atomic; the extension kept, so a writer that picks its format by it
// still can) and are renamed to the file's name only when whole. A killed process leaves only
// hidden ".partial" files, never a file under the name the user asked for, and nothing reads
// them.
#pragma once

#include <cstdint>
#include <filesystem>
#include <span>
#include <string>

#include "formats/result.h"

namespace fvss::formats {

// The temporary name of `final_path`, in its directory.
std::filesystem::path partial_path(const std::filesystem::path& final_path);
// Whether `path` names such a temporary (of any process): what an interrupted writer left.
bool is_partial_path(const std::filesystem::path& path);

Status write_file_atomically(const std::filesystem::path& path, std::span<const std::uint8_t> bytes);
Status write_file_atomically(const std::filesystem::path& path, const std::string& text);

}  // namespace fvss::formats
