// libFuzzer target for the model decoder (.fvm). Beyond "no crash, no sanitizer report": a
// decoded model obeys check_model and re-encodes to a file that decodes to the same model.
#include <cstdint>
#include <cstdlib>
#include <span>

#include "formats/model_codec.h"

using namespace fvss::formats;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const auto model = decode_model(std::span<const std::uint8_t>(data, size));
  if (!model.ok()) return 0;
  if (!check_model(*model).ok()) std::abort();
  const auto again = decode_model(encode_model(*model));
  if (!again.ok() || !(*again == *model)) std::abort();
  return 0;
}
