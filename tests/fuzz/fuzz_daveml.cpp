// libFuzzer target for the DAVE-ML reader and compiler (runtime/fdm_io/daveml_file.h): no crash,
// hang or sanitizer report on any text. A model that compiles is evaluated with its inputs at
// values taken from the input bytes (so the stack machine and the look-ups run on whatever the
// fuzzer built), and every refusal carries a message.
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <string>

#include "runtime/fdm/daveml/model.h"
#include "runtime/fdm_io/daveml_file.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  auto source = fvss::fdm_io::parse_daveml(text, "fuzz.dml");
  if (!source.ok()) {
    if (source.error().empty()) std::abort();
    return 0;
  }
  auto model = fvss::fdm::daveml::Model::compile(*source);
  if (!model.ok()) {
    if (model.error().empty()) std::abort();
    return 0;
  }
  std::size_t at = 0;
  for (int slot : model->inputs()) {
    double v = 0;
    if (at + sizeof v <= size) {
      std::memcpy(&v, data + at, sizeof v);
      at += sizeof v;
    }
    model->set(slot, v);
  }
  model->evaluate();
  model->evaluate();  // the look-up cursors start from where the first evaluation left them
  return 0;
}
