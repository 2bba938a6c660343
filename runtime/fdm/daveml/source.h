// A DAVE-ML (ANSI/AIAA S-119) model as its file states it, before compilation: the variables
// with their units and MathML calculations, the breakpoint sets, the tables and the functions
// that look them up, and the file's own check cases. runtime/fdm_io/daveml_file.h fills it from
// the XML; daveml/model.h compiles it into a flat evaluation plan. Nothing here is converted:
// numbers are in the units the file gives, names are the file's. `line` is the source line of
// the element, for errors.
#pragma once

#include <optional>
#include <string>
#include <vector>

namespace fvss::fdm::daveml {

// MathML-2 content operators the compiler knows. The reader maps element names to these and
// refuses every other element with its name and line.
enum class Op {
  kPlus, kMinus, kTimes, kDivide, kPower, kAbs, kSqrt, kExp, kLn, kLog, kFloor, kCeiling,
  kSin, kCos, kTan, kArcsin, kArccos, kArctan, kAtan2, kMin, kMax, kQuotient, kRem,
  kLt, kGt, kLeq, kGeq, kEq, kNeq, kAnd, kOr, kNot, kXor,
};
const char* op_name(Op op);

// One node of a calculation. A piecewise holds its pieces as (value, condition) pairs in
// `args` (value at even indices) and, when present, the otherwise value last.
struct Expr {
  enum class Kind { kNumber, kVariable, kApply, kPiecewise };
  Kind kind = Kind::kNumber;
  Op op = Op::kPlus;
  double number = 0;
  std::string variable;  // a varID
  std::vector<Expr> args;
  bool has_otherwise = false;
  int line = 0;
};

struct VariableDef {
  std::string id;     // varID, how the file's own calculations refer to it
  std::string name;   // the S-119 standard name when isStdAIAA, how models connect
  std::string units;  // as written ("ft_s", "deg", "nd", ...); see daveml/units.h
  std::optional<double> initial;
  std::optional<double> min, max;  // minValue/maxValue: the value is limited to these
  std::optional<Expr> calculation;
  bool is_input = false, is_output = false;
  int line = 0;
};

struct BreakpointDef {
  std::string id;
  std::vector<double> values;  // strictly increasing (checked by the compiler)
  int line = 0;
};

// Values in row-major order: the last breakpoint set changes fastest (DAVE-ML 2.0, 4.5.6).
struct GriddedTable {
  std::string id;  // gtID; generated for an inline table without one
  std::vector<std::string> breakpoints;
  std::vector<double> values;
  int line = 0;
};

// Scattered points: each row holds one value per independent variable, then the dependent one
// (two independent variables: daveml/scattered.h; three or more off a grid: scattered_nd.h).
struct UngriddedTable {
  std::string id;
  std::vector<std::vector<double>> points;
  int line = 0;
};

// DAVE-ML's extrapolate attribute: which ends may extend the end intervals' slopes. Beyond an end
// that may not, the value is the end value. The default is "neither".
enum class Extrapolate { kNeither, kMin, kMax, kBoth };
// DAVE-ML's interpolate attribute: linear, a step (floor: the breakpoint below, ceiling:
// above, discrete: the nearest), or a spline (spline.h says which).
enum class Interpolation { kLinear, kFloor, kCeiling, kDiscrete, kQuadraticSpline, kCubicSpline };

struct IndependentVar {
  std::string variable;  // varID
  std::optional<double> min, max;  // the input is limited to these first
  Extrapolate extrapolate = Extrapolate::kNeither;
  Interpolation interpolation = Interpolation::kLinear;
  int line = 0;
};

struct FunctionDef {
  std::string name;
  std::vector<IndependentVar> inputs;
  std::string output;  // varID
  std::string table;   // the id of a gridded or ungridded table
  bool ungridded = false;
  int line = 0;
};

// A static check case of the file (checkData/staticShot): inputs and expected outputs by
// standard name, in the file's units, with the tolerance the file gives (0: none given).
struct CheckSignal {
  std::string name;
  double value = 0;
  double tolerance = 0;
};
struct CheckCase {
  std::string name;
  std::vector<CheckSignal> inputs, outputs;
  int line = 0;
};

struct ModelSource {
  std::string file;  // for messages
  std::string title; // fileHeader name
  std::vector<VariableDef> variables;
  std::vector<BreakpointDef> breakpoints;
  std::vector<GriddedTable> gridded;
  std::vector<UngriddedTable> ungridded;
  std::vector<FunctionDef> functions;
  std::vector<CheckCase> checks;
};

}  // namespace fvss::fdm::daveml
