#include "tests/runtime/support/analytic_database.h"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <vector>

#include "formats/manifest_io.h"
#include "formats/tile_codec.h"
#include "formats/vertex_attributes.h"

namespace fvss::test {

double hills_m(double x_m, double y_m) {
  return 600 + 250 * std::sin(x_m / 1300.0) * std::cos(y_m / 1700.0) + 120 * std::sin((x_m + 2 * y_m) / 530.0) +
         40 * std::cos((3 * x_m - y_m) / 190.0);
}

namespace {

// The function on the finest sample grid of the whole database, computed once.
class FinestGrid {
 public:
  FinestGrid(const AnalyticSpec& spec, double spacing, std::uint32_t samples)
      : side_(samples + 1), values_(std::size_t{side_} * side_) {
    for (std::uint32_t t = 0; t < side_; ++t)
      for (std::uint32_t s = 0; s < side_; ++s)
        values_[std::size_t{t} * side_ + s] = spec.height_m(spec.origin_x_m + s * spacing, spec.origin_y_m + t * spacing);
  }
  double at(std::uint32_t s, std::uint32_t t) const { return values_[std::size_t{t} * side_ + s]; }

 private:
  std::uint32_t side_;
  std::vector<double> values_;
};

struct Surface {
  std::vector<double> post_heights;  // posts_per_side^2, row-major from the south-west
  double min_m = 0, max_m = 0;
};

// Max |mesh - function| over every finest sample of the tile; the mesh splits each cell along
// its south-west to north-east diagonal, as the indices do.
double measure_error(const std::vector<double>& posts, int p, std::uint32_t step, std::uint32_t s0,
                     std::uint32_t t0, const FinestGrid& grid) {
  double worst = 0;
  const std::uint32_t span = (p - 1) * step;
  for (std::uint32_t t = 0; t <= span; ++t)
    for (std::uint32_t s = 0; s <= span; ++s) {
      const std::uint32_t i = std::min(s / step, std::uint32_t(p - 2)), j = std::min(t / step, std::uint32_t(p - 2));
      const double fu = double(s - i * step) / step, fv = double(t - j * step) / step;
      const double h00 = posts[j * p + i], h10 = posts[j * p + i + 1];
      const double h01 = posts[(j + 1) * p + i], h11 = posts[(j + 1) * p + i + 1];
      const double mesh = fu >= fv ? h00 + fu * (h10 - h00) + fv * (h11 - h10) : h00 + fv * (h01 - h00) + fu * (h11 - h01);
      worst = std::max(worst, std::abs(mesh - grid.at(s0 + s, t0 + t)));
    }
  return worst;
}


// Quantised heights: a step fine enough that quantisation stays a small part of the error.
struct Quantiser {
  double offset_m, step_m;
  std::uint16_t operator()(double h) const {
    return static_cast<std::uint16_t>(std::clamp(std::lround((h - offset_m) / step_m), 0L, 65535L));
  }
  double height(std::uint16_t q) const { return offset_m + q * step_m; }
};

void add_skirts(formats::Tile& tile, int p, double depth_m, const Quantiser& quantise) {
  std::vector<std::uint32_t> ring;  // border posts counter-clockwise seen from above
  for (int i = 0; i < p; ++i) ring.push_back(i);
  for (int j = 1; j < p; ++j) ring.push_back(j * p + p - 1);
  for (int i = p - 2; i >= 0; --i) ring.push_back((p - 1) * p + i);
  for (int j = p - 2; j >= 1; --j) ring.push_back(j * p);
  const std::uint32_t first_skirt = static_cast<std::uint32_t>(tile.mesh.vertices.size());
  for (std::uint32_t top : ring) {
    formats::MeshVertex lowered = tile.mesh.vertices[top];
    lowered.height_q = quantise(quantise.height(lowered.height_q) - depth_m);
    tile.mesh.vertices.push_back(lowered);
  }
  const std::uint32_t n = static_cast<std::uint32_t>(ring.size());
  for (std::uint32_t k = 0; k < n; ++k) {
    const std::uint32_t a = ring[k], b = ring[(k + 1) % n];
    const std::uint32_t a_low = first_skirt + k, b_low = first_skirt + (k + 1) % n;
    // Facing outwards: counter-clockwise seen from outside the tile.
    for (std::uint32_t index : {a_low, b_low, b, a_low, b, a}) tile.mesh.indices.push_back(index);
  }
}

formats::Tile build_tile(const AnalyticSpec& spec, const FinestGrid& grid, const formats::TileKey& key,
                         double spacing, double skirt_depth_m) {
  const int p = spec.posts_per_side;
  const int finest = spec.levels - 1;
  const std::uint32_t step = 1u << (finest - key.level);
  const std::uint32_t s0 = key.x * (p - 1) * step, t0 = key.y * (p - 1) * step;
  formats::Tile tile;
  tile.key = key;
  tile.sample_spacing_m = spacing;
  tile.post_step = step;
  tile.posts_per_side = static_cast<std::uint16_t>(p);
  tile.origin_x_m = spec.origin_x_m + s0 * spacing;
  tile.origin_y_m = spec.origin_y_m + t0 * spacing;

  std::vector<double> posts(std::size_t(p) * p);
  for (int j = 0; j < p; ++j)
    for (int i = 0; i < p; ++i) posts[j * p + i] = grid.at(s0 + i * step, t0 + j * step);
  const auto [lo, hi] = std::minmax_element(posts.begin(), posts.end());
  const double floor_m = std::floor(*lo - skirt_depth_m - 1);
  const Quantiser quantise{floor_m, std::max(0.001, (*hi + 1 - floor_m) / 65000.0)};
  tile.mesh.height_offset_m = quantise.offset_m;
  tile.mesh.height_step_m = quantise.step_m;
  for (double& h : posts) h = quantise.height(quantise(h));  // the error is measured as drawn

  // Normals from the function's gradient, by central differences one finest sample wide.
  for (int j = 0; j < p; ++j)
    for (int i = 0; i < p; ++i) {
      const double x = tile.origin_x_m + i * step * spacing, y = tile.origin_y_m + j * step * spacing;
      const double dx = (spec.height_m(x + spacing, y) - spec.height_m(x - spacing, y)) / (2 * spacing);
      const double dy = (spec.height_m(x, y + spacing) - spec.height_m(x, y - spacing)) / (2 * spacing);
      const double len = std::sqrt(dx * dx + dy * dy + 1);
      formats::MeshVertex vertex{i * step, j * step, quantise(posts[j * p + i]), {}};
      vertex.normal_oct = formats::encode_oct_normal(-dx / len, -dy / len, 1 / len);
      tile.mesh.vertices.push_back(vertex);
    }
  for (int j = 0; j + 1 < p; ++j)
    for (int i = 0; i + 1 < p; ++i) {
      const std::uint32_t a = j * p + i, b = a + 1, c = a + p, d = c + 1;
      for (std::uint32_t index : {a, b, d, a, d, c}) tile.mesh.indices.push_back(index);
    }
  tile.mesh.surface_vertex_count = static_cast<std::uint32_t>(tile.mesh.vertices.size());
  tile.mesh.surface_index_count = static_cast<std::uint32_t>(tile.mesh.indices.size());
  if (skirt_depth_m > 0) add_skirts(tile, p, skirt_depth_m, quantise);

  tile.measured_error_m = static_cast<float>(measure_error(posts, p, step, s0, t0, grid));
  const auto [qlo, qhi] = std::minmax_element(posts.begin(), posts.end());
  tile.min_height_m = static_cast<float>(*qlo);
  tile.max_height_m = static_cast<float>(*qhi);
  if (key.level < finest)
    for (const formats::TileKey& child : key.children()) tile.child_paths.push_back(formats::tile_path(child));
  return tile;
}

}  // namespace

double AnalyticDatabase::sample_spacing_m() const {
  const double finest_side = static_cast<double>(std::uint64_t{1} << (spec_.levels - 1));
  return spec_.root_size_m / ((spec_.posts_per_side - 1) * finest_side);
}

AnalyticDatabase::AnalyticDatabase(AnalyticSpec spec) : spec_(std::move(spec)) {
  assert(spec_.levels >= 1 && spec_.posts_per_side >= 3 && spec_.height_m);
  const int p = spec_.posts_per_side;
  const int finest = spec_.levels - 1;
  const double spacing = sample_spacing_m();
  const std::uint32_t samples = std::uint32_t(p - 1) << finest;
  const FinestGrid grid(spec_, spacing, samples);

  // First the unquantised errors: the coarsest error sets the skirt depth every tile uses.
  std::vector<double> level_error(spec_.levels, 0.0);
  for (int level = 0; level < spec_.levels; ++level) {
    const std::uint32_t step = 1u << (finest - level), side = 1u << level;
    for (std::uint32_t y = 0; y < side; ++y)
      for (std::uint32_t x = 0; x < side; ++x) {
        std::vector<double> posts(std::size_t(p) * p);
        const std::uint32_t s0 = x * (p - 1) * step, t0 = y * (p - 1) * step;
        for (int j = 0; j < p; ++j)
          for (int i = 0; i < p; ++i) posts[j * p + i] = grid.at(s0 + i * step, t0 + j * step);
        level_error[level] = std::max(level_error[level], measure_error(posts, p, step, s0, t0, grid));
      }
  }
  skirt_depth_m_ = spec_.skirts ? *std::max_element(level_error.begin(), level_error.end()) * 2 + 1 : 0;

  manifest_.name = "analytic";
  manifest_.root_origin_x_m = spec_.origin_x_m;
  manifest_.root_origin_y_m = spec_.origin_y_m;
  manifest_.root_size_m = spec_.root_size_m;
  manifest_.posts_per_side = static_cast<std::uint16_t>(p);
  manifest_.data_min_x_m = spec_.origin_x_m;
  manifest_.data_min_y_m = spec_.origin_y_m;
  manifest_.data_max_x_m = spec_.origin_x_m + spec_.root_size_m;
  manifest_.data_max_y_m = spec_.origin_y_m + spec_.root_size_m;
  manifest_.min_height_m = 1e300;
  manifest_.max_height_m = -1e300;
  manifest_.root_tile = formats::tile_path({});
  manifest_.created_by = "fvss tests (analytic)";
  for (int level = 0; level < spec_.levels; ++level) {
    formats::LevelInfo info;
    info.level = level;
    info.tile_size_m = spec_.root_size_m / double(1u << level);
    info.post_spacing_m = spacing * double(1u << (finest - level));
    const std::uint32_t side = 1u << level;
    for (std::uint32_t y = 0; y < side; ++y)
      for (std::uint32_t x = 0; x < side; ++x) {
        const formats::TileKey key{level, x, y};
        formats::Tile tile = build_tile(spec_, grid, key, spacing, skirt_depth_m_);
        info.max_measured_error_m = std::max<double>(info.max_measured_error_m, tile.measured_error_m);
        info.triangle_count += tile.mesh.surface_index_count / 3;
        info.bytes += approximate_file_bytes(tile);
        manifest_.min_height_m = std::min<double>(manifest_.min_height_m, tile.min_height_m);
        manifest_.max_height_m = std::max<double>(manifest_.max_height_m, tile.max_height_m);
        tiles_.emplace(key, std::move(tile));
      }
    info.tile_count = std::uint64_t{side} * side;
    info.error_budget_m = info.max_measured_error_m;
    manifest_.tile_count += info.tile_count;
    manifest_.levels.push_back(info);
  }
  for (auto& [key, tile] : tiles_) tile.error_budget_m = static_cast<float>(manifest_.levels[key.level].error_budget_m);
}

void write_database(const AnalyticDatabase& database, const std::filesystem::path& directory) {
  formats::Manifest manifest = database.manifest();
  for (auto& level : manifest.levels) level.bytes = 0;
  for (const auto& [key, tile] : database.tiles()) {
    const std::vector<std::uint8_t> bytes = formats::encode_tile(tile);
    const auto path = directory / formats::tile_path(key);
    std::filesystem::create_directories(path.parent_path());
    std::ofstream out(path, std::ios::binary);
    out.write(reinterpret_cast<const char*>(bytes.data()), static_cast<std::streamsize>(bytes.size()));
    if (!out) std::abort();
    manifest.levels[key.level].bytes += bytes.size();
  }
  std::ofstream(directory / "manifest.json") << formats::write_manifest_json(manifest);
}

std::uint64_t approximate_file_bytes(const formats::Tile& tile) {
  std::uint64_t bytes = 128 + tile.mesh.vertices.size() * sizeof(formats::MeshVertex) + tile.mesh.indices.size() * 4;
  for (const auto& path : tile.child_paths) bytes += path.size() + 2;
  return bytes;
}

Result<paging::LoadedTile> AnalyticLoader::load(const formats::TileKey& key) {
  {
    std::lock_guard lock(mutex_);
    ++loads_[key];
  }
  ++total_;
  const std::string path = formats::tile_path(key);
  if (missing.count(key)) return Error{path + ": no such file"};
  if (corrupt.count(key)) return Error{path + ": bad magic (not an FVSS tile)"};
  const auto found = database_.tiles().find(key);
  if (found == database_.tiles().end()) return Error{path + ": no such file"};
  paging::LoadedTile loaded;
  loaded.tile = std::make_shared<const formats::Tile>(found->second);
  loaded.bytes_read = approximate_file_bytes(found->second);
  return loaded;
}

int AnalyticLoader::loads(const formats::TileKey& key) const {
  std::lock_guard lock(mutex_);
  const auto it = loads_.find(key);
  return it == loads_.end() ? 0 : it->second;
}

}  // namespace fvss::test
