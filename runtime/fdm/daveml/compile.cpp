// DAVE-ML compilation: a model's source (source.h) checked and turned into the plan that
// model.cpp evaluates. Variables are sorted by their dependencies; each calculation becomes
// three-address instructions writing its variable's slot, each function a table look-up.
#include <algorithm>
#include <cmath>
#include <limits>
#include <unordered_map>

#include "runtime/fdm/daveml/instructions.h"
#include "runtime/fdm/daveml/model.h"
#include "runtime/fdm/daveml/spline.h"

namespace fvss::fdm::daveml {

const char* op_name(Op op) {
  switch (op) {
    case Op::kPlus: return "plus";
    case Op::kMinus: return "minus";
    case Op::kTimes: return "times";
    case Op::kDivide: return "divide";
    case Op::kPower: return "power";
    case Op::kAbs: return "abs";
    case Op::kSqrt: return "root";
    case Op::kExp: return "exp";
    case Op::kLn: return "ln";
    case Op::kLog: return "log";
    case Op::kFloor: return "floor";
    case Op::kCeiling: return "ceiling";
    case Op::kSin: return "sin";
    case Op::kCos: return "cos";
    case Op::kTan: return "tan";
    case Op::kArcsin: return "arcsin";
    case Op::kArccos: return "arccos";
    case Op::kArctan: return "arctan";
    case Op::kAtan2: return "atan2";
    case Op::kMin: return "min";
    case Op::kMax: return "max";
    case Op::kQuotient: return "quotient";
    case Op::kRem: return "rem";
    case Op::kLt: return "lt";
    case Op::kGt: return "gt";
    case Op::kLeq: return "leq";
    case Op::kGeq: return "geq";
    case Op::kEq: return "eq";
    case Op::kNeq: return "neq";
    case Op::kAnd: return "and";
    case Op::kOr: return "or";
    case Op::kNot: return "not";
    case Op::kXor: return "xor";
  }
  return "?";
}
namespace {

using Code = Model::Code;
constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// How many operands an operator takes: exact (min == max) or at least min (max < 0: any).
struct Arity {
  int min, max;
};
Arity arity_of(Op op) {
  switch (op) {
    case Op::kPlus: case Op::kTimes: case Op::kMin: case Op::kMax: case Op::kAnd: case Op::kOr: case Op::kXor:
      return {1, -1};
    case Op::kMinus: return {1, 2};
    case Op::kDivide: case Op::kPower: case Op::kAtan2: case Op::kQuotient: case Op::kRem:
    case Op::kLt: case Op::kGt: case Op::kLeq: case Op::kGeq: case Op::kEq: case Op::kNeq:
      return {2, 2};
    default: return {1, 1};
  }
}

// The instruction that folds two operands (n-ary operators chain it), or applies to one.
Code code_of(Op op) {
  switch (op) {
    case Op::kPlus: return Code::kAdd;
    case Op::kMinus: return Code::kSub;
    case Op::kTimes: return Code::kMul;
    case Op::kDivide: return Code::kDiv;
    case Op::kPower: return Code::kPow;
    case Op::kAbs: return Code::kAbs;
    case Op::kSqrt: return Code::kSqrt;
    case Op::kExp: return Code::kExp;
    case Op::kLn: return Code::kLn;
    case Op::kLog: return Code::kLog10;
    case Op::kFloor: return Code::kFloor;
    case Op::kCeiling: return Code::kCeil;
    case Op::kSin: return Code::kSin;
    case Op::kCos: return Code::kCos;
    case Op::kTan: return Code::kTan;
    case Op::kArcsin: return Code::kAsin;
    case Op::kArccos: return Code::kAcos;
    case Op::kArctan: return Code::kAtan;
    case Op::kAtan2: return Code::kAtan2;
    case Op::kMin: return Code::kMin;
    case Op::kMax: return Code::kMax;
    case Op::kQuotient: return Code::kQuotient;
    case Op::kRem: return Code::kRem;
    case Op::kLt: return Code::kLt;
    case Op::kGt: return Code::kGt;
    case Op::kLeq: return Code::kLeq;
    case Op::kGeq: return Code::kGeq;
    case Op::kEq: return Code::kEq;
    case Op::kNeq: return Code::kNeq;
    case Op::kAnd: return Code::kAnd;
    case Op::kOr: return Code::kOr;
    case Op::kNot: return Code::kNot;
    case Op::kXor: return Code::kXor;
  }
  return Code::kAdd;
}

std::string at(const ModelSource& s, int line) { return s.file + ":" + std::to_string(line) + ": "; }

// What defines a computed variable, for the dependency sort.
struct Node {
  const Expr* calculation = nullptr;
  int function = -1;
  std::vector<int> depends;
};

class Compiler {
 public:
  explicit Compiler(const ModelSource& s) : s_(s) {}

