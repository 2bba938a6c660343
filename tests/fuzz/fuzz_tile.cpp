// libFuzzer target for the tile decoder. Properties beyond "no crash, no sanitizer report":
// a decoded tile obeys check_tile, re-encodes to a file that decodes to the same tile, and
// supports height queries. Checksums are also skipped once per input so mutations reach the
// meshoptimizer and zstd streams behind them.
#include <cstdint>
#include <cstdlib>
#include <span>

#include "formats/height_query.h"
#include "formats/tile_codec.h"

using namespace fvss::formats;

namespace {

void check_properties(const Tile& tile) {
  if (!check_tile(tile).ok()) std::abort();
  const auto again = decode_tile(encode_tile(tile));
  if (!again.ok() || !(*again == tile)) std::abort();
  const TileHeightField field(tile);
  const double size = tile.size_m();
  for (int i = 0; i <= 4; ++i)
    for (int j = 0; j <= 4; ++j) (void)field.sample_local(size * i / 4, size * j / 4);
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::span<const std::uint8_t> bytes(data, size);
  (void)peek_tile_directory(bytes);
  if (const auto tile = decode_tile(bytes); tile.ok()) check_properties(*tile);
  if (const auto tile = decode_tile(bytes, DecodeOptions{.verify_checksums = false}); tile.ok()) check_properties(*tile);
  return 0;
}
