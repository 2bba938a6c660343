#include "pipeline/assembly/input_digests.h"

#include "pipeline/common/digest.h"

#include <algorithm>
#include <atomic>
#include <cstring>
#include <string_view>

namespace fvss::pipeline {
namespace {

constexpr std::string_view kMagic = "FVSSDIG1";

// Strips of one tile row arrive from several threads: the sum is atomic (and order-free).
void add(std::uint64_t& digest, std::uint64_t part) { std::atomic_ref(digest).fetch_add(part, std::memory_order_relaxed); }

template <class T>
void put(std::vector<std::uint8_t>& out, T value) {
  const std::size_t at = out.size();
  out.resize(at + sizeof(T));
  std::memcpy(out.data() + at, &value, sizeof(T));
}

template <class T>
bool take(std::span<const std::uint8_t>& in, T& value) {
  if (in.size() < sizeof(T)) return false;
  std::memcpy(&value, in.data(), sizeof(T));
  in = in.subspan(sizeof(T));
  return true;
}

}  // namespace

void add_strip_digests(std::span<const float> samples, std::int64_t first_row, int rows, std::int64_t grid_columns,
                       std::int64_t strip, std::uint32_t tile_columns, std::uint32_t tile_rows,
                       std::vector<std::uint64_t>& digests) {
  if (tile_columns == 0 || tile_rows == 0) return;
  for (std::uint32_t tx = 0; tx < tile_columns; ++tx) {
    const std::int64_t c0 = std::int64_t{tx} * kTileIntervals;
    const std::int64_t c1 = tx + 1 == tile_columns ? grid_columns : c0 + kTileIntervals;
    // The strip's rows of each tile row it touches (only the grid's last row joins the last one).
    std::uint64_t hash = kDigestSeed;
    std::uint32_t current = std::min<std::uint32_t>(static_cast<std::uint32_t>(first_row / kTileIntervals), tile_rows - 1);
    for (int r = 0; r < rows; ++r) {
      const auto ty = std::min<std::uint32_t>(static_cast<std::uint32_t>((first_row + r) / kTileIntervals), tile_rows - 1);
      if (ty != current) {
        add(digests[static_cast<std::size_t>(current) * tile_columns + tx], mix_digest(hash, static_cast<std::uint64_t>(strip)));
        hash = kDigestSeed;
        current = ty;
      }
      hash = fnv1a(samples.data() + static_cast<std::size_t>(r) * static_cast<std::size_t>(grid_columns) + c0,
                   static_cast<std::size_t>(c1 - c0) * sizeof(float), hash);
    }
    add(digests[static_cast<std::size_t>(current) * tile_columns + tx], mix_digest(hash, static_cast<std::uint64_t>(strip)));
  }
}

std::vector<std::uint8_t> encode_input_digests(const InputDigests& d) {
  std::vector<std::uint8_t> out(kMagic.begin(), kMagic.end());
  put(out, d.columns);
  put(out, d.rows);
  put(out, static_cast<std::uint32_t>(d.levels.size()));
  for (const LevelSteps& l : d.levels) put(out, l.height_step_m), put(out, l.skirt_depth_m);
  for (std::uint64_t v : d.digests) put(out, v);
  return out;
}

Result<InputDigests> decode_input_digests(std::span<const std::uint8_t> bytes) {
  const Error bad{"the input digests are damaged or of another version"};
  if (bytes.size() < kMagic.size() || std::memcmp(bytes.data(), kMagic.data(), kMagic.size()) != 0) return bad;
  std::span<const std::uint8_t> in = bytes.subspan(kMagic.size());
  InputDigests d;
  std::uint32_t levels = 0;
  if (!take(in, d.columns) || !take(in, d.rows) || !take(in, levels) || levels > 64) return bad;
  d.levels.resize(levels);
  for (LevelSteps& l : d.levels)
    if (!take(in, l.height_step_m) || !take(in, l.skirt_depth_m)) return bad;
  const std::uint64_t count = std::uint64_t{d.columns} * d.rows;
  if (in.size() != count * sizeof(std::uint64_t)) return bad;
  d.digests.resize(static_cast<std::size_t>(count));
  std::memcpy(d.digests.data(), in.data(), in.size());
  return d;
}

std::vector<std::uint8_t> tiles_to_rebuild(const QuadtreePlan& plan, const InputDigests& before,
                                           const InputDigests& after, const std::vector<formats::TileKey>& keys,
                                           std::uint64_t& changed_finest) {
  const std::uint32_t columns = after.columns, rows = after.rows;
  // Summed-area table of the changed finest tiles: any changed one in a rectangle, in O(1).
  std::vector<std::uint64_t> area(static_cast<std::size_t>(columns + 1) * (rows + 1), 0);
  changed_finest = 0;
  for (std::uint32_t y = 0; y < rows; ++y)
    for (std::uint32_t x = 0; x < columns; ++x) {
      const bool changed = before.at(x, y) != after.at(x, y);
      changed_finest += changed;
      area[static_cast<std::size_t>(y + 1) * (columns + 1) + x + 1] =
          (changed ? 1 : 0) + area[static_cast<std::size_t>(y) * (columns + 1) + x + 1] +
          area[static_cast<std::size_t>(y + 1) * (columns + 1) + x] - area[static_cast<std::size_t>(y) * (columns + 1) + x];
    }
  const auto any_changed = [&](std::int64_t x0, std::int64_t y0, std::int64_t x1, std::int64_t y1) {  // inclusive
    x0 = std::max<std::int64_t>(x0, 0), y0 = std::max<std::int64_t>(y0, 0);
    x1 = std::min<std::int64_t>(x1, columns - 1), y1 = std::min<std::int64_t>(y1, rows - 1);
    if (x0 > x1 || y0 > y1) return false;
    const auto at = [&](std::int64_t x, std::int64_t y) { return area[static_cast<std::size_t>(y) * (columns + 1) + static_cast<std::size_t>(x)]; };
    return at(x1 + 1, y1 + 1) - at(x0, y1 + 1) - at(x1 + 1, y0) + at(x0, y0) > 0;
  };
  std::vector<std::uint8_t> rebuild(keys.size(), 0);
  // A tile reads its samples from one post (stride samples) before its first to one post after
  // its last; each sample is digested in the finest tile whose half-open square holds it.
  const auto finest_of = [](std::int64_t sample) { return sample < 0 ? -1 : sample / kTileIntervals; };
  for (std::size_t k = 0; k < keys.size(); ++k) {
    const formats::TileKey& key = keys[k];
    const std::int64_t span = std::int64_t{1} << (plan.finest_level - key.level);  // finest tiles per side
    const std::int64_t stride = span, size = span * kTileIntervals;                 // in samples
    const std::int64_t c0 = key.x * size, r0 = key.y * size;
    rebuild[k] = any_changed(std::min(finest_of(c0 - stride), key.x * span - 1), std::min(finest_of(r0 - stride), key.y * span - 1),
                             finest_of(c0 + size + stride), finest_of(r0 + size + stride));
  }
  return rebuild;
}

}  // namespace fvss::pipeline