  Status run() {
    if (auto st = variables(); !st) return st;
    if (auto st = tables(); !st) return st;
    if (auto st = functions(); !st) return st;
    if (auto st = calculations(); !st) return st;
    if (auto st = sort(); !st) return st;
    if (auto st = connected(); !st) return st;
    fuse_multiply_adds();
    pack_constants();
    return Ok{};
  }

  std::vector<Model::Instruction> code;
  std::vector<double> constants;
  std::vector<Model::Lookup> lookups;
  std::vector<Model::Axis> axes;
  std::vector<Model::AxisUse> axis_uses;
  std::vector<Scattered2D> scattered;
  std::vector<Model::ScatteredUse> scattered_nd;
  std::vector<double> breakpoint_values, table_values;
  std::vector<double> splines;  // spline axes' matrices
  int max_depth = 0;

 private:
  Status variables() {
    for (const VariableDef& v : s_.variables) {
      if (v.id.empty()) return Error{at(s_, v.line) + "variableDef without a varID"};
      if (!slot_.emplace(v.id, static_cast<int>(vars_.size())).second)
        return Error{at(s_, v.line) + "variable '" + v.id + "' is defined twice"};
      Variable out{v.id, v.name, v.units, v.is_input, v.is_output, false, v.initial.value_or(v.is_input ? kNaN : 0.0),
                   v.min.value_or(-kInf), v.max.value_or(kInf), v.line};
      if (out.min > out.max) return Error{at(s_, v.line) + "variable '" + v.id + "' has minValue above maxValue"};
      vars_.push_back(out);
    }
    nodes_.resize(vars_.size());
    return Ok{};
  }

  Status tables() {
    for (const BreakpointDef& b : s_.breakpoints) {
      if (b.values.empty()) return Error{at(s_, b.line) + "breakpoint set '" + b.id + "' has no values"};
      for (std::size_t i = 1; i < b.values.size(); ++i)
        if (!(b.values[i] > b.values[i - 1]))
          return Error{at(s_, b.line) + "breakpoints of '" + b.id + "' must be strictly increasing"};
      if (!breakpoint_.emplace(b.id, &b).second)
        return Error{at(s_, b.line) + "breakpoint set '" + b.id + "' is defined twice"};
    }
    for (const GriddedTable& t : s_.gridded)
      if (!gridded_.emplace(t.id, &t).second) return Error{at(s_, t.line) + "table '" + t.id + "' is defined twice"};
    for (const UngriddedTable& t : s_.ungridded)
      if (!ungridded_.emplace(t.id, &t).second) return Error{at(s_, t.line) + "table '" + t.id + "' is defined twice"};
    return Ok{};
  }

  Status define(int slot, int line) {
    if (vars_[slot].computed)
      return Error{at(s_, line) + "variable '" + vars_[slot].id + "' is computed twice (two calculations or functions)"};
    if (vars_[slot].is_input)
      return Error{at(s_, line) + "variable '" + vars_[slot].id + "' is an input and cannot also be computed"};
    vars_[slot].computed = true;
    return Ok{};
  }

