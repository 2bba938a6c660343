// Every feature's surface (feature_surface.h) composed into one height field over the terrain,
// and the sample grid the build meshes seen through it (FeaturedGrid): the posts inside a
// runway are the runway's rule, those in its band the blend, the rest the terrain as sampled.
// Every reader of the grid (the mesher's candidates, the verifier, normals, textures) so sees
// one surface, and the error bound is kept against it.
//
// Where features overlap, the one of higher precedence is laid over the others: water and
// rivers first, then aprons, taxiways and runways last, each blending into the surface the
// ones before it made (so a taxiway meeting a runway ramps onto the runway's level within the
// runway's band instead of stepping).
//
// A feature without an elevation or profile is levelled where it lies: an airfield surface at
// the terrain's mean under it, water at its shore's lowest post (the lowest post within one
// spacing outside its outline), both from the posts as resampled, before any feature.
//
// Heights given in the file are kept as surveyed (FeatureHeights::kSurveyed, the default), so a
// runway lies where its survey says even when the terrain source disagrees. Over a coarse or
// biased source that puts an airfield in a pit or on a mound (ETOPO5 reads 91 m at Shenyang
// Taoxian, whose runway is surveyed at 52-60 m: a 49 m cut), so kFitToTerrain moves each such
// feature's heights as a whole to the terrain's level under it, keeping its profile's shape
// (its slope along the runway); the shift is recorded.
#pragma once

#include <cstdint>
#include <vector>

#include "formats/geo_frame.h"
#include "formats/result.h"
#include "pipeline/features/feature_set.h"
#include "pipeline/features/feature_surface.h"
#include "pipeline/plan/sample_grid.h"

namespace fvss::pipeline {

// Where the finest samples lie in the frame: sample (column, row) is at
// (origin_x_m + column * spacing_m, origin_y_m + row * spacing_m).
struct GridPlacement {
  double origin_x_m = 0, origin_y_m = 0, spacing_m = 1;
  std::int64_t columns = 0, rows = 0;  // the stored grid's samples
  formats::FramePoint at(std::int64_t column, std::int64_t row) const {
    return {origin_x_m + static_cast<double>(column) * spacing_m, origin_y_m + static_cast<double>(row) * spacing_m};
  }
};

struct FrameBox {
  double min_x_m = 0, min_y_m = 0, max_x_m = 0, max_y_m = 0;
  bool meets(const FrameBox& o) const {
    return min_x_m <= o.max_x_m && o.min_x_m <= max_x_m && min_y_m <= o.max_y_m && o.min_y_m <= max_y_m;
  }
};

// What the features did to the terrain, over the posts they reach (the manifest records it).
enum class FeatureHeights { kSurveyed, kFitToTerrain };

struct FeatureChange {
  std::size_t features = 0;
  double area_m2 = 0;       // of the feature polygons
  std::uint64_t posts = 0;  // posts changed (inside a feature or its band)
  double max_cut_m = 0;     // largest lowering of a post, >= 0
  double max_fill_m = 0;    // largest raising, >= 0
  double min_height_m = 0, max_height_m = 0;  // of the changed posts, after
  double max_shift_m = 0;   // the largest |shift| of a feature's given heights (kFitToTerrain)
};

class FeatureField {
 public:
  // Levels the features that need it from `terrain` (the build's posts before any feature).
  static Result<FeatureField> make(const FeatureSet& set, const SampleGrid& terrain, const GridPlacement& placement,
                                   double band_m, FeatureHeights heights = FeatureHeights::kSurveyed);
  // The features' outlines alone, every surface level at 0 and no post changed: what a check
  // of the outlines in the meshes needs when no source is given, and (with the build's band)
  // where the source samples give way to the features (reaches).
  static FeatureField outlines(const FeatureSet& set, double band_m = 0);

  // The height at p once every feature is in the terrain, given the terrain's height there.
  double height_m(const formats::FramePoint& p, double terrain_m) const;
  // The same for many points of one box: only the features meeting it are tried.
  std::vector<int> features_meeting(const FrameBox& box) const;
  double height_m(const formats::FramePoint& p, double terrain_m, const std::vector<int>& meeting) const;
  // Whether p lies inside a feature polygon or its band (where the surface is the features').
  bool reaches(const formats::FramePoint& p, const std::vector<int>& meeting) const;
  bool reaches(const formats::FramePoint& p) const;  // the same, finding the features by p's bucket

  const std::vector<Feature>& features() const { return features_; }  // in precedence order
  const FeatureSurface& surface(int k) const { return surfaces_[static_cast<std::size_t>(k)]; }
  const FrameBox& reach(int k) const { return reach_[static_cast<std::size_t>(k)]; }
  const FeatureChange& change() const { return change_; }
  double band_m() const { return band_m_; }

  // The posts the features change, with their new heights: sorted by (row, column).
  struct ChangedPost {
    std::int64_t row = 0, column = 0;
    float z = 0;
  };
  const std::vector<ChangedPost>& changed_posts() const { return posts_; }
  // The changed posts of one row: posts_[first, end), found without searching them all.
  std::pair<std::size_t, std::size_t> changed_in_row(std::int64_t row) const;

 private:
  FeatureField() = default;
  void index();
  Status rasterise(const SampleGrid& terrain, const GridPlacement& placement);

  std::vector<Feature> features_;
  std::vector<FeatureSurface> surfaces_;
  std::vector<FrameBox> reach_;  // each feature's outline and band
  double band_m_ = 0;
  FeatureChange change_;
  std::vector<ChangedPost> posts_;
  std::vector<std::size_t> row_first_;  // posts_ of row r from row_first_[r - first_row_]
  std::int64_t first_row_ = 0;
  // A bucket grid over the features' reach, so a block finds its few features quickly.
  FrameBox all_{};
  double bucket_m_ = 1;
  std::int64_t buckets_x_ = 0, buckets_y_ = 0;
  std::vector<std::vector<int>> buckets_;
};

// The build's sample grid with the features in it (see the top): the terrain's samples with
// the changed posts the field found laid over them.
class FeaturedGrid final : public SampleGrid {
 public:
  FeaturedGrid(const SampleGrid& terrain, const FeatureField& field) : terrain_(terrain), field_(field) {}
  Status read(SampleBlock& block) const override;

 private:
  const SampleGrid& terrain_;
  const FeatureField& field_;
};

// The terrain's height at p, bilinear between the posts around it (no feature).
Result<double> terrain_height_m(const SampleGrid& terrain, const GridPlacement& placement, const formats::FramePoint& p);

}  // namespace fvss::pipeline
