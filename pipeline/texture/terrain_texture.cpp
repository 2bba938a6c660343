#include "pipeline/texture/terrain_texture.h"

#include <algorithm>
#include <array>
#include <bit>
#include <cmath>
#include <numbers>
#include <optional>
#include <vector>

#include "formats/hypsometric_tint.h"
#include "pipeline/surface/grid_height.h"
#include "pipeline/texture/bc1_encoder.h"

namespace fvss::pipeline {

namespace {

using Rgb = std::array<double, 3>;

constexpr Rgb kWater{52, 92, 140};
constexpr Rgb kRock{128, 118, 104};
constexpr double kRockSlopeStartDeg = 28;
constexpr double kRockSlopeFullDeg = 48;
// Broadleaf and mixed forest, darker than any field; on slopes too steep to plough.
constexpr Rgb kForest{52, 80, 44};
constexpr double kForestSlopeStartDeg = 4, kForestSlopeFullDeg = 10, kTreeLineM = 2800;
// Villages (tiled roofs among gardens) and the town's concrete; the share of built-up ground
// grows from 30 buildings/km2 (scattered houses) to all of it at 150 (the culture's village
// peak is 120, the city centre's 500).
constexpr Rgb kVillage{122, 110, 96}, kTown{126, 123, 118};
constexpr double kBuiltUpStart = 30, kBuiltUpFull = 150;
// Streets every 240 m, 24 m wide, arterial roads every 960 m, drawn where a texel is at most
// 40 m; coarser texels take their mean darkening.
constexpr double kStreetPeriodM = 240, kStreetWidthM = 24, kStreetMaxTexelM = 40, kStreetShade = 0.86;
constexpr double kArterialPeriodM = 960, kArterialShade = 0.66;
constexpr int kDensityStep = 8;  // texels between samples of the building density

Rgb tint(double height_m) { return formats::hypsometric_tint(height_m); }

double hash01(std::int64_t x, std::int64_t y) {
  std::uint64_t h = static_cast<std::uint64_t>(x) * 0x9e3779b97f4a7c15ull ^ static_cast<std::uint64_t>(y) * 0xc2b2ae3d27d4eb4full;
  h ^= h >> 31;
  h *= 0xbf58476d1ce4e5b9ull;
  h ^= h >> 29;
  return static_cast<double>(h >> 11) / 9007199254740992.0;
}

// Value noise in [0, 1] on a lattice of `cell_m` metres of the frame, sampled on a tile's
// texel rows: each column's lattice cell and smoothed fraction are found once per tile, the
// lattice hashes once per row (a texel costs two lerps, not four hashes).
class TileNoise {
 public:
  TileNoise(const std::vector<double>& xs_m, double cell_m) : cell_m_(cell_m) {
    for (double x : xs_m) columns_.push_back(axis(x));
    first_cell_ = columns_.front().cell;
    const auto span = static_cast<std::size_t>(columns_.back().cell - first_cell_) + 2;
    south_.resize(span);
    north_.resize(span);
  }
  void start_row(double y_m) {
    row_ = axis(y_m);
    for (std::size_t k = 0; k < south_.size(); ++k) {
      south_[k] = hash01(first_cell_ + static_cast<std::int64_t>(k), row_.cell);
      north_[k] = hash01(first_cell_ + static_cast<std::int64_t>(k), row_.cell + 1);
    }
  }
  double at(std::size_t column) const {
    const Axis& c = columns_[column];
    const auto k = static_cast<std::size_t>(c.cell - first_cell_);
    const double a = south_[k], b = south_[k + 1], cc = north_[k], d = north_[k + 1];
    const double su = c.smooth, sv = row_.smooth;
    return (a + (b - a) * su) + ((cc + (d - cc) * su) - (a + (b - a) * su)) * sv;
  }