  Result<int> slot_of(const std::string& id, int line, const char* what) {
    const auto it = slot_.find(id);
    if (it == slot_.end()) return Error{at(s_, line) + what + " '" + id + "' is not a defined variable"};
    return it->second;
  }

  Status functions() {
    for (std::size_t f = 0; f < s_.functions.size(); ++f) {
      const FunctionDef& fn = s_.functions[f];
      auto out = slot_of(fn.output, fn.line, ("function '" + fn.name + "': dependent variable").c_str());
      if (!out) return out.take_error();
      if (auto st = define(*out, fn.line); !st) return st;
      Node& node = nodes_[*out];
      node.function = static_cast<int>(f);
      for (const IndependentVar& in : fn.inputs) {
        auto slot = slot_of(in.variable, in.line, ("function '" + fn.name + "': independent variable").c_str());
        if (!slot) return slot.take_error();
        node.depends.push_back(*slot);
      }
      if (fn.inputs.empty()) return Error{at(s_, fn.line) + "function '" + fn.name + "' has no independent variable"};
      if (static_cast<int>(fn.inputs.size()) > kMaxAxes)
        return Error{at(s_, fn.line) + "function '" + fn.name + "' has more than 8 independent variables"};
      if (auto st = lookup(fn, *out); !st) return st;
    }
    return Ok{};
  }

  Status add_axis(const IndependentVar& in, const std::vector<double>& bp, int stride) {
    Model::Axis a;
    a.input = slot_[in.variable];
    a.min = in.min.value_or(-kInf);
    a.max = in.max.value_or(kInf);
    if (a.min > a.max) return Error{at(s_, in.line) + "min is above max for '" + in.variable + "'"};
    a.below = in.extrapolate == Extrapolate::kMin || in.extrapolate == Extrapolate::kBoth;
    a.above = in.extrapolate == Extrapolate::kMax || in.extrapolate == Extrapolate::kBoth;
    a.interpolation = in.interpolation;
    a.count = static_cast<int>(bp.size());
    for (std::size_t k = 0; k < axes.size(); ++k) {
      const Model::Axis& b = axes[k];
      if (b.input == a.input && b.min == a.min && b.max == a.max && b.below == a.below && b.above == a.above &&
          b.interpolation == a.interpolation && b.count == a.count &&
          std::equal(bp.begin(), bp.end(), breakpoint_values.begin() + b.first)) {
        axis_uses.push_back({static_cast<int>(k), stride});
        return Ok{};
      }
    }
    a.first = static_cast<int>(breakpoint_values.size());
    breakpoint_values.insert(breakpoint_values.end(), bp.begin(), bp.end());
    if (is_spline(a.interpolation)) {
      a.spline = static_cast<int>(splines.size());
      const std::vector<double> matrix = spline_matrix(a.interpolation, bp.data(), a.count);
      splines.insert(splines.end(), matrix.begin(), matrix.end());
    }
    axis_uses.push_back({static_cast<int>(axes.size()), stride});
    axes.push_back(a);
    return Ok{};
  }

  // A scattered table's variable: interpolated linearly, never extrapolated (scattered.h).
  Status linear_within(const IndependentVar& in) const {
    if (in.extrapolate == Extrapolate::kNeither && in.interpolation == Interpolation::kLinear) return Ok{};
    return Error{at(s_, in.line) + "an ungridded table interpolates linearly and never extrapolates: extrapolate and "
                                   "interpolate cannot be set on '" + in.variable + "'"};
  }

  Status scattered_lookup(const FunctionDef& fn, const UngriddedTable& t, Model::Lookup& l, const std::string& where) {
    std::vector<std::array<double, 3>> points;
    for (const auto& p : t.points) {
      if (p.size() != 3) return Error{where + "each point of ungridded table '" + t.id + "' needs 3 values"};
      points.push_back({p[0], p[1], p[2]});
    }
    auto table = Scattered2D::build(points);
    if (!table) return Error{where + "ungridded table '" + t.id + "': " + table.error()};
    l.scattered = static_cast<int>(scattered.size());
    scattered.push_back(std::move(*table));
    for (int k = 0; k < 2; ++k) {
      const IndependentVar& in = fn.inputs[k];
      l.inputs[k] = slot_[in.variable];
      l.min[k] = in.min.value_or(-kInf);
      l.max[k] = in.max.value_or(kInf);
      if (Status st = linear_within(in); !st) return st;
    }
    lookups.push_back(l);
    return Ok{};
  }

