// A right-triangulated irregular network (RTIN) of a (2^k + 1)^2 height grid, the way
// Martini (Agafonkin, mapbox/martini, after Evans, Kirkpatrick and Townsend 2001) builds it:
// always a conforming planar triangulation of the square, so the fixtures' meshes are what a
// height field must be (every point covered once), unlike a general edge-collapse simplifier's.
#pragma once

#include <cstdint>
#include <vector>

namespace fvss::test {

// Triangles as grid indices (row-major, row 0 south), counter-clockwise seen from above; the
// error threshold is searched so that there are about `target_triangles` of them.
std::vector<std::uint32_t> rtin_triangles(const std::vector<double>& heights, int posts, std::size_t target_triangles);

}  // namespace fvss::test
