// DAVE-ML's spline interpolations (interpolate="cubicSpline" / "quadraticSpline") along one axis
// of a gridded table. A spline through given breakpoints is linear in the values, so each axis
// keeps the matrix that maps its values to the spline's free parameters (worked out once, when
// the model is compiled), and each evaluation turns the input into one weight per breakpoint;
// the table's value is then the weighted sum over the axes' weights (tensor product), the other
// axes contributing their two linear weights.
//
// DAVE-ML names the two splines but not their end conditions, so these are ours:
//  - cubicSpline: the natural cubic spline (zero second derivative at both end breakpoints),
//    C2 throughout; with two breakpoints, the straight line.
//  - quadraticSpline: the C1 quadratic spline with a knot at every breakpoint whose first two
//    intervals are one parabola (the quadratic analogue of the cubic "not-a-knot" end), so it
//    reproduces any parabola exactly; with two breakpoints, the straight line.
// Beyond the end breakpoints an axis that may extrapolate extends its end polynomial; one that
// may not holds the end value (the input is held at the end), as for linear axes.
#pragma once

#include <vector>

#include "runtime/fdm/daveml/source.h"

namespace fvss::fdm::daveml {

inline bool is_spline(Interpolation i) {
  return i == Interpolation::kCubicSpline || i == Interpolation::kQuadraticSpline;
}

// The count x count matrix (row-major) from the values at the breakpoints to the spline's
// parameters at them: second derivatives (cubic) or slopes (quadratic).
std::vector<double> spline_matrix(Interpolation kind, const double* breakpoints, int count);

// The weight of each breakpoint's value at fraction t of interval [i, i + 1] (t outside 0..1
// extrapolates), written to weights[0, count).
void spline_weights(Interpolation kind, const double* breakpoints, int count, const double* matrix, int i, double t,
                    double* weights);

}  // namespace fvss::fdm::daveml
