#include "pipeline/culture/culture_placement.h"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace fvss::pipeline {

namespace {

constexpr double kBuildingCell_m = 30;
constexpr double kTreeCell_m = 25;
constexpr double kPi = std::numbers::pi;

std::uint64_t mix(std::uint64_t h) {
  h ^= h >> 30;
  h *= 0xbf58476d1ce4e5b9ull;
  h ^= h >> 27;
  h *= 0x94d049bb133111ebull;
  return h ^ (h >> 31);
}

// Uniform [0, 1) numbers for a lattice cell, stream `k`.
double cell_random(std::int64_t i, std::int64_t j, std::uint64_t salt, int k) {
  const std::uint64_t h = mix(static_cast<std::uint64_t>(i) * 0x9e3779b97f4a7c15ull ^ mix(static_cast<std::uint64_t>(j) + salt) ^
                              (static_cast<std::uint64_t>(k) << 56));
  return static_cast<double>(h >> 11) / 9007199254740992.0;
}

// Value noise in [0, 1) on a lattice of cell_m metres. Points come in runs along a row of
// culture cells, many in one lattice cell: its four corner values are kept from the last point
// (the same numbers as hashing them again).
class ValueNoise {
 public:
  ValueNoise(double cell_m, std::uint64_t salt) : cell_m_(cell_m), salt_(salt) {}
  double operator()(double x_m, double y_m) {
    const double u = x_m / cell_m_, v = y_m / cell_m_;
    const double fu = std::floor(u), fv = std::floor(v);
    const auto i = static_cast<std::int64_t>(fu), j = static_cast<std::int64_t>(fv);
    if (!known_ || i != i_ || j != j_) {
      a_ = cell_random(i, j, salt_, 0), b_ = cell_random(i + 1, j, salt_, 0);
      c_ = cell_random(i, j + 1, salt_, 0), d_ = cell_random(i + 1, j + 1, salt_, 0);
      i_ = i, j_ = j, known_ = true;
    }
    auto smooth = [](double t) { return t * t * (3 - 2 * t); };
    const double su = smooth(u - fu), sv = smooth(v - fv);
    const double south = a_ + (b_ - a_) * su, north = c_ + (d_ - c_) * su;
    return south + (north - south) * sv;
  }

 private:
  double cell_m_;
  std::uint64_t salt_;
  bool known_ = false;
  std::int64_t i_ = 0, j_ = 0;
  double a_ = 0, b_ = 0, c_ = 0, d_ = 0;
};

constexpr std::uint64_t kBuildingSalt = 0xb17d, kTreeSalt = 0x7ee5, kVillageSalt = 0x1a6e, kForestSalt = 0xf0e5;

double city_density(const CultureRules& rules, double x, double y) {
  if (!rules.city) return 0;
  const double r = std::hypot(x - rules.city->x_m, y - rules.city->y_m) / rules.city_radius_m;
  return rules.city_buildings_per_km2 * std::exp(-r * r);
}

// Villages: the top 12% of a 1.5 km value noise, up to twice the rules' village density.
ValueNoise village_noise() { return ValueNoise(1500, kVillageSalt); }

double village_density(const CultureRules& rules, ValueNoise& noise, double x, double y) {
  const double n = noise(x, y);
  return n > 0.88 ? rules.village_buildings_per_km2 * (n - 0.88) / 0.12 * 2 : 0;
}

// At least city_density + village_density anywhere (the noise is below 1; a rounding's margin).
double max_building_density(const CultureRules& rules) {
  return ((rules.city ? rules.city_buildings_per_km2 : 0) + rules.village_buildings_per_km2 * 2) * (1 + 1e-9);
}

CultureModelId building_type(const CultureRules& rules, double x, double y, double pick) {
  const double r = rules.city ? std::hypot(x - rules.city->x_m, y - rules.city->y_m) / rules.city_radius_m : 99;
  if (r < 0.22) return pick < 0.55 ? CultureModelId::kTower : CultureModelId::kApartmentBlock;
  if (r < 0.8) return pick < 0.75 ? CultureModelId::kApartmentBlock : (pick < 0.9 ? CultureModelId::kWarehouse : CultureModelId::kHouse);
  return pick < 0.85 ? CultureModelId::kHouse : CultureModelId::kWarehouse;
}

// The lowest ground under the footprint's corners and centre: no corner floats.
double footprint_base(const GroundHeight& ground, double x, double y, double heading, double hx, double hy) {
  double base = ground(x, y);
  const double c = std::cos(heading), s = std::sin(heading);
  for (double sx : {-1.0, 1.0})
    for (double sy : {-1.0, 1.0}) base = std::min(base, ground(x + c * sx * hx - s * sy * hy, y + s * sx * hx + c * sy * hy));
  return base;
}

// The lattice cells a tile's culture visits: those of the tile and one more on every side.
struct CellRange {
  std::int64_t i0, j0, i1, j1;  // inclusive
};

CellRange cell_range(const TileFootprint& tile, double cell) {
  return {static_cast<std::int64_t>(std::floor(tile.origin_x_m / cell)) - 1,
          static_cast<std::int64_t>(std::floor(tile.origin_y_m / cell)) - 1,
          static_cast<std::int64_t>(std::floor((tile.origin_x_m + tile.size_m) / cell)) + 1,
          static_cast<std::int64_t>(std::floor((tile.origin_y_m + tile.size_m) / cell)) + 1};
}

template <class Visit>
void for_cells(const TileFootprint& tile, double cell, Visit visit) {
  const CellRange r = cell_range(tile, cell);
  for (std::int64_t j = r.j0; j <= r.j1; ++j)
    for (std::int64_t i = r.i0; i <= r.i1; ++i) visit(i, j);
}

// The building sites of a tile by their lattice cell (a dense index over the cells it visits),
// so a tree looks at the 3 x 3 cells around it in a few loads.
class BuildingSites {
 public:
  explicit BuildingSites(const TileFootprint& tile)
      : range_(cell_range(tile, kBuildingCell_m)), columns_(range_.i1 - range_.i0 + 1),
        index_(static_cast<std::size_t>(columns_ * (range_.j1 - range_.j0 + 1)), 0) {}
  void add(std::int64_t i, std::int64_t j, double x, double y) {
    sites_.push_back({x, y});
    index_[slot(i, j)] = static_cast<std::uint32_t>(sites_.size());
  }
  // The site in cell (i, j), or null (none, or a cell beyond the tile's range).
  const std::pair<double, double>* find(std::int64_t i, std::int64_t j) const {
    if (i < range_.i0 || i > range_.i1 || j < range_.j0 || j > range_.j1) return nullptr;
    const std::uint32_t k = index_[slot(i, j)];
    return k == 0 ? nullptr : &sites_[k - 1];
  }