  // Scattered points of three or more variables: linear over their Delaunay triangulation
  // (scattered_nd.h), limited and never extrapolated as two variables are.
  Status scattered_nd_lookup(const FunctionDef& fn, const UngriddedTable& t, Model::Lookup& l, const std::string& where) {
    const int d = static_cast<int>(fn.inputs.size());
    if (d > kMaxAxes) return Error{where + "ungridded table '" + t.id + "' has more than " + std::to_string(kMaxAxes) + " variables"};
    auto table = ScatteredND::build(d, t.points);
    if (!table) return Error{where + "ungridded table '" + t.id + "': " + table.error()};
    Model::ScatteredUse use{std::move(*table), {}, {}, {}};
    for (const IndependentVar& in : fn.inputs) {
      use.inputs.push_back(slot_[in.variable]);
      use.min.push_back(in.min.value_or(-kInf));
      use.max.push_back(in.max.value_or(kInf));
      if (Status st = linear_within(in); !st) return st;
    }
    l.scattered_nd = static_cast<int>(scattered_nd.size());
    scattered_nd.push_back(std::move(use));
    lookups.push_back(l);
    return Ok{};
  }

  // An ungridded table of three or more variables whose points lie on a rectilinear grid (every
  // combination of each variable's distinct values present once, as tables written point by
  // point usually are) is that gridded table, and is interpolated as one (its own axes'
  // interpolation and extrapolation rules apply); other point sets are scattered.
  Status grid_lookup(const FunctionDef& fn, const UngriddedTable& t, Model::Lookup& l, const std::string& where) {
    const std::size_t d = fn.inputs.size();
    std::vector<std::vector<double>> values_of(d);
    for (const auto& p : t.points) {
      if (p.size() != d + 1)
        return Error{where + "each point of ungridded table '" + t.id + "' needs " + std::to_string(d + 1) + " values"};
      for (std::size_t k = 0; k < d; ++k) values_of[k].push_back(p[k]);
    }
    std::size_t size = 1;
    for (auto& v : values_of) {
      std::sort(v.begin(), v.end());
      v.erase(std::unique(v.begin(), v.end()), v.end());
      size *= v.size();
    }
    if (t.points.empty()) return Error{where + "ungridded table '" + t.id + "' has no points"};
    if (size != t.points.size()) return scattered_nd_lookup(fn, t, l, where);
    std::vector<const std::vector<double>*> axes_of;
    for (const auto& v : values_of) axes_of.push_back(&v);
    const std::vector<int> strides = row_major_strides(axes_of);
    std::vector<double> grid(size, 0.0);
    std::vector<char> filled(size, 0);
    for (const auto& p : t.points) {
      std::size_t index = 0;
      for (std::size_t k = 0; k < d; ++k)
        index += static_cast<std::size_t>(std::lower_bound(values_of[k].begin(), values_of[k].end(), p[k]) -
                                          values_of[k].begin()) * strides[k];
      if (filled[index]) return Error{where + "ungridded table '" + t.id + "' has two points at the same place"};
      filled[index] = 1;
      grid[index] = p[d];
    }
    return grid_table(fn, axes_of, grid, l);
  }

  // The strides of a row-major table over these breakpoint sets (the last varies fastest).
  static std::vector<int> row_major_strides(const std::vector<const std::vector<double>*>& breakpoints) {
    std::vector<int> strides(breakpoints.size());
    int stride = 1;
    for (int k = static_cast<int>(breakpoints.size()) - 1; k >= 0; --k) {
      strides[k] = stride;
      stride *= static_cast<int>(breakpoints[k]->size());
    }
    return strides;
  }

