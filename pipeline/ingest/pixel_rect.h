// Half-open rectangles of pixel (or cell) indices, and the index arithmetic of a 2:1 pyramid
// shared by void filling and detail synthesis: level k+1 has ceil(n_k / 2) cells per axis and
// cell p of level k+1 covers cells 2p and 2p+1 of level k.
#pragma once

#include <algorithm>
#include <cstddef>
#include <vector>

namespace fvss::pipeline {

struct PixelRect {
  long long c0 = 0, r0 = 0, c1 = 0, r1 = 0;  // columns [c0, c1), rows [r0, r1)

  long long width() const { return c1 - c0; }
  long long height() const { return r1 - r0; }
  bool empty() const { return c1 <= c0 || r1 <= r0; }
  std::size_t area() const { return empty() ? 0 : static_cast<std::size_t>(width()) * static_cast<std::size_t>(height()); }
  bool contains(const PixelRect& o) const { return o.c0 >= c0 && o.r0 >= r0 && o.c1 <= c1 && o.r1 <= r1; }
};

inline PixelRect clamp_rect(PixelRect r, long long width, long long height) {
  r.c0 = std::clamp(r.c0, 0LL, width);
  r.c1 = std::clamp(r.c1, 0LL, width);
  r.r0 = std::clamp(r.r0, 0LL, height);
  r.r1 = std::clamp(r.r1, 0LL, height);
  return r;
}

inline PixelRect union_rect(const PixelRect& a, const PixelRect& b) {
  if (a.empty()) return b;
  if (b.empty()) return a;
  return {std::min(a.c0, b.c0), std::min(a.r0, b.r0), std::max(a.c1, b.c1), std::max(a.r1, b.r1)};
}

inline long long half_up(long long n) { return (n + 1) / 2; }

// floor(a / 2) for negative a too.
inline long long floor_half(long long a) { return a >= 0 ? a / 2 : -((-a + 1) / 2); }

// The children of a rectangle of parents, clipped to the child level's size.
inline PixelRect children_of(const PixelRect& p, long long child_w, long long child_h) {
  return clamp_rect({2 * p.c0, 2 * p.r0, 2 * p.c1, 2 * p.r1}, child_w, child_h);
}

// A value plus a plain grid over a rectangle: the working arrays of both pyramids.
template <class T>
struct RectGrid {
  PixelRect rect;
  std::vector<T> v;

  void reset(const PixelRect& r, T fill = T{}) {
    rect = r;
    v.assign(r.area(), fill);
  }
  T& at(long long c, long long r) { return v[static_cast<std::size_t>(r - rect.r0) * rect.width() + (c - rect.c0)]; }
  const T& at(long long c, long long r) const {
    return v[static_cast<std::size_t>(r - rect.r0) * rect.width() + (c - rect.c0)];
  }
};

}  // namespace fvss::pipeline