 private:
  std::size_t slot(std::int64_t i, std::int64_t j) const {
    return static_cast<std::size_t>((j - range_.j0) * columns_ + (i - range_.i0));
  }
  CellRange range_;
  std::int64_t columns_;
  std::vector<std::uint32_t> index_;  // 1 + the site's place in sites_, 0: none
  std::vector<std::pair<double, double>> sites_;
};

bool inside(const TileFootprint& tile, double x, double y) {
  return x >= tile.origin_x_m && x < tile.origin_x_m + tile.size_m && y >= tile.origin_y_m &&
         y < tile.origin_y_m + tile.size_m;
}

}  // namespace

double slope_deg(const HeightGrid& grid, double x_m, double y_m) {
  const double h = grid.window.spacing_m;
  const double dx = (grid_height(grid, x_m + h, y_m) - grid_height(grid, x_m - h, y_m)) / (2 * h);
  const double dy = (grid_height(grid, x_m, y_m + h) - grid_height(grid, x_m, y_m - h)) / (2 * h);
  return std::atan(std::hypot(dx, dy)) * 180 / kPi;
}

double building_density_per_km2(const CultureRules& rules, double x_m, double y_m) {
  ValueNoise villages = village_noise();
  return city_density(rules, x_m, y_m) + village_density(rules, villages, x_m, y_m);
}

float culture_visibility_m(CultureModelId id) {
  switch (id) {
    case CultureModelId::kHouse: return 3500;
    case CultureModelId::kApartmentBlock: return 7000;
    case CultureModelId::kTower: return 12000;
    case CultureModelId::kWarehouse: return 5000;
    case CultureModelId::kBroadleafTree:
    case CultureModelId::kConiferTree: return 2500;
    case CultureModelId::kCount: break;
  }
  return 3000;
}

