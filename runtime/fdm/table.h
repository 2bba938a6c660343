// A 1-D lookup table with linear interpolation, held at its end values outside its range.
// Lookups take a caller-owned cursor (the last interval used) so a simulation that moves
// smoothly through a table finds its interval in O(1) without searching.
#pragma once

#include <cstddef>
#include <vector>

namespace fvss::fdm {

struct Table1D {
  std::vector<double> x;  // strictly increasing, at least 2 entries when non-empty
  std::vector<double> y;  // same size as x

  bool empty() const { return x.empty(); }

  double operator()(double v, std::size_t& cursor) const {
    const std::size_t last = x.size() - 1;
    if (v <= x[0]) return y[0];
    if (v >= x[last]) return y[last];
    std::size_t i = cursor < last ? cursor : last - 1;
    while (v < x[i]) --i;
    while (v >= x[i + 1]) ++i;
    cursor = i;
    const double t = (v - x[i]) / (x[i + 1] - x[i]);
    return y[i] + t * (y[i + 1] - y[i]);
  }
};

}  // namespace fvss::fdm
