// The surface a feature gives the terrain (feature_set.h says what each class asks for): inside
// it, the feature's rule; around it, a transition band over which the terrain blends into the
// rule (a runway's shoulders, a lake's banks); beyond the band, the terrain untouched.
//  - A runway with a profile: flat across its width, linear along its axis between the profile
//    points (each point projected on the axis; beyond the first and last, their heights held).
//    The axis is the profile's first-to-last direction.
//  - A river: linear along its centreline between the levels the caller gives at the
//    centreline's points (feature_field.h finds them; a surface flat across its width that
//    falls downstream), the position along it that of the nearest centreline point.
//  - Any other polygon with elevation_m: level at it. Without: level at the height the caller
//    gives (the terrain's mean under it for a runway or apron, its shore's lowest for water).
// The blend weight is smoothstep(d / band) of the distance d outside the polygon: 0 on the edge
// (the rule exactly, so the feature's boundary edges carry its heights), 1 at the band's outer
// edge, with zero slope at both ends so neither edge shows a crease in the shading.
// A river drawn as a line arrives with its width's outline as its polygon (the reader widens
// it); a shore is a line only and has no surface of its own here.
#pragma once

#include "formats/geo_frame.h"
#include "pipeline/features/feature_set.h"

namespace fvss::pipeline {

// Where the ring edge from b to a crosses the line at height y, when it does (a and b on either
// side, the upper end exclusive): the one crossing expression of the even-odd rule, so the point
// test (FeatureSurface::inside) and the painter's line of samples (feature_paint.cpp) agree.
inline bool crosses(const formats::FramePoint& a, const formats::FramePoint& b, double y) {
  return (a.y_m > y) != (b.y_m > y);
}
inline double crossing_x(const formats::FramePoint& a, const formats::FramePoint& b, double y) {
  return (b.x_m - a.x_m) * (y - a.y_m) / (b.y_m - a.y_m) + a.x_m;
}

class FeatureSurface {
 public:
  // `level_m`: the height of a polygon feature without elevation_m or profile.
  FeatureSurface(const Feature& feature, double level_m, double band_m);
  // A river's: `centreline` with the level at each of its points.
  FeatureSurface(const Feature& feature, const std::vector<ProfilePoint>& centreline, double band_m);

  // Whether p is inside the polygon (on an edge counts as inside; holes are outside).
  bool contains(const formats::FramePoint& p) const;
  // Inside by the crossing number alone (a point on an edge may fall either side): for
  // painting, where the edge is a texel's share anyway.
  bool inside(const formats::FramePoint& p) const;
  // The distance from p to the polygon's boundary, m.
  double distance_to_edge(const formats::FramePoint& p) const;
  // The feature's own height at p: its rule, wherever p is (the profile extended across).
  double rule_m(const formats::FramePoint& p) const;
  // The terrain's height at p once the feature is in it, given the height it had.
  double surface_m(const formats::FramePoint& p, double terrain_m) const;

  double band_m() const { return band_m_; }
  const Feature& feature() const { return feature_; }

  bool contains(const formats::FramePoint& p, double distance_to_edge_m) const;

 private:
  double axis_position_m(const formats::FramePoint& p) const;

  Feature feature_;  // a copy: a surface outlives the feature set it was made from
  double level_m_, band_m_;
  // The profile's axis: a runway's first-to-last profile point (a line, extended beyond both),
  // a river's centreline (a polyline, the position that of the nearest point on it).
  std::vector<formats::FramePoint> axis_;
  std::vector<double> axis_s_;      // distance along the axis of each axis point
  std::vector<double> profile_s_;   // each profile point's distance along the axis, increasing
  std::vector<double> profile_h_;
};

}  // namespace fvss::pipeline