  // A look-up of a gridded table: one axis per independent variable over its breakpoint set,
  // `values` in row-major order.
  Status grid_table(const FunctionDef& fn, const std::vector<const std::vector<double>*>& breakpoints,
                    const std::vector<double>& values, Model::Lookup& l) {
    const std::vector<int> strides = row_major_strides(breakpoints);
    for (std::size_t k = 0; k < breakpoints.size(); ++k) {
      if (auto st = add_axis(fn.inputs[k], *breakpoints[k], strides[k]); !st) return st;
      l.spline = l.spline || is_spline(fn.inputs[k].interpolation);
    }
    table_values.insert(table_values.end(), values.begin(), values.end());
    lookups.push_back(l);
    return Ok{};
  }

  Status lookup(const FunctionDef& fn, int output) {
    Model::Lookup l;
    l.output = output;
    l.first_axis = static_cast<int>(axis_uses.size());
    l.axes = static_cast<int>(fn.inputs.size());
    l.first_value = static_cast<int>(table_values.size());
    const std::string where = at(s_, fn.line) + "function '" + fn.name + "': ";
    if (fn.ungridded) {
      const auto it = ungridded_.find(fn.table);
      if (it == ungridded_.end()) return Error{where + "ungridded table '" + fn.table + "' is not defined"};
      if (fn.inputs.size() == 2) return scattered_lookup(fn, *it->second, l, where);
      if (fn.inputs.size() > 2) return grid_lookup(fn, *it->second, l, where);
      std::vector<std::vector<double>> points = it->second->points;
      for (const auto& p : points)
        if (p.size() != 2) return Error{where + "each point of ungridded table '" + fn.table + "' needs 2 values"};
      std::sort(points.begin(), points.end());
      std::vector<double> bp, values;
      for (const auto& p : points) {
        if (!bp.empty() && !(p[0] > bp.back()))
          return Error{where + "ungridded table '" + fn.table + "' has two points at " + std::to_string(p[0])};
        bp.push_back(p[0]);
        values.push_back(p[1]);
      }
      if (bp.empty()) return Error{where + "ungridded table '" + fn.table + "' has no points"};
      return grid_table(fn, {&bp}, values, l);
    }
    const auto it = gridded_.find(fn.table);
    if (it == gridded_.end()) return Error{where + "table '" + fn.table + "' is not defined"};
    const GriddedTable& t = *it->second;
    if (t.breakpoints.size() != fn.inputs.size())
      return Error{where + "table '" + t.id + "' has " + std::to_string(t.breakpoints.size()) +
                   " breakpoint sets for " + std::to_string(fn.inputs.size()) + " independent variables"};
    std::vector<const std::vector<double>*> breakpoints;
    std::size_t size = 1;
    for (const std::string& id : t.breakpoints) {
      const auto b = breakpoint_.find(id);
      if (b == breakpoint_.end()) return Error{at(s_, t.line) + "breakpoint set '" + id + "' is not defined"};
      breakpoints.push_back(&b->second->values);
      size *= b->second->values.size();
    }
    if (t.values.size() != size)
      return Error{at(s_, t.line) + "table '" + t.id + "' has " + std::to_string(t.values.size()) +
                   " values; its breakpoints make " + std::to_string(size)};
    return grid_table(fn, breakpoints, t.values, l);
  }

  Status references(const Expr& e, std::vector<int>& out) {
    if (e.kind == Expr::Kind::kVariable) {
      auto slot = slot_of(e.variable, e.line, "<ci>");
      if (!slot) return slot.take_error();
      out.push_back(*slot);
    }
    if (e.kind == Expr::Kind::kApply) {
      const Arity a = arity_of(e.op);
      const int n = static_cast<int>(e.args.size());
      if (n < a.min || (a.max >= 0 && n > a.max))
        return Error{at(s_, e.line) + "<" + op_name(e.op) + "> takes " +
                     (a.min == a.max ? std::to_string(a.min) : a.max < 0 ? "at least " + std::to_string(a.min) : "1 or 2") +
                     " operands, not " + std::to_string(n)};
    }
    if (e.kind == Expr::Kind::kPiecewise && e.args.size() < (e.has_otherwise ? 1u : 2u))
      return Error{at(s_, e.line) + "<piecewise> without a piece"};
    for (const Expr& a : e.args)
      if (auto st = references(a, out); !st) return st;
    return Ok{};
  }

