#include "pipeline/assembly/sample_cache.h"
#include "pipeline/assembly/input_digests.h"

#include <fcntl.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstring>
#include <limits>
#include <span>

namespace fvss::pipeline {
namespace {

// Rows resampled per work item: large enough that a source window read is efficient, small
// enough that two workers hold a few MiB (8193 columns x 64 rows x 4 B = 2 MiB each).
constexpr std::int64_t kStripRows = 64;

Status write_all(int fd, const void* data, std::size_t bytes, std::int64_t offset) {
  const char* p = static_cast<const char*>(data);
  while (bytes > 0) {
    const ssize_t n = ::pwrite(fd, p, bytes, offset);
    if (n < 0) {
      if (errno == EINTR) continue;
      return Error{std::string("cannot write the sample cache: ") + std::strerror(errno)};
    }
    p += n;
    bytes -= static_cast<std::size_t>(n);
    offset += n;
  }
  return Ok{};
}

Status read_all(int fd, void* data, std::size_t bytes, std::int64_t offset) {
  char* p = static_cast<char*>(data);
  while (bytes > 0) {
    const ssize_t n = ::pread(fd, p, bytes, offset);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) return Error{std::string("cannot read the sample cache: ") + (n < 0 ? std::strerror(errno) : "short file")};
    p += n;
    bytes -= static_cast<std::size_t>(n);
    offset += n;
  }
  return Ok{};
}

// The finest tile columns whose interior holds a covered post of a strip (rows from row0, all
// in one row of tiles); posts on tile edges count for no tile.
std::vector<std::uint8_t> covered_tiles(const std::vector<std::uint8_t>& covered, std::int64_t row0, int rows,
                                        std::int64_t columns, std::uint32_t tile_columns) {
  std::vector<std::uint8_t> tiles(tile_columns, 0);
  for (int r = 0; r < rows; ++r) {
    if ((row0 + r) % kTileIntervals == 0) continue;
    const std::uint8_t* row = covered.data() + static_cast<std::size_t>(r) * static_cast<std::size_t>(columns);
    for (std::int64_t c = 1; c < columns; ++c)
      if (row[c] && c % kTileIntervals != 0) tiles[static_cast<std::size_t>(c / kTileIntervals)] = 1;
  }
  return tiles;
}

// The finest tiles this rank's strips cover, united over the ranks.
std::shared_ptr<const TileCoverage> merge_strips(const QuadtreePlan& plan, std::int64_t strip_rows,
                                                 const std::vector<std::vector<std::uint8_t>>& strip_tiles,
                                                 Cluster& cluster) {
  const std::uint32_t columns = plan.finest_tile_columns(), rows = plan.finest_tile_rows();
  std::vector<std::uint8_t> cells(static_cast<std::size_t>(columns) * rows, 0);
  for (std::size_t strip = 0; strip < strip_tiles.size(); ++strip) {
    const auto y = static_cast<std::uint32_t>(static_cast<std::int64_t>(strip) * strip_rows / kTileIntervals);
    for (std::uint32_t x = 0; x < strip_tiles[strip].size(); ++x)
      if (strip_tiles[strip][x] && y < rows) cells[static_cast<std::size_t>(y) * columns + x] = 1;
  }
  cluster.bitwise_or(cells);
  auto coverage = std::make_shared<TileCoverage>(plan.finest_level, columns, rows);
  for (std::uint32_t y = 0; y < rows; ++y)
    for (std::uint32_t x = 0; x < columns; ++x)
      if (cells[static_cast<std::size_t>(y) * columns + x]) coverage->cover(x, y);
  return coverage;
}

std::string os_error(const char* what, const std::string& path) {
  return std::string("cannot ") + what + " " + path + ": " + std::strerror(errno);
}

// The file opened by every rank, or the first rank's failure on all of them (none left open).
Result<int> open_everywhere(Cluster& cluster, const std::string& path, int flags) {
  const int fd = ::open(path.c_str(), flags | O_CLOEXEC);
  if (Status s = cluster.agree(fd < 0 ? Status(Error{os_error("open", path)}) : Status(Ok{})); !s) {
    if (fd >= 0) ::close(fd);
    return s.take_error();
  }
  return fd;
}

}  // namespace

std::int64_t SampleCache::strip_count(const QuadtreePlan& plan) { return (plan.grid_rows + kStripRows - 1) / kStripRows; }

