#include "pipeline/truth/source_cache.h"

#include <algorithm>
#include <atomic>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <system_error>
#include <vector>

namespace fvss::pipeline::truth {
namespace {

// A row file: (columns + 1) u64 offsets in samples, then the samples, column by column.
struct File {
  std::FILE* f = nullptr;
  ~File() {
    if (f) std::fclose(f);
  }
};

std::string os_error(const std::string& what, const std::string& path) {
  return "cannot " + what + " " + path + ": " + std::strerror(errno);
}

// An empty vector's data() may be null, which fwrite/fread must not be given even for no items.
template <class T>
bool write_all(const std::vector<T>& items, std::FILE* f) {
  return items.empty() || std::fwrite(items.data(), sizeof(T), items.size(), f) == items.size();
}

template <class T>
bool read_all(std::vector<T>& items, std::FILE* f) {
  return items.empty() || std::fread(items.data(), sizeof(T), items.size(), f) == items.size();
}

std::int64_t bucket(double offset_m, double tile_m, std::int64_t count) {
  return std::clamp(static_cast<std::int64_t>(std::floor(offset_m / tile_m)), std::int64_t{0}, count - 1);
}

}  // namespace

std::string SourceCache::row_file(std::int64_t row) const { return dir_ + "/row-" + std::to_string(row) + ".pts"; }

Result<std::unique_ptr<SourceCache>> SourceCache::create(const SourcePoints& points, const QuadtreePlan& plan,
                                                         const std::string& dir, WorkerPool& pool,
                                                         const std::function<void(std::int64_t)>& rows_done) {
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if (ec) return Error{"cannot create " + dir + ": " + ec.message()};
  std::unique_ptr<SourceCache> cache(new SourceCache(plan, dir));
  const std::int64_t columns = plan.finest_tile_columns(), rows = plan.finest_tile_rows();
  const double tile_m = plan.tile_size_m(plan.finest_level);
  std::atomic<std::int64_t> written{0};
  Status status = pool.run(rows, [&](std::int64_t row) -> Status {
    const FrameRect rect{plan.origin_x_m, plan.origin_y_m + static_cast<double>(row) * tile_m,
                         plan.origin_x_m + static_cast<double>(columns) * tile_m,
                         plan.origin_y_m + static_cast<double>(row + 1) * tile_m};
    auto found = points.in_rect(rect);
    if (!found) return found.take_error();
    std::vector<std::vector<SourcePoint>> by_column(static_cast<std::size_t>(columns));
    for (const SourcePoint& p : found->points) {
      const bool mine = row == bucket(p.y_m - plan.origin_y_m, tile_m, rows);  // each sample in one row file
      if (mine) by_column[static_cast<std::size_t>(bucket(p.x_m - plan.origin_x_m, tile_m, columns))].push_back(p);
    }
    std::vector<std::uint64_t> offsets{0};
    for (const auto& c : by_column) offsets.push_back(offsets.back() + c.size());
    const std::string path = cache->row_file(row);
    File out{std::fopen(path.c_str(), "wb")};
    if (!out.f) return Error{os_error("create", path)};
    bool ok = write_all(offsets, out.f);
    for (const auto& c : by_column) ok = ok && write_all(c, out.f);
    if (!ok || std::fflush(out.f) != 0) return Error{os_error("write", path)};
    rows_done(++written);
    return Ok{};
  });
  if (!status) return status.take_error();
  return cache;
}

Status SourceCache::for_each_in_tile(const formats::TileKey& key, const Chunk& chunk, double margin_m) const {
  const std::int64_t span = std::int64_t{1} << (plan_.finest_level - key.level);
  const std::int64_t columns = plan_.finest_tile_columns(), rows = plan_.finest_tile_rows();
  const std::int64_t c0 = std::max<std::int64_t>(key.x * span - 1, 0), c1 = std::min((key.x + 1) * span, columns - 1);
  const std::int64_t r0 = std::max<std::int64_t>(key.y * span - 1, 0), r1 = std::min((key.y + 1) * span, rows - 1);
  const double size_m = plan_.tile_size_m(key.level);
  // Within the data box: beyond it the tile holds the posts' clamped edge (as check measures).
  const SurfaceInfo& box = plan_.surface;
  const FrameRect square{std::max(plan_.tile_origin_x_m(key) - margin_m, box.data_min_x_m),
                         std::max(plan_.tile_origin_y_m(key) - margin_m, box.data_min_y_m),
                         std::min(plan_.tile_origin_x_m(key) + size_m + margin_m, box.data_max_x_m),
                         std::min(plan_.tile_origin_y_m(key) + size_m + margin_m, box.data_max_y_m)};
  std::vector<std::uint64_t> offsets(static_cast<std::size_t>(columns + 1));
  std::vector<SourcePoint> samples;
  for (std::int64_t row = r0; row <= r1; ++row) {
    const std::string path = row_file(row);
    File in{std::fopen(path.c_str(), "rb")};
    if (!in.f) return Error{os_error("open", path)};
    if (!read_all(offsets, in.f))
      return Error{"the source sample cache " + path + " is truncated"};
    const std::uint64_t first = offsets[static_cast<std::size_t>(c0)], last = offsets[static_cast<std::size_t>(c1 + 1)];
    samples.resize(last - first);
    const long at = static_cast<long>(offsets.size() * sizeof(std::uint64_t) + first * sizeof(SourcePoint));
    if (std::fseek(in.f, at, SEEK_SET) != 0 || !read_all(samples, in.f))
      return Error{"the source sample cache " + path + " is truncated"};
    std::erase_if(samples, [&](const SourcePoint& p) { return !square.contains(p.x_m, p.y_m); });
    if (Status s = chunk(samples); !s) return s;
  }
  return Ok{};
}

}  // namespace fvss::pipeline::truth