  Status calculations() {
    for (const VariableDef& v : s_.variables) {
      if (!v.calculation) continue;
      const int slot = slot_[v.id];
      if (auto st = define(slot, v.line); !st) return st;
      nodes_[slot].calculation = &*v.calculation;
      if (auto st = references(*v.calculation, nodes_[slot].depends); !st) return st;
    }
    return Ok{};
  }

  // Slots: variables [0, n), temporaries [n, n + kMaxTemporaries), then constants, while the
  // code is emitted; pack_constants() then moves the constants down behind the temporaries used.
  // A node at depth d writes temporary d; its operands use deeper ones, so nothing live is
  // overwritten.
  int temporary(int depth) {
    max_depth = std::max(max_depth, depth + 1);
    return static_cast<int>(vars_.size()) + std::min(depth, kMaxTemporaries - 1);
  }
  int constant(double value) {
    for (std::size_t i = 0; i < constants.size(); ++i)
      if (constants[i] == value && std::signbit(constants[i]) == std::signbit(value))
        return static_cast<int>(vars_.size()) + kMaxTemporaries + static_cast<int>(i);
    constants.push_back(value);
    return static_cast<int>(vars_.size()) + kMaxTemporaries + static_cast<int>(constants.size() - 1);
  }
  void emit(Code c, int dst, int a = 0, int b = 0) { code.push_back({c, dst, a, b}); }

  // The slot holding e's value: a variable's or constant's own, or a temporary at `depth`.
  int value_of(const Expr& e, int depth) {
    if (e.kind == Expr::Kind::kNumber) return constant(e.number);
    if (e.kind == Expr::Kind::kVariable) return slot_[e.variable];
    const int dst = temporary(depth);
    compute_into(e, dst, depth);
    return dst;
  }

  // Writes e's value into `dst` (a temporary at `depth`, or the variable a calculation defines).
  void compute_into(const Expr& e, int dst, int depth) {
    switch (e.kind) {
      case Expr::Kind::kNumber:
      case Expr::Kind::kVariable: emit(Code::kCopy, dst, value_of(e, depth + 1)); return;
      case Expr::Kind::kPiecewise: {
        const std::size_t pieces = (e.args.size() - (e.has_otherwise ? 1 : 0)) / 2;
        if (e.has_otherwise) compute_into(e.args.back(), dst, depth + 1);
        else emit(Code::kCopy, dst, constant(0.0));  // no piece true and no otherwise: 0
        for (std::size_t p = pieces; p-- > 0;) {
          const int value = value_of(e.args[2 * p], depth + 1);
          const int condition = value_of(e.args[2 * p + 1], depth + 2);
          emit(Code::kSelect, dst, value, condition);
        }
        return;
      }
      case Expr::Kind::kApply: break;
    }
    const Code c = code_of(e.op);
    if (e.args.size() == 1) {
      const int a = value_of(e.args[0], depth + 1);
      if (e.op == Op::kMinus) emit(Code::kNeg, dst, a);
      else if (arity_of(e.op).max == 1) emit(c, dst, a);
      else if (e.op == Op::kAnd || e.op == Op::kOr || e.op == Op::kXor) emit(Code::kNeq, dst, a, constant(0.0));
      else emit(Code::kCopy, dst, a);  // a one-operand plus, times, min or max is its operand
      return;
    }
    const int first = value_of(e.args[0], depth + 1);
    // x^2, as the F-16's beta^2, is a product: pow costs ten times more.
    if (e.op == Op::kPower && e.args[1].kind == Expr::Kind::kNumber && e.args[1].number == 2) {
      emit(Code::kMul, dst, first, first);
      return;
    }
    const int second = value_of(e.args[1], depth + 2);
    emit(c, dst, first, second);
    for (std::size_t i = 2; i < e.args.size(); ++i) emit(c, dst, dst, value_of(e.args[i], depth + 1));
  }

