// Private to runtime/fdm/daveml: the plan's instruction set, shared by the compiler
// (compile.cpp) and the evaluator (model.cpp).
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdint>

#include "runtime/fdm/daveml/model.h"

namespace fvss::fdm::daveml {

inline constexpr int kMaxAxes = 8;            // independent variables of one table
inline constexpr int kMaxTemporaries = 1024;  // intermediate results of one calculation

// Every instruction and what it does to its slots (`a`, `B` the operands, `out` the result), in
// one list: the enum and the evaluator's dispatch are made from it, so they cannot disagree.
#define FVSS_DAVEML_CODES(X)                                                          \
  X(kCopy, out = a)                                                                   \
  X(kAxis, find_interval(axes_[in->a]))                                               \
  X(kTable1, out = linear1(lookups_[in->a]))                                          \
  X(kTable2, out = linear2(lookups_[in->a]))                                          \
  X(kLookup, out = lookup(lookups_[in->a]))                                           \
  X(kSelect, if (truth(B)) out = a)                                                   \
  X(kLimit, out = std::clamp(out, variables_[in->dst].min, variables_[in->dst].max))  \
  X(kNeg, out = -a)                                                                   \
  X(kAdd, out = a + B)                                                                \
  X(kSub, out = a - B)                                                                \
  X(kMul, out = a * B)                                                                \
  X(kMulAdd, out = v[in->c] + a * B)                                                  \
  X(kDiv, out = a / B)                                                                \
  X(kPow, out = std::pow(a, B))                                                       \
  X(kAbs, out = std::abs(a))                                                          \
  X(kSqrt, out = std::sqrt(a))                                                        \
  X(kExp, out = std::exp(a))                                                          \
  X(kLn, out = std::log(a))                                                           \
  X(kLog10, out = std::log10(a))                                                      \
  X(kFloor, out = std::floor(a))                                                      \
  X(kCeil, out = std::ceil(a))                                                        \
  X(kSin, out = std::sin(a))                                                          \
  X(kCos, out = std::cos(a))                                                          \
  X(kTan, out = std::tan(a))                                                          \
  X(kAsin, out = std::asin(a))                                                        \
  X(kAcos, out = std::acos(a))                                                        \
  X(kAtan, out = std::atan(a))                                                        \
  X(kAtan2, out = std::atan2(a, B))                                                   \
  X(kMin, out = std::min(a, B))                                                       \
  X(kMax, out = std::max(a, B))                                                       \
  X(kQuotient, out = std::trunc(a / B))                                               \
  X(kRem, out = std::fmod(a, B))                                                      \
  X(kLt, out = a < B ? 1.0 : 0.0)                                                     \
  X(kGt, out = a > B ? 1.0 : 0.0)                                                     \
  X(kLeq, out = a <= B ? 1.0 : 0.0)                                                   \
  X(kGeq, out = a >= B ? 1.0 : 0.0)                                                   \
  X(kEq, out = a == B ? 1.0 : 0.0)                                                    \
  X(kNeq, out = a != B ? 1.0 : 0.0)                                                   \
  X(kAnd, out = truth(a) && truth(B) ? 1.0 : 0.0)                                     \
  X(kOr, out = truth(a) || truth(B) ? 1.0 : 0.0)                                      \
  X(kNot, out = truth(a) ? 0.0 : 1.0)                                                 \
  X(kXor, out = truth(a) != truth(B) ? 1.0 : 0.0)

#define FVSS_DAVEML_ENUM(name, body) name,
enum class Model::Code : std::uint8_t { FVSS_DAVEML_CODES(FVSS_DAVEML_ENUM) };
#undef FVSS_DAVEML_ENUM

inline bool truth(double v) { return v != 0.0; }

// Whether an instruction's `a` is an index (of an axis or a look-up) rather than a slot.
inline bool indexes(Model::Code c) {
  return c == Model::Code::kAxis || c == Model::Code::kTable1 || c == Model::Code::kTable2 || c == Model::Code::kLookup;
}

}  // namespace fvss::fdm::daveml
