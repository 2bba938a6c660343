// The 64-bit digests of what a tile was built from (pipeline/assembly/input_digests.h): FNV-1a
// over bytes, and a finaliser that mixes in a part's number so parts can be summed in any order
// (by any rank) to the same digest. Not cryptographic: they tell changed inputs from unchanged.
#pragma once

#include <cstddef>
#include <cstdint>

namespace fvss::pipeline {

inline constexpr std::uint64_t kDigestSeed = 1469598103934665603ull;

inline std::uint64_t fnv1a(const void* data, std::size_t bytes, std::uint64_t h = kDigestSeed) {
  const auto* p = static_cast<const unsigned char*>(data);
  for (std::size_t i = 0; i < bytes; ++i) h = (h ^ p[i]) * 1099511628211ull;
  return h;
}

// splitmix64's finaliser of h and the part's number.
inline std::uint64_t mix_digest(std::uint64_t h, std::uint64_t part) {
  std::uint64_t z = h + 0x9e3779b97f4a7c15ull * (part + 1);
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ull;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebull;
  return z ^ (z >> 31);
}

}  // namespace fvss::pipeline
