// Two-dimensional ungridded DAVE-ML tables (ungriddedTableDef): the value at a point is the
// linear interpolation over the Delaunay triangulation of the table's points. DAVE-ML 2.0 leaves
// the method to the implementation; this is the common choice, exact for data lying on a plane
// and continuous everywhere. The triangulation is made once (Bowyer-Watson) with each
// independent variable scaled to [0, 1] over its points' range, so variables of different units
// (alpha in degrees, Mach) weigh alike. Outside the points' convex hull the value is that of the
// nearest point on the hull (no extrapolation), as DAVE-ML's default "neither" rule.
#pragma once

#include <array>
#include <vector>

#include "formats/result.h"

namespace fvss::fdm::daveml {

class Scattered2D {
 public:
  // points: (x, y, value). Refuses fewer than 3 points, duplicates and collinear sets.
  static Result<Scattered2D> build(const std::vector<std::array<double, 3>>& points);

  // Not const: the last triangle found is where the next search starts.
  double operator()(double x, double y);

  std::size_t triangles() const { return triangles_.size(); }

 private:
  bool inside(int t, double u, double v, std::array<double, 3>& weights) const;
  double on_hull(double u, double v) const;

  std::vector<std::array<double, 2>> uv_;  // the points scaled to [0, 1]^2
  std::vector<double> value_;
  std::vector<std::array<int, 3>> triangles_;
  std::vector<std::array<int, 2>> hull_;  // edges on the convex hull
  double x0_ = 0, y0_ = 0, sx_ = 1, sy_ = 1;
  int cursor_ = 0;
};

}  // namespace fvss::fdm::daveml