  // A product into a temporary that the next instruction adds to something else becomes one
  // multiply-add (rounded as the two were: a product, then a sum). The tree's code reads each
  // temporary once, by the instruction that consumes it, so the product's slot is dead after
  // it. The F-16's plans, sums of coefficient x deflection or rate terms, go from 207 to 178
  // instructions, each one fewer a store and reload of a slot in the dependency chain.
  void fuse_multiply_adds() {
    const int temporaries_from = static_cast<int>(vars_.size()), temporaries_end = temporaries_from + kMaxTemporaries;
    std::vector<Model::Instruction> fused;
    fused.reserve(code.size());
    for (std::size_t i = 0; i < code.size(); ++i) {
      const Model::Instruction& m = code[i];
      if (m.code == Code::kMul && i + 1 < code.size() && code[i + 1].code == Code::kAdd && m.dst >= temporaries_from &&
          m.dst < temporaries_end) {
        const Model::Instruction& add = code[i + 1];
        if ((add.a == m.dst) != (add.b == m.dst)) {
          fused.push_back({Code::kMulAdd, add.dst, m.a, m.b, add.a == m.dst ? add.b : add.a});
          ++i;
          continue;
        }
      }
      fused.push_back(m);
    }
    code = std::move(fused);
  }

  // The constants sit right after the `max_depth` temporaries the code uses, not after all
  // kMaxTemporaries: a plan's slots then fit in a few cache lines.
  void pack_constants() {
    const int from = static_cast<int>(vars_.size()) + kMaxTemporaries;
    const int shift = kMaxTemporaries - max_depth;
    for (Model::Instruction& in : code) {
      if (indexes(in.code)) continue;  // its `a` is an axis or a look-up, not a slot
      for (int* slot : {&in.dst, &in.a, &in.b, &in.c})
        if (*slot >= from) *slot -= shift;
    }
  }

  // A function's look-up (one per function, in the functions' order), preceded by the interval
  // search of each axis it is the first to use: its input is final here, since the function
  // depends on it. One or two linear axes, the F-16's every table, get their own instruction.
  void emit_lookup(int dst, int index) {
    const Model::Lookup& l = lookups[static_cast<std::size_t>(index)];
    const bool gridded = l.scattered < 0 && l.scattered_nd < 0;
    bool all_linear = gridded && !l.spline;
    for (int k = 0; gridded && k < l.axes; ++k) {
      const int axis = axis_uses[static_cast<std::size_t>(l.first_axis + k)].axis;
      if (!axis_found_[static_cast<std::size_t>(axis)]) emit(Code::kAxis, 0, axis);
      axis_found_[static_cast<std::size_t>(axis)] = 1;
      all_linear = all_linear && axes[static_cast<std::size_t>(axis)].count > 1;
    }
    const Code c = !all_linear ? Code::kLookup : l.axes == 1 ? Code::kTable1 : l.axes == 2 ? Code::kTable2 : Code::kLookup;
    emit(c, dst, index);
  }

  bool limited(int slot) const { return vars_[slot].min > -kInf || vars_[slot].max < kInf; }