std::vector<PlacedInstance> place_procedural_culture(const HeightGrid& heights, const TileFootprint& tile,
                                                     const CultureRules& rules, const GroundHeight& ground) {
  std::vector<PlacedInstance> placed;
  BuildingSites building_sites(tile);
  ValueNoise villages = village_noise(), forest_patches(900, kForestSalt), forest_detail(200, kForestSalt + 1);
  for_cells(tile, kBuildingCell_m, [&](std::int64_t i, std::int64_t j) {
    const double x = (i + 0.15 + 0.7 * cell_random(i, j, kBuildingSalt, 1)) * kBuildingCell_m;
    const double y = (j + 0.15 + 0.7 * cell_random(i, j, kBuildingSalt, 2)) * kBuildingCell_m;
    if (!inside(tile, x, y)) return;
    // Most cells hold nothing: a draw above the densest the rules allow ends the cell before
    // any noise is evaluated (the same outcome as the test below).
    const double draw = cell_random(i, j, kBuildingSalt, 3);
    if (draw >= max_building_density(rules) * 1e-6 * kBuildingCell_m * kBuildingCell_m) return;
    const double village = village_density(rules, villages, x, y);
    const double density = city_density(rules, x, y) + village;
    if (draw >= density * 1e-6 * kBuildingCell_m * kBuildingCell_m) return;
    const double h = grid_height(heights, x, y);
    if (h <= 0.5 || h > 3000 || slope_deg(heights, x, y) > rules.max_building_slope_deg) return;
    const CultureModelId model = building_type(rules, x, y, cell_random(i, j, kBuildingSalt, 4));
    const CultureModelInfo& info = culture_model_info(model);
    const bool in_city = city_density(rules, x, y) > village;
    const float heading = in_city ? static_cast<float>(cell_random(i, j, kBuildingSalt, 5) < 0.5 ? 0 : kPi / 2)
                                  : static_cast<float>(2 * kPi * cell_random(i, j, kBuildingSalt, 5));
    const float spread = static_cast<float>(cell_random(i, j, kBuildingSalt, 6));
    const float tall = model == CultureModelId::kTower ? 0.6f + 1.0f * spread : 0.7f + 0.8f * spread;
    const std::array<float, 3> scale{0.85f + 0.3f * static_cast<float>(cell_random(i, j, kBuildingSalt, 7)),
                                     0.85f + 0.3f * static_cast<float>(cell_random(i, j, kBuildingSalt, 8)), tall};
    // A 30 m cell holds at most a 26 m footprint so neighbours never overlap: larger types are
    // scaled to fit their cell.
    const float fit = std::min(1.f, 26.f / std::max(info.length_m * scale[0], info.width_m * scale[1]));
    const std::array<float, 3> fitted{scale[0] * fit, scale[1] * fit, scale[2]};
    const double z = footprint_base(ground, x, y, heading, info.length_m * fitted[0] / 2, info.width_m * fitted[1] / 2);
    placed.push_back({model, x, y, z, heading, fitted});
    building_sites.add(i, j, x, y);
  });
  for_cells(tile, kTreeCell_m, [&](std::int64_t i, std::int64_t j) {
    const double x = (i + cell_random(i, j, kTreeSalt, 1)) * kTreeCell_m;
    const double y = (j + cell_random(i, j, kTreeSalt, 2)) * kTreeCell_m;
    if (!inside(tile, x, y)) return;
    const double draw = cell_random(i, j, kTreeSalt, 3);
    const double densest = std::max(rules.forest_trees_per_km2, rules.scattered_trees_per_km2);
    if (draw >= densest * 1e-6 * kTreeCell_m * kTreeCell_m) return;  // as for buildings
    const double forest = forest_patches(x, y) + 0.3 * forest_detail(x, y);
    double density = forest > 0.85 ? rules.forest_trees_per_km2 : rules.scattered_trees_per_km2;
    // Thinned where buildings stand dense (parks and street trees remain): a sixth at a
    // 500-per-km2 city centre.
    density /= 1 + (city_density(rules, x, y) + village_density(rules, villages, x, y)) / 100;
    if (draw >= density * 1e-6 * kTreeCell_m * kTreeCell_m) return;
    const double h = grid_height(heights, x, y);
    if (h <= 0.5 || h > rules.tree_line_m || slope_deg(heights, x, y) > rules.max_tree_slope_deg) return;
    const auto bi = static_cast<std::int64_t>(std::floor(x / kBuildingCell_m));
    const auto bj = static_cast<std::int64_t>(std::floor(y / kBuildingCell_m));
    for (std::int64_t dj = -1; dj <= 1; ++dj)
      for (std::int64_t di = -1; di <= 1; ++di) {
        const auto* site = building_sites.find(bi + di, bj + dj);
        if (site && std::abs(site->first - x) < 20 && std::abs(site->second - y) < 20) return;
      }
    const CultureModelId model = h > 1200 ? CultureModelId::kConiferTree : CultureModelId::kBroadleafTree;
    const float s = 0.7f + 0.6f * static_cast<float>(cell_random(i, j, kTreeSalt, 4));
    placed.push_back({model, x, y, ground(x, y), 0.f, {s, s, s}});
  });
  return placed;
}

std::optional<formats::TileCulture> tile_culture(const std::vector<PlacedInstance>& instances,
                                                 const TileFootprint& tile, const CultureRules& rules) {
  if (instances.empty()) return std::nullopt;
  formats::TileCulture culture;
  std::array<int, static_cast<std::size_t>(CultureModelId::kCount)> slot;
  slot.fill(-1);
  for (const PlacedInstance& p : instances) {
    int& index = slot[static_cast<std::size_t>(p.model)];
    if (index < 0) {
      const CultureModelInfo& info = culture_model_info(p.model);
      index = static_cast<int>(culture.models.size());
      culture.models.push_back({info.path, info.kind, static_cast<float>(culture_visibility_m(p.model) * rules.visibility_scale)});
    }
    culture.instances.push_back({static_cast<std::uint16_t>(index),
                                 {static_cast<float>(p.x_m - tile.origin_x_m), static_cast<float>(p.y_m - tile.origin_y_m),
                                  static_cast<float>(p.z_m)},
                                 p.heading_rad,
                                 p.scale});
  }
  return culture;
}

}  // namespace fvss::pipeline
