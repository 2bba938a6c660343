// DAVE-ML evaluation: the compiled plan (compile.cpp) run over its slots, and the table look-ups.
#include "runtime/fdm/daveml/model.h"

#include <algorithm>
#include <cmath>

#include "runtime/fdm/daveml/instructions.h"
#include "runtime/fdm/daveml/spline.h"

namespace fvss::fdm::daveml {

std::optional<int> Model::find(std::string_view name_or_id) const {
  for (int i = 0; i < size(); ++i)
    if (variables_[i].name == name_or_id) return i;
  for (int i = 0; i < size(); ++i)
    if (variables_[i].id == name_or_id) return i;
  return std::nullopt;
}

void Model::reset() {
  values_.assign(variables_.size() + static_cast<std::size_t>(temporaries_), 0.0);
  for (std::size_t i = 0; i < variables_.size(); ++i) values_[i] = variables_[i].initial;
  values_.insert(values_.end(), constants_.begin(), constants_.end());
}

// The interval of an axis's input and the fraction within it (spline axes: every breakpoint's
// weight), found once per evaluation by the axis's kAxis and read by every table on the axis.
void Model::find_interval(Axis& a) {
  a.fraction = 0;
  if (a.count <= 1) {
    a.cursor = 0;
    if (a.spline >= 0) weights_[a.first] = 1;
    return;
  }
  const double* bp = breakpoints_.data() + a.first;
  const double x = std::clamp(values_[a.input], a.min, a.max);
  int i = std::clamp(a.cursor, 0, a.count - 2);  // the last evaluation's interval: usually still right
  while (i > 0 && x < bp[i]) --i;
  while (i < a.count - 2 && x >= bp[i + 1]) ++i;
  a.cursor = i;
  double f = (x - bp[i]) / (bp[i + 1] - bp[i]);
  if (f < 0 && !a.below) f = 0;
  if (f > 1 && !a.above) f = 1;
  switch (a.interpolation) {
    case Interpolation::kLinear: break;
    case Interpolation::kFloor: f = f >= 1 ? 1.0 : 0.0; break;
    case Interpolation::kCeiling: f = f <= 0 ? 0.0 : 1.0; break;
    case Interpolation::kDiscrete: f = f < 0.5 ? 0.0 : 1.0; break;
    case Interpolation::kQuadraticSpline:
    case Interpolation::kCubicSpline: break;
  }
  if (!(f == f)) f = 0;  // a NaN input looks up the first point rather than poisoning the model
  a.fraction = f;
  if (a.spline >= 0) spline_weights(a.interpolation, bp, a.count, splines_.data() + a.spline, i, f, weights_.data() + a.first);
}

// A table of one axis with two or more breakpoints, not a spline.
double Model::linear1(const Lookup& l) const {
  const AxisUse& u = axis_uses_[l.first_axis];
  const Axis& a = axes_[u.axis];
  const double* t = table_values_.data() + l.first_value + a.cursor * u.stride;
  return t[0] + a.fraction * (t[u.stride] - t[0]);
}

// A table of two such axes: bilinear over the cell.
double Model::linear2(const Lookup& l) const {
  const AxisUse& u0 = axis_uses_[l.first_axis];
  const AxisUse& u1 = axis_uses_[l.first_axis + 1];
  const Axis& a0 = axes_[u0.axis];
  const Axis& a1 = axes_[u1.axis];
  const int s0 = u0.stride, s1 = u1.stride;
  const double* t = table_values_.data() + l.first_value + a0.cursor * s0 + a1.cursor * s1;
  const double low = t[0] + a1.fraction * (t[s1] - t[0]);
  const double high = t[s0] + a1.fraction * (t[s0 + s1] - t[s0]);
  return low + a0.fraction * (high - low);
}

// Any other table: scattered points, splines, 3+ axes, or an axis of one breakpoint. Its axes'
// intervals are already found.
double Model::lookup(const Lookup& l) {
  if (l.scattered >= 0)
    return scattered_[l.scattered](std::clamp(values_[l.inputs[0]], l.min[0], l.max[0]),
                                   std::clamp(values_[l.inputs[1]], l.min[1], l.max[1]));
  if (l.scattered_nd >= 0) {
    ScatteredUse& use = scattered_nd_[static_cast<std::size_t>(l.scattered_nd)];
    double x[kMaxAxes];
    for (std::size_t k = 0; k < use.inputs.size(); ++k) x[k] = std::clamp(values_[use.inputs[k]], use.min[k], use.max[k]);
    return use.table(std::span<const double>(x, use.inputs.size()));
  }
  if (l.spline) return weighted_sum(l, 0, l.first_value);
  int base = l.first_value;
  double fraction[kMaxAxes];
  const AxisUse* uses = axis_uses_.data() + l.first_axis;
  for (int k = 0; k < l.axes; ++k) {
    const Axis& a = axes_[uses[k].axis];
    fraction[k] = a.fraction;
    base += a.cursor * uses[k].stride;
  }
  // Multilinear: the weighted sum over the 2^n corners of the cell (an axis of one breakpoint
  // weighs only its one).
  double sum = 0;
  const int corners = 1 << l.axes;
  for (int c = 0; c < corners; ++c) {
    double w = 1;
    int offset = base;
    for (int k = 0; k < l.axes; ++k) {
      const Axis& a = axes_[uses[k].axis];
      if (c & (1 << k)) {
        if (a.count == 1) { w = 0; break; }
        w *= fraction[k];
        offset += uses[k].stride;
      } else {
        w *= 1 - fraction[k];
      }
    }
    if (w != 0) sum += w * table_values_[offset];
  }
  return sum;
}

// The table's value as the sum over every axis's weights from axis k on (the tensor product): a
// spline axis weighs each of its breakpoints, a linear or step axis the two ends of its interval.
double Model::weighted_sum(const Lookup& l, int k, int offset) const {
  if (k == l.axes) return table_values_[offset];
  const AxisUse& use = axis_uses_[l.first_axis + k];
  const Axis& a = axes_[use.axis];
  if (a.spline >= 0) {
    const double* w = weights_.data() + a.first;
    double sum = 0;
    for (int j = 0; j < a.count; ++j)
      if (w[j] != 0) sum += w[j] * weighted_sum(l, k + 1, offset + j * use.stride);
    return sum;
  }
  const double low = weighted_sum(l, k + 1, offset + a.cursor * use.stride);
  if (a.count == 1 || a.fraction == 0) return low;
  return low + a.fraction * (weighted_sum(l, k + 1, offset + (a.cursor + 1) * use.stride) - low);
}

// Threaded dispatch (GCC's and Clang's labels as values): each handler jumps straight to the
// next instruction's, an indirect jump per handler instead of the switch's single shared one,
// which the branch predictor follows better (measured with the parametric aerodynamics' call
// skipped for DAVE-ML vehicles: the flat-Earth F-16 step 2.38 -> 2.25 us).
#if defined(__GNUC__)
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wpedantic"
#if defined(__clang__)
#pragma clang diagnostic ignored "-Wgnu-label-as-value"
#endif
void Model::evaluate() {
  double* v = values_.data();
  const Instruction* in = code_.data();
  const Instruction* const end = in + code_.size();
  if (in == end) return;
#define FVSS_DAVEML_LABEL(name, body) &&label_##name,
  static const void* const kHandlers[] = {FVSS_DAVEML_CODES(FVSS_DAVEML_LABEL)};
#undef FVSS_DAVEML_LABEL
#define B v[in->b]
#define FVSS_DAVEML_HANDLER(name, body)                   \
  label_##name : {                                        \
    [[maybe_unused]] const double a = v[in->a];           \
    [[maybe_unused]] double& out = v[in->dst];            \
    body;                                                 \
    if (++in == end) return;                              \
    goto* kHandlers[static_cast<int>(in->code)];          \
  }
  goto* kHandlers[static_cast<int>(in->code)];
  FVSS_DAVEML_CODES(FVSS_DAVEML_HANDLER)
#undef FVSS_DAVEML_HANDLER
#undef B
}
#pragma GCC diagnostic pop
#else
void Model::evaluate() {
  double* v = values_.data();
  for (const Instruction* in = code_.data(), *end = in + code_.size(); in != end; ++in) {
    [[maybe_unused]] const double a = v[in->a];
    [[maybe_unused]] double& out = v[in->dst];
#define B v[in->b]
#define FVSS_DAVEML_CASE(name, body) case Code::name: body; break;
    switch (in->code) { FVSS_DAVEML_CODES(FVSS_DAVEML_CASE) }
#undef FVSS_DAVEML_CASE
#undef B
  }
}
#endif

}  // namespace fvss::fdm::daveml
