// libFuzzer target for the tile's visual sections (TEXR texture, CULT culture): the first byte
// says which decoder gets the rest. A decoded section obeys its check and re-encodes to bytes
// that decode to the same value.
#include <cstdint>
#include <cstdlib>
#include <span>

#include "formats/bc1.h"
#include "formats/culture_section.h"
#include "formats/texture_section.h"

using namespace fvss::formats;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size == 0) return 0;
  const std::span<const std::uint8_t> bytes(data + 1, size - 1);
  if (data[0] % 2 == 0) {
    const auto texture = decode_texture_section(bytes);
    if (texture_section_texel_bytes(bytes) == 0 && texture.ok()) std::abort();
    if (!texture.ok()) return 0;
    if (!check_tile_texture(*texture).ok()) std::abort();
    const auto again = decode_texture_section(encode_texture_section(*texture).bytes);
    if (!again.ok() || !(*again == *texture)) std::abort();
    (void)decode_bc1_level(texture->levels.back(), 1, 1);
  } else {
    const auto culture = decode_culture_section(bytes);
    if (!culture.ok()) return 0;
    if (!check_tile_culture(*culture).ok() || culture_section_instance_count(bytes) != culture->instances.size())
      std::abort();
    const auto again = decode_culture_section(encode_culture_section(*culture).bytes);
    if (!again.ok() || !(*again == *culture)) std::abort();
  }
  return 0;
}
