#include "pipeline/truth/source_cache.h"

#include "pipeline/common/digest.h"

#include <algorithm>
#include <atomic>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <system_error>
#include <unordered_map>
#include <vector>

namespace fvss::pipeline::truth {
namespace {

// A row file: 2 columns + 1 u64 offsets in samples (per column: where it starts and where its
// band ends; then the end of the last), then the samples, column by column, band first.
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

static_assert(sizeof(SourcePoint) == 3 * sizeof(double), "digested as bytes: no padding");

std::int64_t bucket(double offset_m, double tile_m, std::int64_t count) {
  return std::clamp(static_cast<std::int64_t>(std::floor(offset_m / tile_m)), std::int64_t{0}, count - 1);
}

}  // namespace

SourceCache::SourceCache(const QuadtreePlan& plan, std::string dir)
    : plan_(plan),
      dir_(std::move(dir)),
      block_m_(plan.tile_size_m(plan.finest_level) / kBlocksPerTile),
      block_columns_(std::int64_t{plan.finest_tile_columns()} * kBlocksPerTile),
      block_rows_(std::int64_t{plan.finest_tile_rows()} * kBlocksPerTile),
      band_m_(2 * plan.vertex_unit_m() + 2 * kEdgeSlackM),
      blocks_(static_cast<std::size_t>(block_columns_ * block_rows_)) {}

// The finest tile first, as the row files bucket, then the block in it: a sample's block is
// always in its own row's file (each row's thread writes only its blocks).
std::int64_t SourceCache::block_of(double x_m, double y_m) const {
  const double tile_m = plan_.tile_size_m(plan_.finest_level);
  const std::int64_t tc = bucket(x_m - plan_.origin_x_m, tile_m, plan_.finest_tile_columns());
  const std::int64_t tr = bucket(y_m - plan_.origin_y_m, tile_m, plan_.finest_tile_rows());
  const std::int64_t bc = bucket(x_m - plan_.origin_x_m - static_cast<double>(tc) * tile_m, block_m_, kBlocksPerTile);
  const std::int64_t br = bucket(y_m - plan_.origin_y_m - static_cast<double>(tr) * tile_m, block_m_, kBlocksPerTile);
  return (tc * kBlocksPerTile + bc) + (tr * kBlocksPerTile + br) * block_columns_;
}

// Least squares in each block, about its centre (well conditioned), then the residuals.
void SourceCache::summarise(std::span<const SourcePoint> points) {
  struct Sums {
    double n = 0, x = 0, y = 0, z = 0, xx = 0, xy = 0, yy = 0, xz = 0, yz = 0;
  };
  std::unordered_map<std::int64_t, Sums> sums;
  const auto centred = [&](std::int64_t b, const SourcePoint& p, double& x, double& y) {
    x = p.x_m - (plan_.origin_x_m + (static_cast<double>(b % block_columns_) + 0.5) * block_m_);
    y = p.y_m - (plan_.origin_y_m + (static_cast<double>(b / block_columns_) + 0.5) * block_m_);
  };
  for (const SourcePoint& p : points) {
    const std::int64_t b = block_of(p.x_m, p.y_m);
    double x, y;
    centred(b, p, x, y);
    Sums& s = sums[b];
    s.n += 1, s.x += x, s.y += y, s.z += p.z_m, s.xx += x * x, s.xy += x * y, s.yy += y * y, s.xz += x * p.z_m,
        s.yz += y * p.z_m;
  }
  for (const auto& [b, s] : sums) {
    SampleBlock& block = blocks_[static_cast<std::size_t>(b)];
    block.samples = static_cast<std::uint32_t>(s.n);
    // Normal equations of z = a + bx x + by y; a level plane through the mean when degenerate
    // (a row of samples): the residual then says how far that is.
    const auto det3 = [](const double (&a)[3][3]) {
      return a[0][0] * (a[1][1] * a[2][2] - a[1][2] * a[2][1]) - a[0][1] * (a[1][0] * a[2][2] - a[1][2] * a[2][0]) +
             a[0][2] * (a[1][0] * a[2][1] - a[1][1] * a[2][0]);
    };
    const double m[3][3] = {{s.n, s.x, s.y}, {s.x, s.xx, s.xy}, {s.y, s.xy, s.yy}};
    const double det = det3(m);
    block.z_m = s.z / s.n;
    if (std::abs(det) > 1e-9 * s.n * s.n * s.n * block_m_ * block_m_ * block_m_ * block_m_) {
      const double r[3] = {s.z, s.xz, s.yz};
      double solution[3];
      for (int k = 0; k < 3; ++k) {  // Cramer's rule
        double c[3][3];
        for (int i = 0; i < 3; ++i)
          for (int j = 0; j < 3; ++j) c[i][j] = j == k ? r[i] : m[i][j];
        solution[k] = det3(c) / det;
      }
      block.z_m = solution[0], block.dz_dx = solution[1], block.dz_dy = solution[2];
    }
  }
  for (const SourcePoint& p : points) {
    const std::int64_t b = block_of(p.x_m, p.y_m);
    double x, y;
    centred(b, p, x, y);
    SampleBlock& block = blocks_[static_cast<std::size_t>(b)];
    block.residual_m = std::max(block.residual_m, std::abs(p.z_m - (block.z_m + block.dz_dx * x + block.dz_dy * y)));
  }
}

void SourceCache::unite_blocks(Cluster& cluster) {
  if (cluster.ranks() == 1) return;
  constexpr std::size_t kFields = 5;
  // -0.0 where this rank summarised nothing: x + -0.0 is x exactly for every x (+0.0 would turn
  // a -0.0 slope into +0.0), so each block arrives bit for bit from the rank that made it.
  std::vector<double> packed(blocks_.size() * kFields, -0.0);
  for (std::size_t b = 0; b < blocks_.size(); ++b) {
    const SampleBlock& k = blocks_[b];
    if (k.samples == 0) continue;
    const double fields[kFields] = {static_cast<double>(k.samples), k.z_m, k.dz_dx, k.dz_dy, k.residual_m};
    std::copy(fields, fields + kFields, packed.begin() + static_cast<std::ptrdiff_t>(b * kFields));
  }
  cluster.sum(packed);
  for (std::size_t b = 0; b < blocks_.size(); ++b) {
    const double* f = packed.data() + b * kFields;
    blocks_[b] = f[0] > 0 ? SampleBlock{static_cast<std::uint32_t>(f[0]), f[1], f[2], f[3], f[4]} : SampleBlock{};
  }
}

std::string SourceCache::row_file(std::int64_t row) const { return dir_ + "/row-" + std::to_string(row) + ".pts"; }

Result<std::unique_ptr<SourceCache>> SourceCache::create(const SourcePoints& points, const QuadtreePlan& plan,
                                                         const std::string& dir, Cluster& cluster, WorkerPool& pool,
                                                         const std::function<void(std::int64_t)>& rows_done) {
  std::error_code ec;
  if (cluster.is_root()) std::filesystem::create_directories(dir, ec);
  if (Status s = cluster.agree(ec ? Status(Error{"cannot create " + dir + ": " + ec.message()}) : Status(Ok{})); !s)
    return s.take_error();
  std::unique_ptr<SourceCache> cache(new SourceCache(plan, dir));
  cache->digests_.assign(static_cast<std::size_t>(plan.finest_tile_columns()) * plan.finest_tile_rows(), 0);
  const std::int64_t columns = plan.finest_tile_columns(), rows = plan.finest_tile_rows();
  const double tile_m = plan.tile_size_m(plan.finest_level);
  Status status = cluster.run(pool, rows, [&](std::int64_t row) -> Status {
    const FrameRect rect{plan.origin_x_m, plan.origin_y_m + static_cast<double>(row) * tile_m,
                         plan.origin_x_m + static_cast<double>(columns) * tile_m,
                         plan.origin_y_m + static_cast<double>(row + 1) * tile_m};
    auto found = points.in_rect(rect, SourcePoints::Placement::kInterpolated);
    if (!found) return found.take_error();
    std::vector<std::vector<SourcePoint>> by_column(static_cast<std::size_t>(columns));
    for (const SourcePoint& p : found->points) {
      const bool mine = row == bucket(p.y_m - plan.origin_y_m, tile_m, rows);  // each sample in one row file
      if (mine) by_column[static_cast<std::size_t>(bucket(p.x_m - plan.origin_x_m, tile_m, columns))].push_back(p);
    }
    for (const auto& c : by_column) cache->summarise(c);  // a column's blocks are its own tile's
    for (std::size_t c = 0; c < by_column.size(); ++c)
      cache->digests_[static_cast<std::size_t>(row) * by_column.size() + c] =
          fnv1a(by_column[c].data(), by_column[c].size() * sizeof(SourcePoint));
    // Each column's samples within band_m of its square's edges first, then the others: a
    // neighbour reads only the band (for_each_in_tile).
    std::vector<std::uint64_t> offsets{0};
    for (std::size_t c = 0; c < by_column.size(); ++c) {
      const double x0 = plan.origin_x_m + static_cast<double>(c) * tile_m;
      const double y0 = plan.origin_y_m + static_cast<double>(row) * tile_m;
      const auto in_band = [&](const SourcePoint& p) {
        return p.x_m - x0 < cache->band_m_ || x0 + tile_m - p.x_m < cache->band_m_ || p.y_m - y0 < cache->band_m_ ||
               y0 + tile_m - p.y_m < cache->band_m_;
      };
      const std::uint64_t start = offsets.back();
      const auto band_end = std::stable_partition(by_column[c].begin(), by_column[c].end(), in_band);
      offsets.push_back(start + static_cast<std::uint64_t>(band_end - by_column[c].begin()));
      offsets.push_back(start + by_column[c].size());
    }
    const std::string path = cache->row_file(row);
    File out{std::fopen(path.c_str(), "wb")};
    if (!out.f) return Error{os_error("create", path)};
    bool ok = write_all(offsets, out.f);
    for (const auto& c : by_column) ok = ok && write_all(c, out.f);
    if (!ok || std::fflush(out.f) != 0) return Error{os_error("write", path)};
    if (std::fclose(out.f) != 0) {
      out.f = nullptr;
      return Error{os_error("write", path)};
    }
    out.f = nullptr;
    return Ok{};
  }, rows_done);
  if (!status) return status.take_error();
  cache->unite_blocks(cluster);
  cluster.sum(std::span<std::uint64_t>(cache->digests_));  // each tile's written by one rank, 0 elsewhere
  return cache;
}

Status SourceCache::for_each_in_tile(const formats::TileKey& key, const Chunk& chunk, double margin_m,
                                     const TileFilter& wanted) const {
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
  // The neighbours' finest tiles around the tile: only their bands, which hold every sample
  // of theirs within margin_m of the tile (margin_m <= band_m_ - kEdgeSlackM; else all).
  const bool bands_suffice = margin_m + kEdgeSlackM <= band_m_;
  std::vector<std::uint64_t> offsets(static_cast<std::size_t>(2 * columns + 1));
  std::vector<SourcePoint> samples, run;
  for (std::int64_t row = r0; row <= r1; ++row) {
    const std::string path = row_file(row);
    File in{std::fopen(path.c_str(), "rb")};
    if (!in.f) return Error{os_error("open", path)};
    if (!read_all(offsets, in.f)) return Error{"the source sample cache " + path + " is truncated"};
    samples.clear();
    for (std::int64_t c = c0; c <= c1; ++c) {
      const bool own = c >= key.x * span && c < (key.x + 1) * span && row >= key.y * span && row < (key.y + 1) * span;
      if (own && wanted && !wanted(c, row)) continue;
      const std::uint64_t first = offsets[static_cast<std::size_t>(2 * c)];
      const std::uint64_t last = offsets[static_cast<std::size_t>(own || !bands_suffice ? 2 * c + 2 : 2 * c + 1)];
      run.resize(last - first);
      const long at = static_cast<long>(offsets.size() * sizeof(std::uint64_t) + first * sizeof(SourcePoint));
      if (std::fseek(in.f, at, SEEK_SET) != 0 || !read_all(run, in.f))
        return Error{"the source sample cache " + path + " is truncated"};
      for (const SourcePoint& p : run)
        if (square.contains(p.x_m, p.y_m)) samples.push_back(p);
    }
    if (Status s = chunk(samples); !s) return s;
  }
  return Ok{};
}

}  // namespace fvss::pipeline::truth
