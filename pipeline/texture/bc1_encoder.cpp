#include "pipeline/texture/bc1_encoder.h"

#include <algorithm>
#include <array>
#include <cassert>
#include <cmath>
#include <cstdint>

#if defined(__SSE2__)
#include <emmintrin.h>
#endif

#include "formats/bc1.h"

namespace fvss::pipeline {

namespace {

using Vec3 = std::array<float, 3>;

struct Block {
  std::array<Vec3, 16> texels;
  // The same texels as integers: palette colours are integers too (565 expanded, and the
  // thirds floored), so squared distances are exact in either form and assign() works on these.
  std::array<std::int32_t, 16> r, g, b;
  // For the vector assign(): red and green interleaved, and blue with a zero after each.
  alignas(16) std::array<std::int16_t, 32> rg, bz;
};

std::uint16_t to_565(const Vec3& c) {
  // std::lround of a non-negative float below 64: x + 0.5f is exact from 0.5 up.
  auto q = [](float v, int max) {
    const float x = std::clamp(v, 0.f, 255.f) * static_cast<float>(max) / 255.f;
    return x < 0.5f ? 0u : static_cast<unsigned>(x + 0.5f);
  };
  return static_cast<std::uint16_t>(q(c[0], 31) << 11 | q(c[1], 63) << 5 | q(c[2], 31));
}

std::array<std::int32_t, 3> from_565(std::uint16_t c) {
  const std::int32_t r = c >> 11 & 31, g = c >> 5 & 63, b = c & 31;
  return {r << 3 | r >> 2, g << 2 | g >> 4, b << 3 | b >> 2};
}

struct Encoded {
  std::uint16_t c0 = 0, c1 = 0;
  std::array<std::uint8_t, 16> index{};
  std::int32_t error = 0;  // sum of squared distances (at most 16 * 3 * 255^2)
};

struct Palette {
  std::array<std::int32_t, 4> r, g, b;
};

// As formats::decode_bc1_block builds it, integer-exact, so the error measured here is the
// decoded one: index 0 is end a, 1 end b, 2 two thirds a, 3 two thirds b (thirds floored).
Palette palette(std::uint16_t c0, std::uint16_t c1) {
  const auto a = from_565(c0), b = from_565(c1);
  Palette p;
  for (int k = 0; k < 4; ++k) {
    const std::int32_t wa = k == 0 ? 3 : k == 1 ? 0 : k == 2 ? 2 : 1;  // thirds of end a
    p.r[k] = (wa * a[0] + (3 - wa) * b[0]) / 3;
    p.g[k] = (wa * a[1] + (3 - wa) * b[1]) / 3;
    p.b[k] = (wa * a[2] + (3 - wa) * b[2]) / 3;
  }
  return p;
}

#if defined(__SSE2__)
// Four texels at a time: differences fit 16 bits and madd sums red^2 + green^2 (and blue^2 + 0)
// exactly in 32; a palette entry replaces the best only when strictly nearer, as below.
std::int32_t assign_texels(const Block& block, const Palette& p, std::array<std::uint8_t, 16>& index) {
  __m128i total = _mm_setzero_si128();
  for (int group = 0; group < 4; ++group) {
    const __m128i rg = _mm_load_si128(reinterpret_cast<const __m128i*>(&block.rg[8 * group]));
    const __m128i bz = _mm_load_si128(reinterpret_cast<const __m128i*>(&block.bz[8 * group]));
    __m128i best = _mm_setzero_si128(), best_index = _mm_setzero_si128();
    for (int k = 0; k < 4; ++k) {
      const __m128i drg = _mm_sub_epi16(rg, _mm_set1_epi32(p.g[k] << 16 | p.r[k]));
      const __m128i db = _mm_sub_epi16(bz, _mm_set1_epi32(p.b[k]));
      const __m128i d = _mm_add_epi32(_mm_madd_epi16(drg, drg), _mm_madd_epi16(db, db));
      if (k == 0) {
        best = d;
        continue;
      }
      const __m128i nearer = _mm_cmplt_epi32(d, best);
      best = _mm_or_si128(_mm_and_si128(nearer, d), _mm_andnot_si128(nearer, best));
      best_index = _mm_or_si128(_mm_and_si128(nearer, _mm_set1_epi32(k)), _mm_andnot_si128(nearer, best_index));
    }
    total = _mm_add_epi32(total, best);
    alignas(16) std::int32_t chosen[4];
    _mm_store_si128(reinterpret_cast<__m128i*>(chosen), best_index);
    for (int t = 0; t < 4; ++t) index[4 * group + t] = static_cast<std::uint8_t>(chosen[t]);
  }
  alignas(16) std::int32_t sums[4];
  _mm_store_si128(reinterpret_cast<__m128i*>(sums), total);
  return sums[0] + sums[1] + sums[2] + sums[3];
}
#else
std::int32_t assign_texels(const Block& block, const Palette& p, std::array<std::uint8_t, 16>& index) {
  std::int32_t total = 0;
  for (int i = 0; i < 16; ++i) {
    std::int32_t best = 0, best_index = 0;
    for (std::int32_t k = 0; k < 4; ++k) {
      const std::int32_t dr = block.r[i] - p.r[k], dg = block.g[i] - p.g[k], db = block.b[i] - p.b[k];
      const std::int32_t d = dr * dr + dg * dg + db * db;
      if (k == 0 || d < best) best = d, best_index = k;
    }
    index[i] = static_cast<std::uint8_t>(best_index);
    total += best;
  }
  return total;
}
#endif

// Nearest of the four-colour palette for every texel; ties go to the lower index.
Encoded assign(const Block& block, std::uint16_t c0, std::uint16_t c1) {
  Encoded e{c0, c1, {}, 0};
  e.error = assign_texels(block, palette(c0, c1), e.index);
  return e;
}

// The four-colour mode needs c0 > c1; swapping the ends swaps indices 0<->1 and 2<->3.
Encoded in_four_colour_order(Encoded e) {
  if (e.c0 > e.c1) return e;
  if (e.c0 == e.c1) {
    e.index.fill(0);
    return e;
  }
  std::swap(e.c0, e.c1);
  for (auto& i : e.index) i = static_cast<std::uint8_t>(i ^ 1);
  return e;
}

Vec3 principal_axis(const Block& block, const Vec3& mean) {
  float cov[6] = {};  // rr rg rb gg gb bb
  for (const Vec3& t : block.texels) {
    const float r = t[0] - mean[0], g = t[1] - mean[1], b = t[2] - mean[2];
    cov[0] += r * r, cov[1] += r * g, cov[2] += r * b, cov[3] += g * g, cov[4] += g * b, cov[5] += b * b;
  }
  // Start from the covariance row of the widest channel: never orthogonal to the principal axis
  // (a fixed start such as (1, 1, 1) is, for a red/green block).
  const float rr = cov[0], gg = cov[3], bb = cov[5];
  Vec3 axis = rr >= gg && rr >= bb ? Vec3{cov[0], cov[1], cov[2]}
              : gg >= bb           ? Vec3{cov[1], cov[3], cov[4]}
                                   : Vec3{cov[2], cov[4], cov[5]};
  for (int iteration = 0; iteration < 8; ++iteration) {
    const Vec3 next{cov[0] * axis[0] + cov[1] * axis[1] + cov[2] * axis[2],
                    cov[1] * axis[0] + cov[3] * axis[1] + cov[4] * axis[2],
                    cov[2] * axis[0] + cov[4] * axis[1] + cov[5] * axis[2]};
    const float length = std::max({std::abs(next[0]), std::abs(next[1]), std::abs(next[2])});
    if (length < 1e-6f) return {0, 0, 0};
    axis = {next[0] / length, next[1] / length, next[2] / length};
  }
  // Unit length: the end points are the mean plus the extreme projections along it.
  const float norm = std::sqrt(axis[0] * axis[0] + axis[1] * axis[1] + axis[2] * axis[2]);
  return {axis[0] / norm, axis[1] / norm, axis[2] / norm};
}

// End points that minimise the squared error for the given indices (a 2x2 normal system per
// channel, shared matrix).
bool least_squares_ends(const Block& block, const Encoded& e, Vec3& a, Vec3& b) {
  static constexpr float kWeight[4] = {1.f, 0.f, 2.f / 3.f, 1.f / 3.f};  // share of end a
  float aa = 0, ab = 0, bb = 0;
  Vec3 ax{}, bx{};
  for (int i = 0; i < 16; ++i) {
    const float w = kWeight[e.index[i]], v = 1 - w;
    aa += w * w, ab += w * v, bb += v * v;
    for (int ch = 0; ch < 3; ++ch) ax[ch] += w * block.texels[i][ch], bx[ch] += v * block.texels[i][ch];
  }
  const float det = aa * bb - ab * ab;
  if (std::abs(det) < 1e-6f) return false;
  for (int ch = 0; ch < 3; ++ch) {
    a[ch] = (bb * ax[ch] - ab * bx[ch]) / det;
    b[ch] = (aa * bx[ch] - ab * ax[ch]) / det;
  }
  return true;
}

Encoded encode_block(const Block& block) {
  Vec3 mean{};
  for (const Vec3& t : block.texels)
    for (int ch = 0; ch < 3; ++ch) mean[ch] += t[ch] / 16.f;
  const Vec3 axis = principal_axis(block, mean);
  float lo = 0, hi = 0;
  for (const Vec3& t : block.texels) {
    const float p = (t[0] - mean[0]) * axis[0] + (t[1] - mean[1]) * axis[1] + (t[2] - mean[2]) * axis[2];
    lo = std::min(lo, p), hi = std::max(hi, p);
  }
  const Vec3 a{mean[0] + hi * axis[0], mean[1] + hi * axis[1], mean[2] + hi * axis[2]};
  const Vec3 b{mean[0] + lo * axis[0], mean[1] + lo * axis[1], mean[2] + lo * axis[2]};
  Encoded best = assign(block, to_565(a), to_565(b));
  for (int round = 0; round < 2; ++round) {
    Vec3 ra, rb;
    if (!least_squares_ends(block, best, ra, rb)) break;
    const Encoded refined = assign(block, to_565(ra), to_565(rb));
    if (!(refined.error < best.error)) break;
    best = refined;
  }
  return in_four_colour_order(best);
}

}  // namespace

std::vector<std::uint8_t> encode_bc1(std::span<const std::uint8_t> rgba, std::uint32_t width, std::uint32_t height) {
  assert(rgba.size() == std::size_t{width} * height * 4);
  std::vector<std::uint8_t> out(formats::bc1_level_bytes(width, height));
  const std::uint32_t blocks_x = (width + 3) / 4;
  for (std::uint32_t by = 0; by < (height + 3) / 4; ++by)
    for (std::uint32_t bx = 0; bx < blocks_x; ++bx) {
      Block block;
      for (std::uint32_t y = 0; y < 4; ++y)
        for (std::uint32_t x = 0; x < 4; ++x) {
          const std::uint32_t sx = std::min(4 * bx + x, width - 1), sy = std::min(4 * by + y, height - 1);
          const std::uint8_t* t = &rgba[4 * (std::size_t{sy} * width + sx)];
          block.texels[4 * y + x] = {static_cast<float>(t[0]), static_cast<float>(t[1]), static_cast<float>(t[2])};
          const std::uint32_t i = 4 * y + x;
          block.r[i] = t[0], block.g[i] = t[1], block.b[i] = t[2];
          block.rg[2 * i] = t[0], block.rg[2 * i + 1] = t[1], block.bz[2 * i] = t[2], block.bz[2 * i + 1] = 0;
        }
      const Encoded e = encode_block(block);
      std::uint8_t* o = &out[(std::size_t{by} * blocks_x + bx) * formats::kBc1BlockBytes];
      o[0] = static_cast<std::uint8_t>(e.c0), o[1] = static_cast<std::uint8_t>(e.c0 >> 8);
      o[2] = static_cast<std::uint8_t>(e.c1), o[3] = static_cast<std::uint8_t>(e.c1 >> 8);
      std::uint32_t bits = 0;
      for (int i = 0; i < 16; ++i) bits |= std::uint32_t{e.index[i]} << (2 * i);
      for (int k = 0; k < 4; ++k) o[4 + k] = static_cast<std::uint8_t>(bits >> (8 * k));
    }
  return out;
}

}  // namespace fvss::pipeline
