#include "pipeline/model/model_file.h"

#include "formats/database.h"
#include "formats/file_read.h"
#include "formats/file_write.h"
#include "formats/model_codec.h"

namespace fvss::pipeline {

Status write_model_file(const std::string& path, const formats::Model& model) {
  return write_model_bytes(path, formats::encode_model(model));
}

Status write_model_bytes(const std::string& path, std::span<const std::uint8_t> bytes) {
  return formats::write_file_atomically(path, bytes);
}

Result<formats::Model> read_model_file(const std::string& path) {
  auto bytes = formats::read_file(path, formats::kMaxDatabaseFileBytes, "model " + path);
  if (!bytes) return bytes.take_error();
  auto model = formats::decode_model(*bytes);
  if (!model) return Error{"model " + path + ": " + model.error()};
  return model;
}

}  // namespace fvss::pipeline
