#include "tests/formats/tile_fixtures.h"

#include <meshoptimizer.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <numbers>
#include <sstream>

#include "formats/tile_check.h"
#include "formats/vertex_attributes.h"
#include "tests/formats/rtin_fixture.h"

namespace fvss::test {

using formats::MeshVertex;
using formats::Tile;
using formats::TileKey;

Tile golden_tile() {
  Tile tile;
  tile.key = TileKey{2, 1, 3};
  tile.origin_x_m = 1000.5;
  tile.origin_y_m = -2000.25;
  tile.sample_spacing_m = 30;
  tile.post_step = 4;
  tile.posts_per_side = 3;  // u, v in 0..8
  tile.error_budget_m = 2;
  tile.measured_error_m = 1.25f;
  tile.min_height_m = 100;
  tile.max_height_m = 160;
  tile.mesh.height_offset_m = 100;
  tile.mesh.height_step_m = 0.25;
  tile.mesh.vertices = {
      {0, 0, 0, {0, 0}},    {8, 0, 40, {10, -3}},  {8, 8, 240, {-5, 7}},
      {0, 8, 80, {0, 127}}, {3, 5, 160, {-128, 1}},
      {0, 0, 0, {0, 0}},  // skirt copies of the south edge, lowered by the pipeline's rule
      {8, 0, 0, {10, -3}},
  };
  tile.mesh.surface_vertex_count = 5;
  tile.mesh.indices = {0, 1, 4, 1, 2, 4, 2, 3, 4, 3, 0, 4, /* skirt */ 1, 0, 5, 1, 5, 6};
  tile.mesh.surface_index_count = 12;
  tile.child_paths = {"tiles/3/2/6.fvt", "tiles/3/3/7.fvt"};
  tile.extra_sections = {{formats::fourcc("TEST"), {'h', 'e', 'l', 'l', 'o'}}};
  return tile;
}

namespace {

// Deterministic value noise in [-1, 1]: a hash of the lattice point, smoothly interpolated.
double lattice(int x, int y, std::uint32_t seed) {
  std::uint32_t h = seed * 0x9e3779b9u ^ static_cast<std::uint32_t>(x) * 0x85ebca6bu ^
                    static_cast<std::uint32_t>(y) * 0xc2b2ae35u;
  h ^= h >> 16;
  h *= 0x7feb352du;
  h ^= h >> 15;
  return static_cast<double>(h) / 2147483647.5 - 1.0;
}

double value_noise(double x, double y, std::uint32_t seed) {
  const int x0 = static_cast<int>(std::floor(x)), y0 = static_cast<int>(std::floor(y));
  const double fx = x - x0, fy = y - y0;
  const double sx = fx * fx * (3 - 2 * fx), sy = fy * fy * (3 - 2 * fy);
  const double a = lattice(x0, y0, seed), b = lattice(x0 + 1, y0, seed);
  const double c = lattice(x0, y0 + 1, seed), d = lattice(x0 + 1, y0 + 1, seed);
  return (a + (b - a) * sx) + ((c + (d - c) * sx) - (a + (b - a) * sx)) * sy;
}

double fractal_height_m(double u, double v, std::uint32_t seed) {
  double height = 0, amplitude = 400, frequency = 1.0 / 96;
  for (int octave = 0; octave < 6; ++octave) {
    height += amplitude * value_noise(u * frequency, v * frequency, seed + octave);
    amplitude *= 0.45;
    frequency *= 2;
  }
  return 600 + height;
}

struct Grid {
  std::vector<MeshVertex> vertices;
  std::vector<double> heights_m;
};

Grid make_grid(const Tile& tile, std::uint32_t seed) {
  Grid grid;
  const int posts = tile.posts_per_side;
  auto height = [&](int i, int j) { return fractal_height_m(i, j, seed); };
  for (int j = 0; j < posts; ++j)
    for (int i = 0; i < posts; ++i) {
      const double h = height(i, j);
      MeshVertex vertex{static_cast<std::uint32_t>(i), static_cast<std::uint32_t>(j),
                        static_cast<std::uint16_t>(std::lround((h - tile.mesh.height_offset_m) / tile.mesh.height_step_m)),
                        {}};
      const double spacing = tile.sample_spacing_m;
      const auto normal = formats::encode_oct_normal(-(height(i + 1, j) - height(i - 1, j)) / (2 * spacing),
                                                     -(height(i, j + 1) - height(i, j - 1)) / (2 * spacing), 1.0);
      vertex.normal_oct[0] = normal[0];
      vertex.normal_oct[1] = normal[1];
      grid.vertices.push_back(vertex);
      grid.heights_m.push_back(h);
    }
  return grid;
}

// One wall quad under every border edge of the surface, hanging from copies of its vertices.
void add_skirts(Tile& tile, float depth_m) {
  auto& mesh = tile.mesh;
  const std::uint32_t last = tile.posts_per_side - 1u;
  auto on_same_border = [&](const MeshVertex& a, const MeshVertex& b) {
    return (a.u == 0 && b.u == 0) || (a.v == 0 && b.v == 0) || (a.u == last && b.u == last) ||
           (a.v == last && b.v == last);
  };
  std::map<std::uint32_t, std::uint32_t> skirt_of;
  const auto lowered = static_cast<std::uint16_t>(std::lround(depth_m / mesh.height_step_m));
  auto skirt_vertex = [&](std::uint32_t surface) {
    auto [it, inserted] = skirt_of.emplace(surface, static_cast<std::uint32_t>(mesh.vertices.size()));
    if (inserted) {
      MeshVertex copy = mesh.vertices[surface];
      copy.height_q = copy.height_q > lowered ? static_cast<std::uint16_t>(copy.height_q - lowered) : 0;
      mesh.vertices.push_back(copy);
    }
    return it->second;
  };
  // A boundary edge belongs to one triangle only; the simplifier may leave zero-area slivers
  // along the border whose inner edges lie on the border line too.
  std::map<std::pair<std::uint32_t, std::uint32_t>, int> uses;
  for (std::size_t t = 0; t < mesh.surface_index_count; t += 3)
    for (int e = 0; e < 3; ++e) {
      const std::uint32_t a = mesh.indices[t + e], b = mesh.indices[t + (e + 1) % 3];
      ++uses[{std::min(a, b), std::max(a, b)}];
    }
  std::vector<std::uint32_t> skirt_indices;
  for (std::size_t t = 0; t < mesh.surface_index_count; t += 3)
    for (int e = 0; e < 3; ++e) {
      const std::uint32_t a = mesh.indices[t + e], b = mesh.indices[t + (e + 1) % 3];
      if (uses[{std::min(a, b), std::max(a, b)}] != 1 || !on_same_border(mesh.vertices[a], mesh.vertices[b])) continue;
      const std::uint32_t sa = skirt_vertex(a), sb = skirt_vertex(b);
      skirt_indices.insert(skirt_indices.end(), {b, a, sa, b, sa, sb});
    }
  mesh.indices.insert(mesh.indices.end(), skirt_indices.begin(), skirt_indices.end());
}

}  // namespace

Tile terrain_tile(int posts, std::size_t target_triangles, std::uint32_t seed) {
  Tile tile;
  tile.key = TileKey{8, 77, 130};
  tile.origin_x_m = 77 * 30.0 * (posts - 1);
  tile.origin_y_m = 130 * 30.0 * (posts - 1);
  tile.sample_spacing_m = 30;
  tile.post_step = 1;
  tile.posts_per_side = static_cast<std::uint16_t>(posts);
  tile.error_budget_m = 1;
  tile.mesh.height_offset_m = -500;
  tile.mesh.height_step_m = 0.05;
  Grid grid = make_grid(tile, seed);

  std::vector<std::uint32_t> simplified = rtin_triangles(grid.heights_m, posts, target_triangles);
  meshopt_optimizeVertexCache(simplified.data(), simplified.data(), simplified.size(), grid.vertices.size());
  std::vector<MeshVertex> fetched(grid.vertices.size());
  fetched.resize(meshopt_optimizeVertexFetch(fetched.data(), simplified.data(), simplified.size(),
                                             grid.vertices.data(), grid.vertices.size(), sizeof(MeshVertex)));
  tile.mesh.vertices = std::move(fetched);
  tile.mesh.surface_vertex_count = static_cast<std::uint32_t>(tile.mesh.vertices.size());
  tile.mesh.indices = std::move(simplified);
  tile.mesh.surface_index_count = static_cast<std::uint32_t>(tile.mesh.indices.size());
  add_skirts(tile, 50);

  auto [lo, hi] = std::minmax_element(tile.mesh.vertices.begin(), tile.mesh.vertices.begin() + tile.mesh.surface_vertex_count,
                                      [](const MeshVertex& a, const MeshVertex& b) { return a.height_q < b.height_q; });
  tile.min_height_m = static_cast<float>(formats::vertex_height_m(tile.mesh, *lo));
  tile.max_height_m = static_cast<float>(formats::vertex_height_m(tile.mesh, *hi));
  tile.measured_error_m = 0.8f;
  for (const TileKey& child : tile.key.children()) tile.child_paths.push_back(formats::tile_path(child));
  return tile;
}

Tile random_tile(std::mt19937& rng) {
  auto uniform = [&](std::uint32_t lo, std::uint32_t hi) { return std::uniform_int_distribution<std::uint32_t>(lo, hi)(rng); };
  auto real = [&](double lo, double hi) { return std::uniform_real_distribution<double>(lo, hi)(rng); };
  Tile tile;
  tile.key.level = static_cast<int>(uniform(0, formats::kMaxTileLevel));
  const std::uint32_t side_max = static_cast<std::uint32_t>((std::uint64_t{1} << tile.key.level) - 1);
  tile.key.x = uniform(0, side_max);
  tile.key.y = uniform(0, side_max);
  tile.origin_x_m = real(-4e6, 4e6);
  tile.origin_y_m = real(-4e6, 4e6);
  tile.sample_spacing_m = real(0.5, 1000);
  tile.post_step = 1u << uniform(0, 12);
  tile.posts_per_side = static_cast<std::uint16_t>(uniform(2, 1025));
  tile.error_budget_m = static_cast<float>(real(0, 100));
  tile.measured_error_m = static_cast<float>(real(0, 100));
  tile.min_height_m = static_cast<float>(real(-500, 3000));
  tile.max_height_m = tile.min_height_m + static_cast<float>(real(0, 5000));
  tile.mesh.height_offset_m = real(-1000, 1000);
  tile.mesh.height_step_m = real(0.001, 1);

  const std::uint32_t extent = (tile.posts_per_side - 1u) * tile.post_step;
  const std::uint32_t vertex_count = uniform(0, 400);
  for (std::uint32_t i = 0; i < vertex_count; ++i)
    tile.mesh.vertices.push_back({uniform(0, extent), uniform(0, extent), static_cast<std::uint16_t>(uniform(0, 65535)),
                                  {static_cast<std::int8_t>(uniform(0, 255)), static_cast<std::int8_t>(uniform(0, 255))}});
  tile.mesh.surface_vertex_count = vertex_count == 0 ? 0 : uniform(0, vertex_count);
  const std::uint32_t surface_triangles = tile.mesh.surface_vertex_count == 0 ? 0 : uniform(0, 300);
  const std::uint32_t skirt_triangles = vertex_count == 0 ? 0 : uniform(0, 100);
  for (std::uint32_t i = 0; i < 3 * surface_triangles; ++i)
    tile.mesh.indices.push_back(uniform(0, tile.mesh.surface_vertex_count - 1));
  tile.mesh.surface_index_count = static_cast<std::uint32_t>(tile.mesh.indices.size());
  for (std::uint32_t i = 0; i < 3 * skirt_triangles; ++i) tile.mesh.indices.push_back(uniform(0, vertex_count - 1));

  for (std::uint32_t i = uniform(0, 4); i > 0; --i)
    tile.child_paths.push_back("tiles/" + std::to_string(uniform(0, 99)) + "/c" + std::to_string(uniform(0, 1u << 30)) + ".fvt");
  for (std::uint32_t i = uniform(0, 3); i > 0; --i) {
    formats::TileSection section{uniform(0, 0xffffffffu), {}};
    if (formats::is_core_section_type(section.type)) section.type = formats::fourcc("XTRA");
    for (std::uint32_t n = uniform(0, 200); n > 0; --n) section.bytes.push_back(static_cast<std::uint8_t>(uniform(0, 255)));
    tile.extra_sections.push_back(std::move(section));
  }
  return tile;
}

}  // namespace fvss::test