 private:
  struct Axis {
    std::int64_t cell = 0;
    double smooth = 0;  // the fraction within the cell, smoothstepped
  };
  Axis axis(double coord_m) const {
    const double u = coord_m / cell_m_, f = std::floor(u), t = u - f;
    return {static_cast<std::int64_t>(f), t * t * (3 - 2 * t)};
  }
  double cell_m_;
  std::vector<Axis> columns_;
  Axis row_;
  std::int64_t first_cell_ = 0;
  std::vector<double> south_, north_;  // hashes of the row's lattice lines, from first_cell_
};

double slope_deg(double normal_z) { return std::acos(normal_z) * 180 / std::numbers::pi; }

// Share of rock colour by slope: 0 below the start slope, 1 beyond the full one. The slope's
// acos is taken only between the two, whose cosines (widened a little beyond the rounding of
// acos) bracket the band; outside it the share is exactly what the clamp would give.
class RockShare {
 public:
  RockShare()
      : cos_start_(std::cos((kRockSlopeStartDeg - 1e-3) * std::numbers::pi / 180)),
        cos_full_(std::cos((kRockSlopeFullDeg + 1e-3) * std::numbers::pi / 180)) {}
  double operator()(double normal_z) const {
    if (normal_z > cos_start_) return 0;
    if (normal_z < cos_full_) return 1;
    return std::clamp((slope_deg(normal_z) - kRockSlopeStartDeg) / (kRockSlopeFullDeg - kRockSlopeStartDeg), 0.0, 1.0);
  }

 private:
  double cos_start_, cos_full_;
};

// Share of a band of slopes between two angles, from the normal's z (no acos per texel).
class SlopeBand {
 public:
  SlopeBand(double start_deg, double full_deg)
      : cos_start_(std::cos(start_deg * std::numbers::pi / 180)), cos_full_(std::cos(full_deg * std::numbers::pi / 180)) {}
  double operator()(double normal_z) const { return std::clamp((cos_start_ - normal_z) / (cos_start_ - cos_full_), 0.0, 1.0); }

 private:
  double cos_start_, cos_full_;
};

// The building density on a lattice every kDensityStep texels of the tile (one point beyond the
// last texel), bilinear in between.
class DensityLattice {
 public:
  DensityLattice(const std::function<double(double, double)>& density, const TileFootprint& tile, std::uint32_t n,
                 double spacing_m)
      : points_(static_cast<int>(n + kDensityStep - 1) / kDensityStep + 1), values_(points_ * points_) {
    for (int b = 0; b < points_; ++b)
      for (int a = 0; a < points_; ++a)
        values_[b * points_ + a] = density(tile.origin_x_m + a * kDensityStep * spacing_m,
                                           tile.origin_y_m + b * kDensityStep * spacing_m);
  }
  double at(std::uint32_t i, std::uint32_t j) const {
    const int a = static_cast<int>(i) / kDensityStep, b = static_cast<int>(j) / kDensityStep;
    const double fa = static_cast<double>(i % kDensityStep) / kDensityStep, fb = static_cast<double>(j % kDensityStep) / kDensityStep;
    const double* south = &values_[b * points_ + a];
    const double* north = south + points_;
    const double s = south[0] + (south[1] - south[0]) * fa, t = north[0] + (north[1] - north[0]) * fa;
    return s + (t - s) * fb;
  }

