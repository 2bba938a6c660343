// The database manifest (manifest.json): what a database is, written last by the pipeline
// (a directory without it is not a database) and read first by the runtime.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "formats/tile_key.h"

namespace fvss::formats {

// Version 2 added finest_tile_runs; version 1 manifests (every tile the data box reaches) are
// still read.
inline constexpr int kManifestFormatVersion = 2;
inline constexpr int kOldestManifestFormatVersion = 1;

// The local projected frame of the region: a transverse Mercator on WGS-84 centred on the
// region (scale 1, no false origin), the seed's flat-earth assumption. Every position in the
// database is in this frame, metres, x east, y north, z up above mean sea level.
struct Frame {
  double origin_latitude_deg = 0;
  double origin_longitude_deg = 0;
  std::string proj_definition;  // the same frame as a PROJ string, for other tools
  // A frame that is a source's own projection, shifted (so that posts fall on its samples:
  // pipeline/ingest/aligned_frame.h), is not the local transverse Mercator at its origin; it is
  // reached from it by a rotation and scale fitted at the origin: frame = R(-rotation) tm / scale.
  // Identity (0, 1) for the local transverse Mercator. GeoFrame applies it for the runtime,
  // which places latitudes and longitudes without PROJ.
  double grid_rotation_deg = 0;
  double grid_scale = 1;
};

struct LevelInfo {
  int level = 0;
  double error_budget_m = 0;
  double tile_size_m = 0;
  double post_spacing_m = 0;
  std::uint64_t tile_count = 0;
  std::uint64_t triangle_count = 0;  // surface triangles, skirts excluded
  std::uint64_t bytes = 0;           // sum of the level's tile files
  double max_measured_error_m = 0;
};

// Finest-level tiles x0 <= x < x1 of tile row y.
struct TileRun {
  std::uint32_t y = 0, x0 = 0, x1 = 0;
  bool operator==(const TileRun&) const = default;
};

struct SourceInfo {
  std::string path;     // as given to the build
  std::string sha256;   // of the file's bytes
  std::string driver;   // GDAL driver that read it
};

// The vector features a build conformed the terrain to (pipeline/features/feature_set.h), and
// the deliberate change they made: inside them and their transition band the surface is the
// features' rule, not the source's, by these amounts at most.
struct FeatureRecord {
  std::string path;    // as given to the build
  std::string sha256;  // of the file's bytes
  std::string crs;     // --features-crs as given, empty: the file's own
  bool fit_to_terrain = false;  // --feature-heights fit: given heights moved to the terrain's level
  double max_shift_m = 0;       // the largest such move
  std::uint64_t count = 0;
  double band_m = 0;          // width of the transition band around each feature
  double area_m2 = 0;         // of the feature polygons
  std::uint64_t posts = 0;    // finest posts changed
  double max_cut_m = 0;       // largest lowering of a post
  double max_fill_m = 0;      // largest raising
  std::uint64_t segments = 0;  // outline segments made exact edges of the finest tiles
};

struct Manifest {
  int format_version = kManifestFormatVersion;
  std::string name;
  Frame frame;
  // The root tile's square in the frame: south-west corner and side.
  double root_origin_x_m = 0;
  double root_origin_y_m = 0;
  double root_size_m = 0;
  std::uint16_t posts_per_side = 0;
  // Vertex lattice units per finest post: a tile's sample_spacing_m is the finest post spacing
  // over this (1, or a power of two up to 2^10 when source samples between the posts are
  // vertices: pipeline/plan/quadtree_plan.h).
  std::uint32_t vertex_units_per_post = 1;
  // Extent of real data in the frame (tiles beyond it are not written).
  double data_min_x_m = 0, data_min_y_m = 0, data_max_x_m = 0, data_max_y_m = 0;
  double min_height_m = 0, max_height_m = 0;
  std::vector<LevelInfo> levels;  // index = level
  // The finest tiles that exist (those some source covers), as runs along tile rows, sorted by
  // row then column; a coarser tile exists when one of its finest descendants does. Empty in a
  // version 1 manifest: then every tile the data box reaches exists.
  std::vector<TileRun> finest_tile_runs;
  std::uint64_t tile_count = 0;
  std::string root_tile;          // path of the root tile file, relative to the database
  std::vector<SourceInfo> sources;
  bool synthetic_detail = false;  // fractal detail was added below the source's resolution
  std::optional<FeatureRecord> features;
  std::string build_options;      // the options of the build, as the command line gave them
  std::string created_by;         // "fvss-db 0.1.0"
};

}  // namespace fvss::formats