  Status sort() {
    axis_found_.assign(axes.size(), 0);
    // Inputs and constants with limits are limited before anything reads them.
    for (int v = 0; v < static_cast<int>(vars_.size()); ++v)
      if (!vars_[v].computed && limited(v)) emit(Code::kLimit, v);  // NOLINT
    std::vector<int> state(vars_.size(), 0);  // 0 new, 1 on the path, 2 done
    for (int root = 0; root < static_cast<int>(vars_.size()); ++root) {
      if (state[root] != 0) continue;
      // Iterative depth-first search: a deep chain of calculations must not overflow the stack.
      std::vector<std::pair<int, std::size_t>> path{{root, 0}};
      state[root] = 1;
      while (!path.empty()) {
        auto& [v, next] = path.back();
        if (next < nodes_[v].depends.size()) {
          const int d = nodes_[v].depends[next++];
          if (state[d] == 1)
            return Error{at(s_, vars_[d].line) + "variable '" + vars_[d].id + "' depends on itself (a cycle through '" +
                         vars_[v].id + "')"};
          if (state[d] == 0) {
            state[d] = 1;
            path.push_back({d, 0});
          }
          continue;
        }
        state[v] = 2;
        if (nodes_[v].calculation) {
          compute_into(*nodes_[v].calculation, v, 0);
        } else if (nodes_[v].function >= 0) {
          emit_lookup(v, nodes_[v].function);
        }
        if (vars_[v].computed && limited(v)) emit(Code::kLimit, v);
        path.pop_back();
      }
    }
    if (max_depth >= kMaxTemporaries) return Error{s_.file + ": a calculation nests deeper than 1000 operands"};
    return Ok{};
  }

  // Every output has a value, and every variable a calculation reads has one.
  Status connected() {
    for (const Variable& v : vars_) {
      const VariableDef& def = s_.variables[slot_.at(v.id)];
      if (v.is_output && !v.computed && !v.is_input && !def.initial)
        return Error{at(s_, v.line) + "output '" + (v.name.empty() ? v.id : v.name) +
                     "' is not connected: no calculation or function computes it and it has no initialValue"};
    }
    for (std::size_t i = 0; i < nodes_.size(); ++i)
      for (int d : nodes_[i].depends) {
        const Variable& v = vars_[d];
        if (!v.computed && !v.is_input && !s_.variables[d].initial)
          return Error{at(s_, v.line) + "variable '" + v.id + "' is used by '" + vars_[i].id +
                       "' but has no value: no calculation, function or initialValue, and it is not an input"};
      }
    bool any_output = false;
    for (const Variable& v : vars_) any_output |= v.is_output;
    if (!any_output) return Error{s_.file + ": the model declares no output (isOutput)"};
    return Ok{};
  }

 public:
  std::vector<Variable> vars_;

 private:
  const ModelSource& s_;
  std::unordered_map<std::string, int> slot_;
  std::unordered_map<std::string, const BreakpointDef*> breakpoint_;
  std::unordered_map<std::string, const GriddedTable*> gridded_;
  std::unordered_map<std::string, const UngriddedTable*> ungridded_;
  std::vector<Node> nodes_;
  std::vector<char> axis_found_;  // by axis: its kAxis is emitted (sort)
};

}  // namespace

Result<Model> Model::compile(const ModelSource& source) {
  Compiler c(source);
  if (auto st = c.run(); !st) return st.take_error();
  Model m;
  m.file_ = source.file;
  m.variables_ = std::move(c.vars_);
  m.code_ = std::move(c.code);
  m.lookups_ = std::move(c.lookups);
  m.axes_ = std::move(c.axes);
  m.axis_uses_ = std::move(c.axis_uses);
  m.scattered_ = std::move(c.scattered);
  m.scattered_nd_ = std::move(c.scattered_nd);
  m.breakpoints_ = std::move(c.breakpoint_values);
  m.weights_.assign(m.breakpoints_.size(), 0.0);
  m.splines_ = std::move(c.splines);
  m.table_values_ = std::move(c.table_values);
  m.constants_ = std::move(c.constants);
  m.temporaries_ = c.max_depth;
  for (int i = 0; i < m.size(); ++i) {
    if (m.variables_[i].is_input) m.inputs_.push_back(i);
    if (m.variables_[i].is_output) m.outputs_.push_back(i);
  }
  m.reset();
  return m;
}

}  // namespace fvss::fdm::daveml