Result<SampleCache> SampleCache::create(const ElevationSurface& surface, const QuadtreePlan& plan,
                                        const std::string& path, Cluster& cluster, WorkerPool& pool,
                                        const std::function<void(std::int64_t)>& on_strips) {
  const std::int64_t bytes = plan.grid_columns * plan.grid_rows * static_cast<std::int64_t>(sizeof(float));
  Status created = Ok{};
  if (cluster.is_root()) {
    const int fd = ::open(path.c_str(), O_RDWR | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
    if (fd < 0) created = Error{os_error("create", path)};
    else if (::ftruncate(fd, bytes) != 0) created = Error{os_error("size", path)};
    if (fd >= 0 && ::close(fd) != 0 && created) created = Error{os_error("close", path)};
  }
  if (Status s = cluster.agree(std::move(created)); !s) return s.take_error();
  auto opened = open_everywhere(cluster, path, O_WRONLY);
  if (!opened) return opened.take_error();
  const int out = *opened;
  const std::int64_t strips = strip_count(plan);
  std::vector<HeightRange> ranges(static_cast<std::size_t>(strips),
                                  {std::numeric_limits<double>::infinity(), -std::numeric_limits<double>::infinity()});
  // A strip lies within one row of finest tiles (kTileIntervals is a multiple of kStripRows).
  static_assert(kTileIntervals % kStripRows == 0);
  std::vector<std::vector<std::uint8_t>> strip_tiles(static_cast<std::size_t>(strips));
  const std::uint32_t tile_columns = plan.finest_tile_columns(), tile_rows = plan.finest_tile_rows();
  std::vector<std::uint64_t> digests(static_cast<std::size_t>(tile_columns) * tile_rows, 0);
  Status status = cluster.run(pool, strips, [&](std::int64_t strip) -> Status {
    const std::int64_t row0 = strip * kStripRows;
    const int rows = static_cast<int>(std::min(kStripRows, plan.grid_rows - row0));
    GridWindow window{plan.origin_x_m, plan.origin_y_m + static_cast<double>(row0) * plan.spacing_m,
                      plan.spacing_m, static_cast<int>(plan.grid_columns), rows};
    std::vector<std::uint8_t> covered;
    auto grid = surface.sample_covered(window, covered);
    if (!grid) return grid.take_error();
    if (covered.size() != static_cast<std::size_t>(window.columns) * static_cast<std::size_t>(rows))
      return Error{"the elevation surface returned a coverage of the wrong size"};
    strip_tiles[static_cast<std::size_t>(strip)] = covered_tiles(covered, row0, rows, window.columns, plan.finest_tile_columns());
    if (grid->heights_m.size() != static_cast<std::size_t>(window.columns) * static_cast<std::size_t>(rows))
      return Error{"the elevation surface returned a grid of the wrong size"};
    HeightRange range{grid->heights_m[0], grid->heights_m[0]};
    for (float h : grid->heights_m) {
      if (!std::isfinite(h)) return Error{"the elevation surface returned a non-finite height"};
      range.min_m = std::min<double>(range.min_m, h);
      range.max_m = std::max<double>(range.max_m, h);
    }
    ranges[static_cast<std::size_t>(strip)] = range;
    add_strip_digests(grid->heights_m, row0, rows, plan.grid_columns, strip, tile_columns, tile_rows, digests);
    return write_all(out, grid->heights_m.data(), grid->heights_m.size() * sizeof(float),
                     row0 * plan.grid_columns * static_cast<std::int64_t>(sizeof(float)));
  }, on_strips);
  const bool closed = ::close(out) == 0;
  if (!status) return status.take_error();
  if (Status s = cluster.agree(closed ? Status(Ok{}) : Status(Error{os_error("write", path)})); !s) return s.take_error();
  auto reading = open_everywhere(cluster, path, O_RDONLY);
  if (!reading) return reading.take_error();
  SampleCache cache(*reading, plan.grid_columns, plan.grid_rows);
  cache.coverage_ = merge_strips(plan, kStripRows, strip_tiles, cluster);
  cluster.sum(std::span<std::uint64_t>(digests));  // each strip added on one rank: the same sum anywhere
  cache.digests_ = std::move(digests);
  double low = std::numeric_limits<double>::infinity(), high = -low;
  for (const HeightRange& r : ranges) low = std::min(low, r.min_m), high = std::max(high, r.max_m);
  cluster.min(std::span<double>(&low, 1));
  cluster.max(std::span<double>(&high, 1));
  cache.range_ = {low + 0.0, high + 0.0};  // -0.0 or +0.0 could win by the reduction's order: one zero
  return cache;
}

SampleCache::SampleCache(SampleCache&& other) noexcept
    : fd_(other.fd_), columns_(other.columns_), rows_(other.rows_), range_(other.range_),
      coverage_(std::move(other.coverage_)), digests_(std::move(other.digests_)) {
  other.fd_ = -1;
}

SampleCache::~SampleCache() {
  if (fd_ >= 0) ::close(fd_);
}

// Clamps each requested row and column into the stored grid: a row is read once as its
// in-grid span, and the columns beyond either edge repeat the edge sample.
Status SampleCache::read(SampleBlock& block) const {
  block.heights_m.resize(static_cast<std::size_t>(block.columns) * static_cast<std::size_t>(block.rows));
  const std::int64_t last = block.first_column + block.columns - 1;
  std::int64_t lo = std::max<std::int64_t>(block.first_column, 0);
  std::int64_t hi = std::min<std::int64_t>(last, columns_ - 1);
  if (lo > hi) lo = hi = block.first_column > columns_ - 1 ? columns_ - 1 : 0;  // wholly outside
  const std::int64_t lead = std::clamp<std::int64_t>(lo - block.first_column, 0, block.columns - 1);
  const std::int64_t span = std::min<std::int64_t>(hi - lo + 1, block.columns - lead);
  for (int r = 0; r < block.rows; ++r) {
    const std::int64_t row = std::clamp<std::int64_t>(block.first_row + r, 0, rows_ - 1);
    float* out = block.heights_m.data() + static_cast<std::size_t>(r) * static_cast<std::size_t>(block.columns);
    Status s = read_all(fd_, out + lead, static_cast<std::size_t>(span) * sizeof(float),
                        (row * columns_ + lo) * static_cast<std::int64_t>(sizeof(float)));
    if (!s) return s;
    std::fill(out, out + lead, out[lead]);
    std::fill(out + lead + span, out + block.columns, out[lead + span - 1]);
  }
  return Ok{};
}

}  // namespace fvss::pipeline
