// Ungridded DAVE-ML tables of three or more variables whose points do not fill a grid: the
// value at a point is the linear interpolation over a Delaunay triangulation of the table's
// points, as for two variables (scattered.h), in d dimensions (simplices of d + 1 points).
// Exact for data lying on a hyperplane, continuous everywhere. Outside the points' convex hull
// the value is that of the nearest point of the hull (no extrapolation: DAVE-ML's "neither").
//
// Why a perturbation: aerodynamic tables are partial grids, whose points are cospherical by the
// dozen (every cube of a grid), where a floating-point Delaunay test decides ties at random and
// Bowyer-Watson's cavities stop being star-shaped. Each point is moved, for the triangulation
// only, by a fixed pseudo-random offset of at most 2^-20 of its variable's range: ties are then
// broken the same way every time, so the triangulation is one of the Delaunay triangulations
// of the exact points (deterministic), and the interpolation inside each simplex uses the
// exact points (so a grid's cell is split into simplices, each exact on its corners). The
// finished triangulation is verified (no facet shared by more than two simplices, and the two
// that share one on opposite sides of it); a set it cannot triangulate soundly is refused,
// never interpolated wrongly. Without the offsets, a 5 x 4 x 4 x 3 grid with a fifth of its
// inner points missing is refused; with them it is sound (tests/fdm/daveml_test.cpp).
//
// Cost: building is O(n x simplices), about 0.1 s for 300 points in 3 variables; a look-up
// inside the hull walks the simplices from the last one found; one outside it searches the hull
// facets nearest first, about a millisecond for 240 points in 4 variables.
#pragma once

#include <cstdint>
#include <span>
#include <vector>

#include "formats/result.h"

namespace fvss::fdm::daveml {

class ScatteredND {
 public:
  static constexpr int kMaxPoints = 2000;  // Bowyer-Watson here is O(n x simplices): a few seconds at most
  static constexpr int kMaxSimplices = 200000;

  // points: d coordinates then the value, d = 3..8. Refuses fewer than d + 1 points, duplicates,
  // sets lying in one hyperplane, and more than kMaxPoints points.
  static Result<ScatteredND> build(int dimensions, const std::vector<std::vector<double>>& points);

  // The value at x (d inputs). Not const: the last simplex found is where the next search starts.
  double operator()(std::span<const double> x);

  int dimensions() const { return d_; }
  std::size_t simplices() const { return simplices_.size() / static_cast<std::size_t>(d_ + 1); }

 private:
  bool weights_in(std::size_t s, const double* u, double* w) const;
  double on_hull(const double* u) const;

  int d_ = 0;
  std::vector<double> points_;    // n x d, scaled to [0, 1]^d
  std::vector<double> values_;    // n
  std::vector<int> simplices_;    // S x (d + 1) point indices
  std::vector<double> inverse_;   // S x d x d: barycentric coordinates 1..d = inverse (u - p0)
  std::vector<int> hull_;         // H x d point indices: the facets used by one simplex
  std::vector<double> hull_centre_, hull_radius_;  // H x d, H: each hull facet's bounding sphere
  std::vector<double> origin_, scale_;  // per variable: u = (x - origin) / scale
  std::size_t cursor_ = 0;
};

}  // namespace fvss::fdm::daveml
