// Model files on disk: read and decoded, or encoded and written whole or not at all
// (formats/file_write.h), so an interrupted write never leaves a file that looks
// complete.
#pragma once

#include <cstdint>
#include <span>
#include <string>

#include "formats/model.h"
#include "formats/result.h"

namespace fvss::pipeline {

Status write_model_file(const std::string& path, const formats::Model& model);
// The same, for a model already encoded.
Status write_model_bytes(const std::string& path, std::span<const std::uint8_t> bytes);
Result<formats::Model> read_model_file(const std::string& path);

}  // namespace fvss::pipeline