namespace fvss::test {

namespace {

template <class T>
std::string differ(const char* field, const T& a, const T& b) {
  std::ostringstream out;
  out << field << ": " << a << " vs " << b;
  return out.str();
}

}  // namespace

std::string tile_difference(const Tile& a, const Tile& b) {
  if (a.key != b.key) return "key";
  if (a.origin_x_m != b.origin_x_m) return differ("origin_x_m", a.origin_x_m, b.origin_x_m);
  if (a.origin_y_m != b.origin_y_m) return differ("origin_y_m", a.origin_y_m, b.origin_y_m);
  if (a.sample_spacing_m != b.sample_spacing_m) return differ("sample_spacing_m", a.sample_spacing_m, b.sample_spacing_m);
  if (a.post_step != b.post_step) return differ("post_step", a.post_step, b.post_step);
  if (a.posts_per_side != b.posts_per_side) return differ("posts_per_side", a.posts_per_side, b.posts_per_side);
  if (a.error_budget_m != b.error_budget_m) return differ("error_budget_m", a.error_budget_m, b.error_budget_m);
  if (a.measured_error_m != b.measured_error_m) return differ("measured_error_m", a.measured_error_m, b.measured_error_m);
  if (a.min_height_m != b.min_height_m || a.max_height_m != b.max_height_m) return "height range";
  if (a.child_paths != b.child_paths) return "child_paths";
  const auto& ma = a.mesh;
  const auto& mb = b.mesh;
  if (ma.height_offset_m != mb.height_offset_m || ma.height_step_m != mb.height_step_m) return "height quantisation";
  if (ma.vertices.size() != mb.vertices.size()) return differ("vertex count", ma.vertices.size(), mb.vertices.size());
  for (std::size_t i = 0; i < ma.vertices.size(); ++i)
    if (!(ma.vertices[i] == mb.vertices[i])) return "mesh.vertices[" + std::to_string(i) + "]";
  if (ma.surface_vertex_count != mb.surface_vertex_count) return "surface_vertex_count";
  if (ma.indices.size() != mb.indices.size()) return differ("index count", ma.indices.size(), mb.indices.size());
  for (std::size_t i = 0; i < ma.indices.size(); ++i)
    if (ma.indices[i] != mb.indices[i]) return differ(("mesh.indices[" + std::to_string(i) + "]").c_str(), ma.indices[i], mb.indices[i]);
  if (ma.surface_index_count != mb.surface_index_count) return "surface_index_count";
  if (a.extra_sections != b.extra_sections) return "extra_sections";
  return "";
}

}  // namespace fvss::test