 private:
  int points_;
  std::vector<double> values_;
};

// Town colour by density (villages brown, the centre concrete grey), streets where visible.
Rgb built_up_colour(double density, double x_m, double y_m, double texel_m) {
  const double t = std::clamp((density - 100) / 300, 0.0, 1.0);
  Rgb c;
  for (int ch = 0; ch < 3; ++ch) c[ch] = kVillage[ch] + t * (kTown[ch] - kVillage[ch]);
  if (density < kBuiltUpFull) return c;  // villages have lanes, not a street grid
  double shade;
  if (texel_m <= kStreetMaxTexelM) {
    const double ax = std::fmod(std::abs(x_m), kArterialPeriodM), ay = std::fmod(std::abs(y_m), kArterialPeriodM);
    const double sx = std::fmod(ax, kStreetPeriodM), sy = std::fmod(ay, kStreetPeriodM);
    shade = ax < kStreetWidthM || ay < kStreetWidthM ? kArterialShade
            : sx < kStreetWidthM || sy < kStreetWidthM ? kStreetShade
                                                       : 1.0;
  } else {
    const double f = kStreetWidthM / kStreetPeriodM, street_share = 2 * f - f * f;
    shade = 1 - street_share * (1 - kStreetShade);
  }
  for (double& v : c) v *= shade;
  return c;
}

// std::lround of a value clamped to 0..255 (v + 0.5 is exact there from 0.5 up).
std::uint8_t to_byte(double v) {
  const double c = std::clamp(v, 0.0, 255.0);
  return static_cast<std::uint8_t>(c < 0.5 ? 0 : static_cast<int>(c + 0.5));
}

// The three lookups (one grid spacing before, at, and after) of every texel column or row.
struct TexelAxis {
  std::vector<PostLerp> before, at, after;
};

TexelAxis texel_axis(const std::vector<double>& coords_m, double min_m, double spacing_m, int posts) {
  TexelAxis axis;
  for (double c : coords_m) {
    axis.before.push_back(post_lerp(c - spacing_m, min_m, spacing_m, posts));
    axis.at.push_back(post_lerp(c, min_m, spacing_m, posts));
    axis.after.push_back(post_lerp(c + spacing_m, min_m, spacing_m, posts));
  }
  return axis;
}

// grid_height() in two steps: along x on a grid row (the texel columns' lerps of that row, kept
// for the few texel rows that read it), then along y. The very operations of grid_height() in
// its order, so heights are bit for bit the same; a texel row reads four grid rows, and each
// grid row's lerps are worked out once instead of for every lookup of every texel.
class GridRowLerps {
 public:
  GridRowLerps(const HeightGrid& grid, const std::vector<PostLerp>& columns) : grid_(grid), columns_(columns) {
    for (Slot& slot : slots_) slot.values.resize(columns.size());
  }
  // The x-lerps of grid row `row` at every texel column.
  const double* row(int row) {
    Slot& slot = slots_[static_cast<std::size_t>(row) % kSlots];
    if (slot.row != row) {
      for (std::size_t i = 0; i < columns_.size(); ++i) {
        const PostLerp c = columns_[i];
        slot.values[i] = grid_.at(c.post, row) + c.fraction * (grid_.at(c.post + 1, row) - grid_.at(c.post, row));
      }
      slot.row = row;
    }
    return slot.values.data();
  }
  // grid_height(grid, columns[i], r) for every texel column i.
  void heights(PostLerp r, double* out) {
    const double* south = row(r.post);
    const double* north = row(r.post + 1);
    for (std::size_t i = 0; i < columns_.size(); ++i) out[i] = south[i] + r.fraction * (north[i] - south[i]);
  }

