// A DAVE-ML model compiled once (compile.cpp) into a flat evaluation plan (model.cpp): every
// variable, intermediate result and constant is a slot of one array of doubles, and the
// calculations and table look-ups run, in dependency order, as one stream of three-address
// instructions (slot = slot op slot).
// Evaluating it does no XML, string or map look-up and never allocates, so a flight model can
// call it four times a step. Variables that are neither inputs nor computed are constants of the
// plan: set() is for inputs.
//
//   auto model = daveml::Model::compile(source);        // errors name the variable and line
//   const int alpha = *model->find("angleOfAttack");    // S-119 name or varID
//   model->set(alpha, 5.0);                             // in the file's units (deg here)
//   model->evaluate();
//   double cz = model->get(*model->find("aeroBodyForceCoefficient_Z"));
//
// Values are in the file's units; the flight model converts at its boundary (daveml/units.h).
// A model is a value: copies evaluate independently (each flight model owns one).
#pragma once

#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "formats/result.h"
#include "runtime/fdm/daveml/scattered.h"
#include "runtime/fdm/daveml/scattered_nd.h"
#include "runtime/fdm/daveml/source.h"

namespace fvss::fdm::daveml {

struct Variable {
  std::string id, name, units;
  bool is_input = false, is_output = false;
  bool computed = false;  // by a calculation or a function (otherwise an input or a constant)
  double initial = 0;     // the value before any set(); NaN for an input without initialValue
  double min = 0, max = 0;  // minValue/maxValue (+-inf when absent): inputs and results are limited
  int line = 0;
};

class Model {
 public:
  // Checks that every reference resolves, every table's size matches its breakpoints, nothing
  // is defined twice or in a cycle, and every output has a value; the error names the file,
  // line and variable or element at fault.
  static Result<Model> compile(const ModelSource& source);

  const std::string& file() const { return file_; }
  int size() const { return static_cast<int>(variables_.size()); }  // variables; slots beyond are the plan's
  const Variable& variable(int slot) const { return variables_[slot]; }
  // By S-119 name first, then by varID.
  std::optional<int> find(std::string_view name_or_id) const;
  const std::vector<int>& inputs() const { return inputs_; }
  const std::vector<int>& outputs() const { return outputs_; }

  void set(int slot, double value) { values_[slot] = value; }
  double get(int slot) const { return values_[slot]; }
  void evaluate();
  // Every slot back to its initial value.
  void reset();

  // Instructions and table look-ups, for the benchmark's report.
  std::size_t instruction_count() const { return code_.size(); }
  std::size_t lookup_count() const { return lookups_.size(); }

  // Implementation types, public so the compiler (model.cpp) can build them.
  enum class Code : std::uint8_t;
  // values_[dst] = values_[a] op values_[b] (a alone for unary operators; for kAxis `a` is the
  // axis's index, for kTable1, kTable2 and kLookup the look-up's; for kSelect, dst = a when
  // values_[b] is true).
  struct Instruction {
    Code code;
    int dst = 0, a = 0, b = 0;
    int c = 0;  // kMulAdd's addend: values_[dst] = values_[c] + values_[a] * values_[b]
  };
  // One independent variable on one breakpoint set with its rules: shared by every table that
  // looks it up the same way (the F-16's tables mostly share alpha), so its interval and
  // fraction are found once per evaluation, by one kAxis instruction before the first table.
  struct Axis {
    int input = 0;            // slot of the independent variable
    double min = 0, max = 0;  // limits applied first (+-inf when none)
    Interpolation interpolation = Interpolation::kLinear;
    int first = 0, count = 0;  // breakpoints_[first, first + count)
    bool below = false, above = false;  // extrapolation allowed beyond the first / last breakpoint
    int cursor = 0;            // the interval found, kept between evaluations as the start of the search
    double fraction = 0;
    int spline = -1;           // a spline axis: its matrix at splines_[spline]; weights_[first, first + count)
  };
  struct AxisUse {
    int axis = 0;
    int stride = 1;  // in the table's values
  };
  struct Lookup {
    int output = 0;
    int first_value = 0;  // table_values_ offset
    int first_axis = 0, axes = 0;  // axis_uses_[first_axis, first_axis + axes)
    int scattered = -1;      // a 2-D ungridded table: scattered_ index, reading the inputs below
    int scattered_nd = -1;   // a scattered table of 3+ variables: scattered_nd_ index (its own inputs)
    bool spline = false;     // an axis is a spline: the weighted sum over every axis's weights
    std::array<int, 2> inputs{};
    std::array<double, 2> min{}, max{};  // the independent variables' limits
  };

  struct ScatteredUse {
    ScatteredND table;
    std::vector<int> inputs;
    std::vector<double> min, max;  // the independent variables' limits
  };

 private:
  void find_interval(Axis& a);
  double linear1(const Lookup& l) const;
  double linear2(const Lookup& l) const;
  double lookup(const Lookup& l);
  double weighted_sum(const Lookup& l, int axis, int offset) const;

  std::string file_;
  std::vector<Variable> variables_;
  std::vector<double> values_;
  std::vector<int> inputs_, outputs_;
  std::vector<Instruction> code_;
  std::vector<Lookup> lookups_;
  std::vector<Axis> axes_;
  std::vector<Scattered2D> scattered_;
  std::vector<ScatteredUse> scattered_nd_;
  std::vector<AxisUse> axis_uses_;
  std::vector<double> breakpoints_;
  std::vector<double> splines_;  // spline axes' matrices (spline.h)
  std::vector<double> weights_;  // spline axes' weights of this evaluation, beside breakpoints_
  std::vector<double> table_values_;
  std::vector<double> constants_;  // slots [size() + temporaries_, ...)
  int temporaries_ = 0;
};

}  // namespace fvss::fdm::daveml
