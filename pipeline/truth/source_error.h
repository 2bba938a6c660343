// The error of a database against its sources' own samples, tile by tile and level by level:
// for every tile, the vertical distance between its surface (tile_surface.h) and every source
// sample whose position falls in its square and in the data box (source_points.h; beyond the
// box, a tile hanging over the data's edge holds the posts' clamped edge, not data). What `fvss-db check --source`
// proves against the level budgets and what `fvss-db info` shows; it reads the tiles as any
// client does and the samples from the source files, nothing the build kept.
//
// A sample on the line two tiles share is measured in both; counts are measurements.
#pragma once

#include <cstdint>
#include <functional>
#include <vector>

#include "formats/database.h"
#include "formats/result.h"
#include "formats/tile_key.h"
#include "pipeline/truth/source_points.h"

namespace fvss::pipeline::truth {

struct SampleMiss {
  formats::TileKey key;
  SourcePoint sample;
  double surface_m = 0;
  double error_m = -1;  // -1: none
};

struct LevelTruth {
  int level = 0;
  double budget_m = 0;
  std::uint64_t tiles = 0;
  std::uint64_t samples = 0;       // measurements
  std::uint64_t over_budget = 0;   // measurements farther than the budget
  std::uint64_t tiles_over = 0;
  double max_error_m = 0;
  double p99_error_m = 0;
  double median_error_m = 0;
  double max_recorded_m = 0;       // what the level's tiles record (their measured_error_m)
  SampleMiss worst;
  // Void pixels are not samples: with TruthOptions::fill_at, the surface at their positions
  // against the build's fill there, reported apart and held to nothing.
  std::uint64_t void_positions = 0;
  double max_fill_deviation_m = 0;
  // Samples where the surface is a feature's by design (TruthOptions::by_design): counted,
  // held to nothing here (check proves the features' surface against the featured posts).
  std::uint64_t feature_samples = 0;
};

struct TruthReport {
  std::vector<LevelTruth> levels;   // index = level
  std::uint64_t void_pixels = 0;    // in the finest tiles' squares: fill, not samples
  std::uint64_t unplaced = 0;       // samples in a tile's square that no triangle held (a defect)
  std::vector<SampleMiss> tiles_over;  // per tile over budget its worst sample, first max_listed in plan order
  std::uint64_t tiles_over_count = 0;
};

struct TruthOptions {
  int threads = 0;
  bool progress = false;
  std::size_t max_listed = 20;
  // The fill's height at a frame position (the elevation surface the build resampled); empty:
  // voids are only counted. Thread-safe.
  std::function<Result<double>(double x_m, double y_m)> fill_at;
  // True where the surface is not the samples' by design (inside a feature or its band); empty:
  // nowhere. Thread-safe.
  std::function<bool(double x_m, double y_m)> by_design;
};

Result<TruthReport> measure_against_sources(const formats::Database& db, const SourcePoints& points,
                                            const TruthOptions& options);

}  // namespace fvss::pipeline::truth