 private:
  static constexpr std::size_t kSlots = 8;  // a texel row's four grid rows and the next row's
  struct Slot {
    int row = -1;
    std::vector<double> values;
  };
  const HeightGrid& grid_;
  const std::vector<PostLerp>& columns_;
  std::array<Slot, kSlots> slots_;
};

}  // namespace

Result<RgbaImage> bake_terrain_colours(const HeightGrid& heights, const TileFootprint& tile,
                                       const TextureOptions& options) {
  const GridWindow& w = heights.window;
  const std::uint32_t n = options.texels_per_side;
  if (n < 4 || n > formats::kMaxTextureExtent || !std::has_single_bit(n))
    return Error{"texture size " + std::to_string(n) + " is not a power of two in 4.." +
                 std::to_string(formats::kMaxTextureExtent)};
  const double slack = 1e-6 * tile.size_m;
  if (w.columns < 2 || w.rows < 2 || w.min_x_m > tile.origin_x_m + slack || w.min_y_m > tile.origin_y_m + slack ||
      w.min_x_m + (w.columns - 1) * w.spacing_m < tile.origin_x_m + tile.size_m - slack ||
      w.min_y_m + (w.rows - 1) * w.spacing_m < tile.origin_y_m + tile.size_m - slack)
    return Error{"the height grid does not cover the tile to texture"};
  const double spacing = texel_spacing_m(tile, n);
  const double h = w.spacing_m;  // normals at the grid's own resolution
  const double azimuth = options.sun_azimuth_deg * std::numbers::pi / 180;
  const double elevation = options.sun_elevation_deg * std::numbers::pi / 180;
  const std::array<double, 3> sun{std::sin(azimuth) * std::cos(elevation), std::cos(azimuth) * std::cos(elevation),
                                  std::sin(elevation)};
  // Products with reciprocals, not quotients, per texel (a division is several multiplies).
  const double inv_flat_light = 1 / sun[2], inv_2h = 1 / (2 * h);
  std::vector<double> xs(n), ys(n);
  for (std::uint32_t i = 0; i < n; ++i) xs[i] = tile.origin_x_m + i * spacing, ys[i] = tile.origin_y_m + i * spacing;
  const TexelAxis columns = texel_axis(xs, w.min_x_m, h, w.columns), rows = texel_axis(ys, w.min_y_m, h, w.rows);
  TileNoise fields(xs, 420), woods(xs, 90);
  const RockShare rock_share;
  const SlopeBand forest_share(kForestSlopeStartDeg, kForestSlopeFullDeg);
  std::optional<DensityLattice> density;
  if (options.built_up_per_km2) density.emplace(options.built_up_per_km2, tile, n, spacing);
  RgbaImage image(n, n);
  GridRowLerps at(heights, columns.at), west(heights, columns.before), east(heights, columns.after);
  std::vector<double> z_at(n), z_west(n), z_east(n), z_south(n), z_north(n);
  for (std::uint32_t j = 0; j < n; ++j) {
    fields.start_row(ys[j]);
    woods.start_row(ys[j]);
    at.heights(rows.at[j], z_at.data());
    west.heights(rows.at[j], z_west.data());
    east.heights(rows.at[j], z_east.data());
    at.heights(rows.before[j], z_south.data());
    at.heights(rows.after[j], z_north.data());
    for (std::uint32_t i = 0; i < n; ++i) {
      const double z = z_at[i];
      const double dzdx = (z_east[i] - z_west[i]) * inv_2h;
      const double dzdy = (z_north[i] - z_south[i]) * inv_2h;
      const double inv_norm = 1 / std::sqrt(dzdx * dzdx + dzdy * dzdy + 1);
      const std::array<double, 3> normal{-dzdx * inv_norm, -dzdy * inv_norm, inv_norm};
      Rgb colour;
      if (z <= 0.5 && slope_deg(normal[2]) < 0.5) {
        colour = kWater;
      } else {
        colour = tint(z);
        const double rock = rock_share(normal[2]);
        for (int ch = 0; ch < 3; ++ch) colour[ch] += rock * (kRock[ch] - colour[ch]);
        const double forest = z < kTreeLineM ? forest_share(normal[2]) * (1 - rock) : 0;
        for (int ch = 0; ch < 3; ++ch) colour[ch] += forest * (kForest[ch] - colour[ch]);
        if (density) {
          const double d = density->at(i, j);
          // Parks, gardens and open ground keep part of the town green (the 420 m noise).
          const double built = std::clamp((d - kBuiltUpStart) / (kBuiltUpFull - kBuiltUpStart), 0.0, 1.0) *
                               std::clamp(0.45 + 0.9 * fields.at(i), 0.0, 1.0);
          if (built > 0) {
            Rgb town = built_up_colour(d, xs[i], ys[j], spacing);
            // Roofs and courtyards vary block by block (the 90 m noise): +-15 %.
            for (double& c : town) c *= 0.85 + 0.30 * woods.at(i);
            for (int ch = 0; ch < 3; ++ch) colour[ch] += built * (town[ch] - colour[ch]);
          }
        }
        // Fields and woods at two scales: +-8% brightness, continuous in the frame.
        const double pattern = 0.92 + 0.10 * fields.at(i) + 0.06 * woods.at(i);
        for (double& c : colour) c *= pattern;
      }
      const double light = std::max(0.0, normal[0] * sun[0] + normal[1] * sun[1] + normal[2] * sun[2]);
      const double shade = std::clamp(0.40 + 0.60 * light * inv_flat_light, 0.40, 1.25);
      std::uint8_t* out = image.at(i, j);
      for (int ch = 0; ch < 3; ++ch) out[ch] = to_byte(colour[ch] * shade);
      out[3] = 255;
    }
  }
  return image;
}

formats::TileTexture compress_tile_texture(RgbaImage base, const TileFootprint& tile, formats::TextureOrigin origin) {
  formats::TileTexture texture;
  texture.origin = origin;
  texture.width = base.width;
  texture.height = base.height;
  texture.texel_origin_x_m = 0;
  texture.texel_origin_y_m = 0;
  texture.texel_size_m = tile.size_m / (base.width - 1);
  for (const RgbaImage& level : mip_chain(std::move(base)))
    texture.levels.push_back(encode_bc1(level.texels, level.width, level.height));
  return texture;
}

}  // namespace fvss::pipeline
