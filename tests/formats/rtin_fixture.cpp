#include "tests/formats/rtin_fixture.h"

#include <algorithm>
#include <cassert>
#include <cmath>

namespace fvss::test {

namespace {

// Error of each triangle stored at its hypotenuse's midpoint, children folded into parents so
// that a split forces the splits that keep the mesh conforming.
std::vector<double> rtin_errors(const std::vector<double>& heights, int posts) {
  const int size = posts - 1;
  std::vector<double> errors(heights.size(), 0);
  const long long smallest = static_cast<long long>(size) * size;
  const long long count = smallest * 2 - 2, last_level = count - smallest;
  for (long long i = count - 1; i >= 0; --i) {
    long long id = i + 2;
    int ax = 0, ay = 0, bx = 0, by = 0, cx = 0, cy = 0;
    if (id & 1) bx = by = cx = size;
    else ax = ay = cy = size;
    while ((id >>= 1) > 1) {
      const int mx = (ax + bx) >> 1, my = (ay + by) >> 1;
      if (id & 1) {
        bx = ax, by = ay, ax = cx, ay = cy;
      } else {
        ax = bx, ay = by, bx = cx, by = cy;
      }
      cx = mx, cy = my;
    }
    const double interpolated = (heights[ay * posts + ax] + heights[by * posts + bx]) / 2;
    const int middle = ((ay + by) >> 1) * posts + ((ax + bx) >> 1);
    const double error = std::abs(interpolated - heights[middle]);
    if (i >= last_level) {
      errors[middle] = error;
    } else {
      const double left = errors[((ay + cy) >> 1) * posts + ((ax + cx) >> 1)];
      const double right = errors[((by + cy) >> 1) * posts + ((bx + cx) >> 1)];
      errors[middle] = std::max({errors[middle], error, left, right});
    }
  }
  return errors;
}

void emit(std::vector<std::uint32_t>& out, int posts, int ax, int ay, int bx, int by, int cx, int cy) {
  const long long area = static_cast<long long>(bx - ax) * (cy - ay) - static_cast<long long>(cx - ax) * (by - ay);
  const auto index = [posts](int x, int y) { return static_cast<std::uint32_t>(y * posts + x); };
  if (area > 0) out.insert(out.end(), {index(ax, ay), index(bx, by), index(cx, cy)});
  else out.insert(out.end(), {index(ax, ay), index(cx, cy), index(bx, by)});
}

void split(std::vector<std::uint32_t>& out, const std::vector<double>& errors, int posts, double max_error, int ax,
           int ay, int bx, int by, int cx, int cy) {
  const int mx = (ax + bx) >> 1, my = (ay + by) >> 1;
  if (std::abs(ax - cx) + std::abs(ay - cy) > 1 && errors[my * posts + mx] > max_error) {
    split(out, errors, posts, max_error, cx, cy, ax, ay, mx, my);
    split(out, errors, posts, max_error, bx, by, cx, cy, mx, my);
  } else {
    emit(out, posts, ax, ay, bx, by, cx, cy);
  }
}

std::vector<std::uint32_t> extract(const std::vector<double>& errors, int posts, double max_error) {
  std::vector<std::uint32_t> out;
  const int size = posts - 1;
  split(out, errors, posts, max_error, 0, 0, size, size, size, 0);
  split(out, errors, posts, max_error, size, size, 0, 0, 0, size);
  return out;
}

}  // namespace

std::vector<std::uint32_t> rtin_triangles(const std::vector<double>& heights, int posts, std::size_t target_triangles) {
  assert(posts >= 3 && ((posts - 1) & (posts - 2)) == 0 && heights.size() == std::size_t(posts) * posts);
  const std::vector<double> errors = rtin_errors(heights, posts);
  // More error allowed, fewer triangles: bisect the threshold on a log scale.
  double lo = 1e-6, hi = *std::max_element(errors.begin(), errors.end()) + 1;
  for (int step = 0; step < 40; ++step) {
    const double mid = std::sqrt(lo * hi);
    if (extract(errors, posts, mid).size() / 3 > target_triangles) lo = mid;
    else hi = mid;
  }
  return extract(errors, posts, hi);
}

}  // namespace fvss::test
