// The quadtree plan of a database: which tiles exist, where they lie on the finest sample
// grid, and the error budget of each level. Pure arithmetic on the surface's description; the
// build, the checker and the tools all derive tile geometry from here and nowhere else.
//
// Tiles are fixed grids of kPostsPerSide x kPostsPerSide posts. 257 = 2^8 + 1: a power of two of
// intervals makes the quadtree exact (a parent post is every second post of its children, and a
// tile's border posts are its neighbours' border posts); 256 intervals give a finest tile enough
// room for the simplifier to pay off (border overhead grows as tiles shrink: measured in the
// bench) while a 257^2 float grid (258 KiB) still fits a core's L2 cache while it is meshed.
#pragma once

#include <cstdint>
#include <memory>
#include <optional>
#include <vector>

#include "formats/result.h"
#include "formats/tile_key.h"
#include "pipeline/plan/tile_coverage.h"
#include "pipeline/surface/elevation_surface.h"

namespace fvss::pipeline {

inline constexpr int kPostsPerSide = 257;
inline constexpr int kTileIntervals = kPostsPerSide - 1;
// Beyond this many finest samples the database would be absurd for a region (a 2^18 x 2^18
// grid is 8,000 km at 30 m posts) and its scratch sample cache would not fit a disk.
inline constexpr std::int64_t kMaxGridSamples = std::int64_t{1} << 36;
inline constexpr int kMaxPlanLevel = 18;

struct PlanOptions {
  std::optional<double> spacing_m;    // finest post spacing, used as given; default: see below
  std::optional<double> max_error_m;  // finest level's budget; default: derived (see below)
};

// Default finest spacing: the sources' native spacing in the frame, rounded to 3 significant
// digits, then widened by at most kSpacingFitTolerance when that makes the data fit a quadtree
// of one level fewer (see default_spacing_m).
//  - Rounding: a source's spacing measured in the frame carries the ratio of its projection's
//    scale to the frame's (UTM's 0.9996 turns 30 m posts into 30.012 m); 3 digits give back the
//    nominal figure a user recognises and move the spacing by at most 0.5%.
//  - Fitting: the frame's bounding box of a source that is not aligned with it (a UTM grid is
//    turned by the meridian convergence against a local TM) is up to a percent wider than the
//    source; at 8192 posts that spills over 2^5 tiles, and the extra level's root would cover
//    four times the data. The tolerance is 2^(1/40) (1.7%), the one within which the mosaic
//    counts two sources' spacings as equal (open_surface.cpp).
inline constexpr double kSpacingFitTolerance = 1.0175;  // > 2^(1/40) = 1.01748
double default_spacing_m(double native_spacing_m, double width_m, double height_m);

// Default finest budget: spacing / 30. A vertical error e over one post spacing s tilts a facet
// by at most atan(e / s) = atan(1/30) ~ 1.9 degrees, below what shading or a pilot's eye tells
// apart; it scales with the source (1 m for 30 m DEMs, 3 m for SRTM3, ~300 m for ETOPO5).
inline constexpr double kDefaultErrorPerSpacing = 1.0 / 30.0;

struct QuadtreePlan {
  // Finest sample (0, 0) is the root tile's south-west corner, at the data's south-west corner.
  double origin_x_m = 0;
  double origin_y_m = 0;
  double spacing_m = 0;
  int finest_level = 0;
  double finest_error_m = 0;
  // Extent of data in finest samples: columns 0..last_data_column hold real data.
  std::int64_t last_data_column = 0;
  std::int64_t last_data_row = 0;
  // The stored sample grid (scratch cache, and what check re-samples): every finest tile's
  // samples. Reads beyond it are clamped to its edge, so every tile has defined samples.
  std::int64_t grid_columns = 0;
  std::int64_t grid_rows = 0;
  SurfaceInfo surface;
  // The finest tiles some source covers, once the sources have been resampled (the build) or
  // read from the manifest (check); null: every tile the data box reaches.
  std::shared_ptr<const TileCoverage> coverage;

  // Vertex lattice units per finest post (a power of two; pipeline/mesh/plane.h): 1 when the
  // posts are the source's own samples (or the surface departs from them by design), otherwise
  // fine enough that a source sample inserted at its nearest lattice point moves by at most
  // a 2048th of a spacing (vertex_units_for).
  std::int32_t vertex_units = 1;

  int level_count() const { return finest_level + 1; }
  double vertex_unit_m() const { return spacing_m / vertex_units; }
  // Lattice units spanned by one tile side, and between its posts.
  std::int64_t tile_units(int level) const { return tile_samples(level) * vertex_units; }
  std::int64_t post_units(int level) const { return post_step(level) * vertex_units; }
  std::int64_t post_step(int level) const { return std::int64_t{1} << (finest_level - level); }
  // Finest samples spanned by one tile side at `level` (its samples are 0..tile_samples inclusive).
  std::int64_t tile_samples(int level) const { return kTileIntervals * post_step(level); }
  double tile_size_m(int level) const { return static_cast<double>(tile_samples(level)) * spacing_m; }
  double error_budget_m(int level) const {
    return finest_error_m * static_cast<double>(post_step(level));
  }
  // Tile's south-west sample in the finest grid.
  std::int64_t first_column(const formats::TileKey& key) const { return key.x * tile_samples(key.level); }
  std::int64_t first_row(const formats::TileKey& key) const { return key.y * tile_samples(key.level); }
  double tile_origin_x_m(const formats::TileKey& key) const;
  double tile_origin_y_m(const formats::TileKey& key) const;
  // Finest tiles per side of the data box (the coverage's grid).
  std::uint32_t finest_tile_columns() const { return static_cast<std::uint32_t>((grid_columns - 1) / kTileIntervals); }
  std::uint32_t finest_tile_rows() const { return static_cast<std::uint32_t>((grid_rows - 1) / kTileIntervals); }
  // A tile exists when it overlaps the data box with a positive area and the coverage has it.
  bool has_data(const formats::TileKey& key) const;
  std::vector<formats::TileKey> tiles_of_level(int level) const;
  // Existing children, in TileKey::children() order.
  std::vector<formats::TileKey> children_with_data(const formats::TileKey& key) const;
};

// Source samples lie between the posts unless the surface says its lattice is the posts'
// (aligned_frame.h) at this spacing, and matter unless synthetic detail replaces them. Then
// 2^10 units a post: the largest power of two that keeps every tile's lattice coordinates
// below 2^26 (the exact arithmetic of plane.h and delaunay_tin.h) while the finest level is at
// most 7, fewer beyond. 1 otherwise.
std::int32_t vertex_units_for(const SurfaceInfo& surface, double spacing_m, int finest_level);
// The fine lattice of the above, whatever the surface (feature outlines need it too).
std::int32_t fine_vertex_units(int finest_level);

// Fails with one line on absurd or empty extents, non-positive or non-finite spacings and errors.
Result<QuadtreePlan> make_plan(const SurfaceInfo& surface, const PlanOptions& options);

// The plan a database was built with, from its manifest (for check and info); fails when the
// manifest's geometry is not one make_plan can produce.
Result<QuadtreePlan> plan_from_manifest(const formats::Manifest& manifest);

}  // namespace fvss::pipeline
