#include "pipeline/model/model_file.h"

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <system_error>

#include "formats/model_codec.h"

namespace fvss::pipeline {

Status write_model_file(const std::string& path, const formats::Model& model) {
  return write_model_bytes(path, formats::encode_model(model));
}

Status write_model_bytes(const std::string& path, std::span<const std::uint8_t> bytes) {
  const std::string temporary = path + ".tmp";
  {
    std::ofstream out(temporary, std::ios::binary | std::ios::trunc);
    out.write(reinterpret_cast<const char*>(bytes.data()), static_cast<std::streamsize>(bytes.size()));
    out.close();
    if (!out) {
      std::remove(temporary.c_str());
      return Error{"cannot write " + path};
    }
  }
  std::error_code error;
  std::filesystem::rename(temporary, path, error);
  if (error) {
    std::remove(temporary.c_str());
    return Error{"cannot write " + path + ": " + error.message()};
  }
  return Ok{};
}

Result<formats::Model> read_model_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return Error{"model " + path + " cannot be read"};
  const std::vector<std::uint8_t> bytes((std::istreambuf_iterator<char>(in)), {});
  auto model = formats::decode_model(bytes);
  if (!model) return Error{"model " + path + ": " + model.error()};
  return model;
}

}  // namespace fvss::pipeline
