// The DAVE-ML reader and compiler: each MathML operator, table interpolation against values
// worked by hand, the extrapolation and interpolation rules, units, bad files refused with the
// element and line named; and the shipped F-16 models against their authors' own check cases
// (checkData/staticShot in F16_aero.dml and F16_prop.dml, written by NASA from Morelli's and
// Stevens & Lewis' code, so outside anything of ours).
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <numbers>
#include <random>
#include <string>
#include <vector>

#include "runtime/fdm/daveml/model.h"
#include "runtime/fdm/daveml/scattered.h"
#include "runtime/fdm/daveml/scattered_nd.h"
#include "runtime/fdm/daveml/units.h"
#include "runtime/fdm_io/daveml_file.h"
#include "tests/support/shared_data.h"

using namespace fvss::fdm::daveml;
using fvss::fdm_io::parse_daveml;

namespace {

constexpr const char* kHead = R"(<?xml version="1.0"?>
<!DOCTYPE DAVEfunc PUBLIC "-//AIAA//DTD for Flight Dynamic Models - Functions 2.0//EN"
  "http://www.daveml.org/DTDs/2p0/DAVEfunc.dtd">
<DAVEfunc xmlns="http://daveml.org/2010/DAVEML">
<fileHeader name="test"><author name="t"/><creationDate date="2026-12-21"/></fileHeader>
)";

std::string model_text(const std::string& body) { return std::string(kHead) + body + "</DAVEfunc>\n"; }

fvss::Result<Model> compile_text(const std::string& body) {
  auto source = parse_daveml(model_text(body), "test.dml");
  if (!source) return source.take_error();
  return Model::compile(*source);
}

// A model with inputs a, b and one output y = the MathML given.
std::string calculation(const std::string& math) {
  return R"(<variableDef name="a" varID="a" units="nd"><isInput/></variableDef>
<variableDef name="b" varID="b" units="nd"><isInput/></variableDef>
<variableDef name="y" varID="y" units="nd"><calculation><math xmlns="http://www.w3.org/1998/Math/MathML">)" +
         math + "</math></calculation><isOutput/></variableDef>\n";
}

double eval(const std::string& math, double a, double b) {
  auto m = compile_text(calculation(math));
  EXPECT_TRUE(m.ok()) << (m.ok() ? "" : m.error());
  if (!m) return std::nan("");
  m->set(*m->find("a"), a);
  m->set(*m->find("b"), b);
  m->evaluate();
  return m->get(*m->find("y"));
}

std::string apply(const std::string& op, const std::string& args = "<ci>a</ci><ci>b</ci>") {
  return "<apply><" + op + "/>" + args + "</apply>";
}

}  // namespace

TEST(DaveMl, EachMathMlOperatorComputesWhatMathMlDefines) {
  EXPECT_DOUBLE_EQ(eval(apply("plus", "<ci>a</ci><ci>b</ci><cn>1</cn>"), 2, 3), 6);
  EXPECT_DOUBLE_EQ(eval(apply("minus"), 2, 3), -1);
  EXPECT_DOUBLE_EQ(eval(apply("minus", "<ci>a</ci>"), 2, 3), -2);
  EXPECT_DOUBLE_EQ(eval(apply("times", "<ci>a</ci><ci>b</ci><cn>2</cn>"), 2, 3), 12);
  EXPECT_DOUBLE_EQ(eval(apply("divide"), 3, 4), 0.75);
  EXPECT_DOUBLE_EQ(eval(apply("power"), 2, 10), 1024);
  EXPECT_DOUBLE_EQ(eval(apply("abs", "<ci>a</ci>"), -2.5, 0), 2.5);
  EXPECT_DOUBLE_EQ(eval(apply("root", "<ci>a</ci>"), 16, 0), 4);
  EXPECT_DOUBLE_EQ(eval(apply("exp", "<ci>a</ci>"), 1, 0), std::numbers::e);
  EXPECT_DOUBLE_EQ(eval(apply("ln", "<ci>a</ci>"), std::numbers::e, 0), 1);
  EXPECT_DOUBLE_EQ(eval(apply("log", "<ci>a</ci>"), 1000, 0), 3);
  EXPECT_DOUBLE_EQ(eval(apply("floor", "<ci>a</ci>"), -1.5, 0), -2);
  EXPECT_DOUBLE_EQ(eval(apply("ceiling", "<ci>a</ci>"), -1.5, 0), -1);
  EXPECT_DOUBLE_EQ(eval(apply("sin", "<ci>a</ci>"), 0.5, 0), std::sin(0.5));
  EXPECT_DOUBLE_EQ(eval(apply("cos", "<ci>a</ci>"), 0.5, 0), std::cos(0.5));
  EXPECT_DOUBLE_EQ(eval(apply("tan", "<ci>a</ci>"), 0.5, 0), std::tan(0.5));
  EXPECT_DOUBLE_EQ(eval(apply("arcsin", "<ci>a</ci>"), 0.5, 0), std::asin(0.5));
  EXPECT_DOUBLE_EQ(eval(apply("arccos", "<ci>a</ci>"), 0.5, 0), std::acos(0.5));
  EXPECT_DOUBLE_EQ(eval(apply("arctan", "<ci>a</ci>"), 0.5, 0), std::atan(0.5));
  const std::string atan2 =
      R"(<apply><csymbol definitionURL="http://daveml.org/function_spaces.html#atan2" encoding="text">atan2</csymbol><ci>a</ci><ci>b</ci></apply>)";
  EXPECT_DOUBLE_EQ(eval(atan2, 1, -1), 3 * std::numbers::pi / 4);  // atan2(y = a, x = b)
  EXPECT_DOUBLE_EQ(eval(apply("min", "<ci>a</ci><ci>b</ci><cn>-7</cn>"), 2, 3), -7);
  EXPECT_DOUBLE_EQ(eval(apply("max"), 2, 3), 3);
  EXPECT_DOUBLE_EQ(eval(apply("quotient"), -7, 2), -3);
  EXPECT_DOUBLE_EQ(eval(apply("rem"), 7, 3), 1);
  EXPECT_DOUBLE_EQ(eval(apply("lt"), 2, 3), 1);
  EXPECT_DOUBLE_EQ(eval(apply("lt"), 3, 3), 0);
  EXPECT_DOUBLE_EQ(eval(apply("gt"), 3, 2), 1);
  EXPECT_DOUBLE_EQ(eval(apply("leq"), 3, 3), 1);
  EXPECT_DOUBLE_EQ(eval(apply("geq"), 2, 3), 0);
  EXPECT_DOUBLE_EQ(eval(apply("eq"), 3, 3), 1);
  EXPECT_DOUBLE_EQ(eval(apply("neq"), 3, 3), 0);
  EXPECT_DOUBLE_EQ(eval(apply("and"), 1, 0), 0);
  EXPECT_DOUBLE_EQ(eval(apply("or"), 1, 0), 1);
  EXPECT_DOUBLE_EQ(eval(apply("xor"), 1, 1), 0);
  EXPECT_DOUBLE_EQ(eval(apply("not", "<ci>a</ci>"), 0, 0), 1);
  EXPECT_DOUBLE_EQ(eval("<pi/>", 0, 0), std::numbers::pi);
}

// A sum of products (how aerodynamic build-ups are written) runs as multiply-adds in the plan,
// rounded as the file's two operations are: the product, then the sum, never one fused
// rounding. With a = 1 + 2^-30 and b = 1 - 2^-30, a b = 1 - 2^-60 rounds to 1, so a b - 1 is 0
// exactly; a fused multiply-add would give -2^-60.
TEST(DaveMl, SumsOfProductsRoundAsTheirTwoOperations) {
  // (apply): a std::string argument would find std::apply by argument-dependent lookup.
  const double a = 1 + std::ldexp(1.0, -30), b = 1 - std::ldexp(1.0, -30);
  EXPECT_EQ(eval((apply)("plus", (apply)("times") + "<cn>-1</cn>"), a, b), 0.0);
  EXPECT_EQ(eval((apply)("plus", "<cn>-1</cn>" + (apply)("times")), a, b), 0.0);
  // Nested, with the product on either side and a chain of three terms: 2 + 3 a b + b a.
  const std::string three_ab = (apply)("times", "<cn>3</cn><ci>a</ci><ci>b</ci>");
  EXPECT_DOUBLE_EQ(eval((apply)("plus", "<cn>2</cn>" + three_ab + (apply)("times", "<ci>b</ci><ci>a</ci>")), 1.5, -4), 2 - 18 - 6);
  auto m = compile_text(calculation((apply)("plus", (apply)("times") + "<ci>a</ci>")));
  ASSERT_TRUE(m.ok()) << m.error();
  EXPECT_EQ(m->instruction_count(), 1u) << "a b + a is one multiply-add";
}

TEST(DaveMl, PiecewiseTakesTheFirstTruePieceThenOtherwise) {
  const std::string pw = R"(<piecewise>
      <piece><cn>10</cn><apply><lt/><ci>a</ci><cn>0</cn></apply></piece>
      <piece><cn>20</cn><apply><lt/><ci>a</ci><cn>5</cn></apply></piece>
      <otherwise><apply><times/><ci>a</ci><ci>b</ci></apply></otherwise></piecewise>)";
  EXPECT_DOUBLE_EQ(eval(pw, -1, 3), 10);  // both first pieces are true: the first wins
  EXPECT_DOUBLE_EQ(eval(pw, 1, 3), 20);
  EXPECT_DOUBLE_EQ(eval(pw, 6, 3), 18);
  // Without otherwise and no piece true, the value is 0 (our documented rule).
  EXPECT_DOUBLE_EQ(eval("<piecewise><piece><cn>1</cn><apply><gt/><ci>a</ci><cn>0</cn></apply></piece></piecewise>", -1, 0), 0);
}

namespace {

// y = f(x1, x2) on breakpoints x1 {0, 10}, x2 {0, 1, 2}, values row-major (x2 fastest).
std::string table2d(const std::string& x1_attributes, const std::string& x2_attributes = "") {
  return R"(<variableDef name="x1" varID="x1" units="deg"><isInput/></variableDef>
<variableDef name="x2" varID="x2" units="nd"><isInput/></variableDef>
<variableDef name="y" varID="y" units="nd"><isOutput/></variableDef>
<breakpointDef bpID="B1"><bpVals>0, 10</bpVals></breakpointDef>
<breakpointDef bpID="B2"><bpVals>0 1 2</bpVals></breakpointDef>
<function name="f"><independentVarRef varID="x1" )" + x1_attributes + R"(/>
<independentVarRef varID="x2" )" + x2_attributes + R"(/><dependentVarRef varID="y"/>
<functionDefn><griddedTableDef gtID="T"><breakpointRefs><bpRef bpID="B1"/><bpRef bpID="B2"/></breakpointRefs>
<dataTable> 1, 2, 4,
            11, 12, 20 </dataTable></griddedTableDef></functionDefn></function>
)";
}

double look(Model& m, double x1, double x2) {
  m.set(*m.find("x1"), x1);
  m.set(*m.find("x2"), x2);
  m.evaluate();
  return m.get(*m.find("y"));
}

}  // namespace

TEST(DaveMl, GriddedTablesInterpolateBilinearlyAsWorkedByHand) {
  auto m = compile_text(table2d(""));
  ASSERT_TRUE(m.ok()) << m.error();
  EXPECT_DOUBLE_EQ(look(*m, 0, 0), 1);
  EXPECT_DOUBLE_EQ(look(*m, 10, 2), 20);
  // x1 = 2.5 (a quarter), x2 = 1.5 (half of [1, 2]): rows 3 and 16 -> 3 + 0.25 * 13 = 6.25.
  EXPECT_DOUBLE_EQ(look(*m, 2.5, 1.5), 6.25);
  // The same point reached from the other side of the table (the cursor moves back).
  EXPECT_DOUBLE_EQ(look(*m, 9, 0.5), 0.1 * 1.5 + 0.9 * 11.5);
  EXPECT_DOUBLE_EQ(look(*m, 2.5, 1.5), 6.25);
}

// Tables sharing an axis find its interval once, when its input is final: here the input is
// computed (u = 2 x1) and read by a 1-D and a 2-D table on the same breakpoints, and by a table
// whose other axis has a single breakpoint.
TEST(DaveMl, TablesSharingAComputedAxisAllSeeItsFinalValue) {
  auto m = compile_text(R"(<variableDef name="x1" varID="x1" units="nd"><isInput/></variableDef>
<variableDef name="x2" varID="x2" units="nd"><isInput/></variableDef>
<variableDef name="u" varID="u" units="nd"><calculation><math xmlns="http://www.w3.org/1998/Math/MathML">
  <apply><times/><cn>2</cn><ci>x1</ci></apply></math></calculation></variableDef>
<variableDef name="f" varID="f" units="nd"><isOutput/></variableDef>
<variableDef name="g" varID="g" units="nd"><isOutput/></variableDef>
<variableDef name="h" varID="h" units="nd"><isOutput/></variableDef>
<breakpointDef bpID="U"><bpVals>0, 10, 20</bpVals></breakpointDef>
<breakpointDef bpID="V"><bpVals>0, 1</bpVals></breakpointDef>
<breakpointDef bpID="ONE"><bpVals>5</bpVals></breakpointDef>
<function name="F"><independentVarRef varID="u"/><dependentVarRef varID="f"/>
<functionDefn><griddedTableDef><breakpointRefs><bpRef bpID="U"/></breakpointRefs>
<dataTable>0, 100, 400</dataTable></griddedTableDef></functionDefn></function>
<function name="G"><independentVarRef varID="u"/><independentVarRef varID="x2"/><dependentVarRef varID="g"/>
<functionDefn><griddedTableDef><breakpointRefs><bpRef bpID="U"/><bpRef bpID="V"/></breakpointRefs>
<dataTable>0, 1, 10, 11, 20, 21</dataTable></griddedTableDef></functionDefn></function>
<function name="H"><independentVarRef varID="u"/><independentVarRef varID="x2"/><dependentVarRef varID="h"/>
<functionDefn><griddedTableDef><breakpointRefs><bpRef bpID="U"/><bpRef bpID="ONE"/></breakpointRefs>
<dataTable>0, 3, 9</dataTable></griddedTableDef></functionDefn></function>
)");
  ASSERT_TRUE(m.ok()) << m.error();
  const int f = *m->find("f"), g = *m->find("g"), h = *m->find("h");
  for (const auto& [x1, x2] : std::vector<std::array<double, 2>>{{7.5, 0.25}, {1, 1}, {9, 0}, {2.5, 0.5}}) {
    m->set(*m->find("x1"), x1);
    m->set(*m->find("x2"), x2);
    m->evaluate();
    const double u = 2 * x1;  // worked by hand: the interval of u in {0, 10, 20}
    const int i = u < 10 ? 0 : 1;
    const double t = (u - 10.0 * i) / 10;
    const double fs[] = {0, 100, 400}, gs[] = {0, 10, 20}, hs[] = {0, 3, 9};
    EXPECT_DOUBLE_EQ(m->get(f), fs[i] + t * (fs[i + 1] - fs[i])) << "u = " << u;
    EXPECT_DOUBLE_EQ(m->get(g), gs[i] + t * (gs[i + 1] - gs[i]) + x2) << "u = " << u;
    EXPECT_DOUBLE_EQ(m->get(h), hs[i] + t * (hs[i + 1] - hs[i])) << "u = " << u;
  }
}

TEST(DaveMl, ExtrapolationFollowsEachEndsRuleAndMinMaxLimitTheInput) {
  auto neither = compile_text(table2d(R"(extrapolate="neither")"));
  ASSERT_TRUE(neither.ok()) << neither.error();
  EXPECT_DOUBLE_EQ(look(*neither, -10, 0), 1);   // held at the first row
  EXPECT_DOUBLE_EQ(look(*neither, 30, 0), 11);   // and at the last
  auto both = compile_text(table2d(R"(extrapolate="both")"));
  ASSERT_TRUE(both.ok());
  EXPECT_DOUBLE_EQ(look(*both, -10, 0), -9);     // slope 1 per unit of x1 carried on
  EXPECT_DOUBLE_EQ(look(*both, 20, 0), 21);
  auto low = compile_text(table2d(R"(extrapolate="min")"));
  ASSERT_TRUE(low.ok());
  EXPECT_DOUBLE_EQ(look(*low, -10, 0), -9);
  EXPECT_DOUBLE_EQ(look(*low, 20, 0), 11);
  auto high = compile_text(table2d(R"(extrapolate="max")"));
  ASSERT_TRUE(high.ok());
  EXPECT_DOUBLE_EQ(look(*high, -10, 0), 1);
  EXPECT_DOUBLE_EQ(look(*high, 20, 0), 21);
  // min/max limit the input before any extrapolation.
  auto limited = compile_text(table2d(R"(extrapolate="both" min="-2" max="15")"));
  ASSERT_TRUE(limited.ok());
  EXPECT_DOUBLE_EQ(look(*limited, -10, 0), -1);
  EXPECT_DOUBLE_EQ(look(*limited, 40, 0), 16);
}

TEST(DaveMl, StepInterpolationsTakeTheBreakpointBelowAboveOrNearest) {
  auto floor = compile_text(table2d("", R"(interpolate="floor")"));
  ASSERT_TRUE(floor.ok()) << floor.error();
  EXPECT_DOUBLE_EQ(look(*floor, 0, 1.9), 2);
  auto ceiling = compile_text(table2d("", R"(interpolate="ceiling")"));
  ASSERT_TRUE(ceiling.ok());
  EXPECT_DOUBLE_EQ(look(*ceiling, 0, 1.1), 4);
  auto nearest = compile_text(table2d("", R"(interpolate="discrete")"));
  ASSERT_TRUE(nearest.ok());
  EXPECT_DOUBLE_EQ(look(*nearest, 0, 1.4), 2);
  EXPECT_DOUBLE_EQ(look(*nearest, 0, 1.6), 4);
}

namespace {

// y = f(x1, x2) over x1 in {0, 1, 2, 3} (its interpolation set by the test) and x2 in {0, 2}
// (linear), the values given as rows of x1.
std::string spline_table(const std::string& interpolate, const std::string& values) {
  return R"(<variableDef name="x1" varID="x1" units="nd"><isInput/></variableDef>
<variableDef name="x2" varID="x2" units="nd"><isInput/></variableDef>
<variableDef name="y" varID="y" units="nd"><isOutput/></variableDef>
<breakpointDef bpID="B1"><bpVals>0 1 2 3</bpVals></breakpointDef>
<breakpointDef bpID="B2"><bpVals>0 2</bpVals></breakpointDef>
<function name="f"><independentVarRef varID="x1" interpolate=")" + interpolate + R"(" extrapolate="both"/>
<independentVarRef varID="x2"/><dependentVarRef varID="y"/>
<functionDefn><griddedTableDef gtID="T"><breakpointRefs><bpRef bpID="B1"/><bpRef bpID="B2"/></breakpointRefs>
<dataTable>)" + values + R"(</dataTable></griddedTableDef></functionDefn></function>
)";
}

}  // namespace

// The natural cubic spline through (0, 0), (1, 1), (2, 0), (3, 0), worked by hand: with
// M0 = M3 = 0 the interior second derivatives solve 4 M1 + M2 = -12, M1 + 4 M2 = 6, so
// M1 = -3.6, M2 = 2.4, and at x = 0.5: 0.5 + (1/6)(0.125 - 0.5)(-3.6) = 0.725; at x = 2.5:
// 0 + (1/6)(0.125 - 0.5)(2.4) = -0.15. The second axis is linear: y(x1, x2) = spline(x1) x2 / 2.
TEST(DaveMl, CubicSplinesAreNaturalSplinesAsWorkedByHand) {
  auto m = compile_text(spline_table("cubicSpline", "0 0, 0 1, 0 0, 0 0"));
  ASSERT_TRUE(m.ok()) << m.error();
  EXPECT_NEAR(look(*m, 0.5, 2), 0.725, 1e-15);
  EXPECT_NEAR(look(*m, 2.5, 2), -0.15, 1e-15);
  EXPECT_NEAR(look(*m, 2.5, 1), -0.075, 1e-15) << "the linear axis halves it";
  EXPECT_NEAR(look(*m, 1, 2), 1, 1e-15) << "through the breakpoints";
  // C2 at an interior breakpoint: second differences either side agree.
  const double e = 1e-4;
  const double left = (look(*m, 1 - 2 * e, 2) - 2 * look(*m, 1 - e, 2) + look(*m, 1, 2)) / (e * e);
  const double right = (look(*m, 1, 2) - 2 * look(*m, 1 + e, 2) + look(*m, 1 + 2 * e, 2)) / (e * e);
  EXPECT_NEAR(left, -3.6, 1e-3);
  EXPECT_NEAR(right, -3.6, 1e-3);
  // A straight line is reproduced, inside and extrapolated (natural ends carry the slope on).
  auto line = compile_text(spline_table("cubicSpline", "1 1, 3 3, 5 5, 7 7"));
  ASSERT_TRUE(line.ok());
  for (double x : {-1.0, 0.3, 1.7, 2.9, 4.0}) EXPECT_NEAR(look(*line, x, 0), 1 + 2 * x, 1e-13) << x;
}

// The quadratic spline's first two intervals are one parabola, so it reproduces x^2 on every
// interval; for other data it is C1 (equal slopes either side of a breakpoint).
TEST(DaveMl, QuadraticSplinesReproduceAParabolaAndAreSmooth) {
  auto m = compile_text(spline_table("quadraticSpline", "0 0, 1 1, 4 4, 9 9"));
  ASSERT_TRUE(m.ok()) << m.error();
  for (double x : {0.25, 0.5, 1.5, 2.5, 2.9, 3.5}) EXPECT_NEAR(look(*m, x, 0), x * x, 1e-13) << x;
  auto bumpy = compile_text(spline_table("quadraticSpline", "0 0, 1 1, 0 0, 2 2"));
  ASSERT_TRUE(bumpy.ok());
  const double e = 1e-6;
  for (double x : {1.0, 2.0}) {
    const double left = (look(*bumpy, x, 0) - look(*bumpy, x - e, 0)) / e;
    const double right = (look(*bumpy, x + e, 0) - look(*bumpy, x, 0)) / e;
    EXPECT_NEAR(left, right, 1e-4) << x;
  }
  EXPECT_NEAR(look(*bumpy, 2, 0), 0, 1e-15);
}

namespace {

// An ungridded table of x, y, z and the value 1 + x + 2 y + 3 z x (trilinear), its points
// written in the order given.
std::string ungridded3(const std::vector<std::array<double, 3>>& at, const std::string& interpolate = "linear") {
  std::string points;
  for (const auto& p : at)
    points += "<dataPoint>" + std::to_string(p[0]) + " " + std::to_string(p[1]) + " " + std::to_string(p[2]) + " " +
              std::to_string(1 + p[0] + 2 * p[1] + 3 * p[2] * p[0]) + "</dataPoint>\n";
  return R"(<variableDef name="x" varID="x" units="nd"><isInput/></variableDef>
<variableDef name="y" varID="y" units="nd"><isInput/></variableDef>
<variableDef name="z" varID="z" units="nd"><isInput/></variableDef>
<variableDef name="v" varID="v" units="nd"><isOutput/></variableDef>
<ungriddedTableDef utID="U">)" + points + R"(</ungriddedTableDef>
<function name="f"><independentVarRef varID="x" interpolate=")" + interpolate + R"("/><independentVarRef varID="y"/>
<independentVarRef varID="z"/><dependentVarRef varID="v"/><functionDefn><ungriddedTableRef utID="U"/></functionDefn></function>
)";
}

}  // namespace

// Three variables, the points on an uneven grid written in a scrambled order: the table is that
// grid, so the trilinear data come back exactly between its points. One point moved off the
// grid makes the table scattered (scattered_nd.h): every point still comes back exactly; an
// interpolation rule on its axes, and two points at one place, are refused with the reason.
TEST(DaveMl, UngriddedTablesOfThreeVariablesOnAGridInterpolateAsThatGrid) {
  std::vector<std::array<double, 3>> grid;
  for (double z : {0.0, 4.0})
    for (double x : {2.0, 0.0, 1.0})
      for (double y : {-1.0, 0.0}) grid.push_back({x, y, z});
  std::swap(grid[0], grid[7]);
  std::swap(grid[3], grid[10]);
  auto m = compile_text(ungridded3(grid));
  ASSERT_TRUE(m.ok()) << m.error();
  for (const auto& q : std::vector<std::array<double, 3>>{{0.5, -0.25, 1.0}, {1.75, -0.9, 3.5}, {2.0, 0.0, 4.0}}) {
    m->set(*m->find("x"), q[0]);
    m->set(*m->find("y"), q[1]);
    m->set(*m->find("z"), q[2]);
    m->evaluate();
    EXPECT_NEAR(m->get(*m->find("v")), 1 + q[0] + 2 * q[1] + 3 * q[2] * q[0], 1e-12);
  }
  EXPECT_TRUE(compile_text(ungridded3(grid, "cubicSpline")).ok()) << "the grid's axes take any interpolation";
  std::vector<std::array<double, 3>> scattered = grid;
  scattered[4][0] += 0.1;  // one point off the grid
  auto off = compile_text(ungridded3(scattered));
  ASSERT_TRUE(off.ok()) << off.error();
  for (const auto& q : scattered) {
    off->set(*off->find("x"), q[0]);
    off->set(*off->find("y"), q[1]);
    off->set(*off->find("z"), q[2]);
    off->evaluate();
    EXPECT_NEAR(off->get(*off->find("v")), 1 + q[0] + 2 * q[1] + 3 * q[2] * q[0], 1e-12) << q[0] << " " << q[1] << " " << q[2];
  }
  auto bad = compile_text(ungridded3(scattered, "cubicSpline"));
  ASSERT_FALSE(bad.ok());
  EXPECT_NE(bad.error().find("test.dml:"), std::string::npos) << bad.error();
  EXPECT_NE(bad.error().find("interpolates linearly and never extrapolates"), std::string::npos) << bad.error();
  std::vector<std::array<double, 3>> twice = grid;
  twice[5] = twice[6];
  auto doubled = compile_text(ungridded3(twice));
  ASSERT_FALSE(doubled.ok());
}

TEST(DaveMl, OneDimensionalUngriddedAndSimpleFunctionsInterpolate) {
  auto m = compile_text(R"(<variableDef name="x" varID="x" units="nd"><isInput/></variableDef>
<variableDef name="u" varID="u" units="nd"><isOutput/></variableDef>
<variableDef name="s" varID="s" units="nd"><isOutput/></variableDef>
<ungriddedTableDef utID="U"><dataPoint>2, 20</dataPoint><dataPoint>0 0</dataPoint><dataPoint>1 5</dataPoint></ungriddedTableDef>
<function name="fu"><independentVarRef varID="x"/><dependentVarRef varID="u"/><functionDefn><ungriddedTableRef utID="U"/></functionDefn></function>
<function name="fs"><independentVarPts varID="x" extrapolate="both">0 1</independentVarPts><dependentVarPts varID="s">0 3</dependentVarPts></function>
)");
  ASSERT_TRUE(m.ok()) << m.error();
  m->set(*m->find("x"), 1.5);
  m->evaluate();
  EXPECT_DOUBLE_EQ(m->get(*m->find("u")), 12.5);
  EXPECT_DOUBLE_EQ(m->get(*m->find("s")), 4.5);
}

TEST(DaveMl, CalculationsRunInDependencyOrderWhateverTheFileOrder) {
  auto m = compile_text(R"(<variableDef name="c" varID="c" units="nd"><calculation><math><apply><times/><ci>b</ci><cn>2</cn></apply></math></calculation><isOutput/></variableDef>
<variableDef name="b" varID="b" units="nd"><calculation><math><apply><plus/><ci>a</ci><ci>k</ci></apply></math></calculation></variableDef>
<variableDef name="k" varID="k" units="nd" initialValue="0.5"/>
<variableDef name="a" varID="a" units="nd"><isInput/></variableDef>
)");
  ASSERT_TRUE(m.ok()) << m.error();
  m->set(*m->find("a"), 1);
  m->evaluate();
  EXPECT_DOUBLE_EQ(m->get(*m->find("c")), 3);
}

TEST(DaveMl, UnitsConvertToSi) {
  EXPECT_DOUBLE_EQ(*si_factor("ft"), 0.3048);
  EXPECT_DOUBLE_EQ(*si_factor("ft_s"), 0.3048);
  EXPECT_DOUBLE_EQ(*si_factor("deg"), std::numbers::pi / 180);
  EXPECT_DOUBLE_EQ(*si_factor("lbf"), 4.4482216152605);
  EXPECT_NEAR(*si_factor("slug"), 14.593902937, 1e-9);
  EXPECT_NEAR(*si_factor("slugft2"), 1.3558179483, 1e-9);
  EXPECT_NEAR(*si_factor("ftlbf"), 1.3558179483, 1e-9);
  EXPECT_NEAR(*si_factor("nmi_h"), 0.5144444, 1e-7);
  EXPECT_DOUBLE_EQ(*si_factor("pct"), 0.01);
  EXPECT_FALSE(si_factor("furlongs_fortnight").has_value());
  EXPECT_TRUE(same_quantity("ft", "m"));
  EXPECT_FALSE(same_quantity("ft", "deg"));
}

namespace {

std::string error_of(const std::string& body) {
  auto m = compile_text(body);
  return m.ok() ? "(compiled)" : m.error();
}

}  // namespace

TEST(DaveMl, BadFilesAreRefusedNamingTheElementAndLine) {
  // An unsupported MathML element, with its line (the calculation is on line 8 of the text).
  EXPECT_EQ(error_of(calculation("<apply><factorial/><ci>a</ci></apply>")),
            "test.dml:8: unsupported MathML element <factorial>");
  EXPECT_NE(error_of("<variableDef varID=\"x\" units=\"nd\"><isOutput/><isState/></variableDef>").find("<isState>"),
            std::string::npos);
  EXPECT_NE(error_of("<bogusTable/>").find("unsupported DAVE-ML element <bogusTable>"), std::string::npos);
  EXPECT_NE(error_of(calculation("<apply><divide/><ci>a</ci></apply>")).find("<divide> takes 2 operands, not 1"),
            std::string::npos);
  EXPECT_NE(error_of(calculation("<apply><plus/><ci>a</ci><ci>nowhere</ci></apply>")).find("'nowhere' is not a defined variable"),
            std::string::npos);
  // An output nothing computes.
  EXPECT_NE(error_of("<variableDef varID=\"y\" units=\"nd\"><isOutput/></variableDef>").find("output 'y' is not connected"),
            std::string::npos);
  // A cycle.
  EXPECT_NE(error_of(R"(<variableDef varID="p" units="nd"><calculation><math><ci>q</ci></math></calculation><isOutput/></variableDef>
<variableDef varID="q" units="nd"><calculation><math><ci>p</ci></math></calculation></variableDef>)")
                .find("depends on itself"),
            std::string::npos);
  // A table whose size does not match its breakpoints.
  std::string wrong = table2d("");
  wrong.replace(wrong.find("20 </dataTable>"), 2, "");
  EXPECT_NE(error_of(wrong).find("table 'T' has 5 values; its breakpoints make 6"), std::string::npos);
  // No output at all.
  EXPECT_NE(error_of("<variableDef varID=\"x\" units=\"nd\"><isInput/></variableDef>").find("declares no output"),
            std::string::npos);
  // Not XML, not DAVE-ML, truncated.
  EXPECT_NE(parse_daveml("not xml", "x.dml").error().find("x.dml:1: not well-formed XML"), std::string::npos);
  EXPECT_NE(parse_daveml("<vehicle/>", "x.dml").error().find("expected <DAVEfunc>"), std::string::npos);
  const std::string full = model_text(calculation(apply("plus")));
  EXPECT_NE(parse_daveml(full.substr(0, full.size() / 2), "x.dml").error().find("not well-formed XML"), std::string::npos);
}

namespace {

// Runs every staticShot of a shipped model: inputs set by name, outputs compared within the
// file's tolerance (the file gives 1e-6 to 5e-6 on 4-7 digit values).
void check_static_shots(const std::filesystem::path& path, int expected_cases) {
  auto source = fvss::fdm_io::read_daveml_file(path);
  ASSERT_TRUE(source.ok()) << source.error();
  auto model = Model::compile(*source);
  ASSERT_TRUE(model.ok()) << model.error();
  ASSERT_EQ(static_cast<int>(source->checks.size()), expected_cases);
  int compared = 0;
  for (const CheckCase& c : source->checks) {
    model->reset();
    for (const CheckSignal& in : c.inputs) {
      const auto slot = model->find(in.name);
      ASSERT_TRUE(slot.has_value()) << c.name << ": no input " << in.name;
      model->set(*slot, in.value);
    }
    model->evaluate();
    for (const CheckSignal& out : c.outputs) {
      const auto slot = model->find(out.name);
      ASSERT_TRUE(slot.has_value()) << c.name << ": no output " << out.name;
      const double tolerance = out.tolerance > 0 ? out.tolerance : 1e-6 * std::max(1.0, std::abs(out.value));
      EXPECT_NEAR(model->get(*slot), out.value, tolerance) << path.filename() << " case '" << c.name << "' " << out.name;
      ++compared;
    }
  }
  std::printf("%s: %d check cases, %d outputs within the file's tolerances\n", path.filename().c_str(),
              static_cast<int>(source->checks.size()), compared);
}

}  // namespace

TEST(DaveMl, TheF16AeroModelReproducesItsAuthorsCheckCases) {
  FVSS_SHARED_FILE_OR_SKIP(path, "checkcases/models/F16_S119_source/F16_aero.dml");
  check_static_shots(path, 16);
}

TEST(DaveMl, TheF16PropulsionModelReproducesItsAuthorsCheckCases) {
  FVSS_SHARED_FILE_OR_SKIP(path, "checkcases/models/F16_S119_source/F16_prop.dml");
  check_static_shots(path, 9);
}

TEST(DaveMl, EveryShippedModelCompiles) {
  for (const char* f : {"F16_S119_source/F16_aero.dml", "F16_S119_source/F16_prop.dml", "F16_S119_source/F16_inertia.dml",
                        "F16_S119_source/F16_control.dml", "F16_S119_source/F16_gnc.dml", "brick_aero.dml",
                        "brick_inertia.dml", "cannonball_aero.dml", "cannonball_inertia.dml"}) {
    FVSS_SHARED_FILE_OR_SKIP(path, std::string("checkcases/models/") + f);
    auto m = fvss::fdm_io::load_daveml_model(path);
    EXPECT_TRUE(m.ok()) << f << ": " << (m.ok() ? "" : m.error());
  }
}
TEST(DaveMl, MinValueAndMaxValueLimitInputsAndResults) {
  auto m = compile_text(R"(<variableDef name="a" varID="a" units="nd" minValue="-1" maxValue="1"><isInput/></variableDef>
<variableDef name="y" varID="y" units="nd" maxValue="5"><calculation><math><apply><times/><ci>a</ci><cn>10</cn></apply></math></calculation><isOutput/></variableDef>
)");
  ASSERT_TRUE(m.ok()) << m.error();
  m->set(*m->find("a"), 3);
  m->evaluate();
  EXPECT_DOUBLE_EQ(m->get(*m->find("a")), 1);
  EXPECT_DOUBLE_EQ(m->get(*m->find("y")), 5);
  m->set(*m->find("a"), -3);
  m->evaluate();
  EXPECT_DOUBLE_EQ(m->get(*m->find("y")), -10);
  EXPECT_NE(error_of(R"(<variableDef varID="y" units="nd" scale="2" initialValue="1"><isOutput/></variableDef>)")
                .find("unsupported attribute scale=\"2\" of <variableDef>"),
            std::string::npos);
}

TEST(DaveMl, TwoVariableUngriddedTablesInterpolateOverTheirTriangulation) {
  // Scattered points of the plane z = 2x + 3y + 1 (x in degrees, y in Mach: different scales),
  // in no order: linear interpolation over any triangulation reproduces a plane exactly.
  std::string points;
  const double xs[] = {0, 10, 0, 10, 4, 7, 2, 9, 5};
  const double ys[] = {0, 0, 1, 1, 0.3, 0.8, 0.6, 0.2, 0.5};
  for (int i = 0; i < 9; ++i)
    points += "<dataPoint>" + std::to_string(xs[i]) + ", " + std::to_string(ys[i]) + ", " +
              std::to_string(2 * xs[i] + 3 * ys[i] + 1) + "</dataPoint>";
  auto m = compile_text(R"(<variableDef name="x" varID="x" units="deg"><isInput/></variableDef>
<variableDef name="y" varID="y" units="nd"><isInput/></variableDef>
<variableDef name="z" varID="z" units="nd"><isOutput/></variableDef>
<ungriddedTableDef utID="U">)" + points + R"(</ungriddedTableDef>
<function name="f"><independentVarRef varID="x"/><independentVarRef varID="y"/><dependentVarRef varID="z"/>
<functionDefn><ungriddedTableRef utID="U"/></functionDefn></function>
)");
  ASSERT_TRUE(m.ok()) << m.error();
  auto at = [&](double x, double y) {
    m->set(*m->find("x"), x);
    m->set(*m->find("y"), y);
    m->evaluate();
    return m->get(*m->find("z"));
  };
  for (const auto& [x, y] : {std::pair{3.3, 0.41}, {8.8, 0.95}, {0.1, 0.05}, {5, 0.5}, {10, 1}})
    EXPECT_NEAR(at(x, y), 2 * x + 3 * y + 1, 1e-9) << x << ", " << y;
  // Outside the points' hull: the nearest point of the hull, no extrapolation.
  EXPECT_NEAR(at(15, 0.5), 2 * 10 + 3 * 0.5 + 1, 1e-9);
  EXPECT_NEAR(at(-5, -1), 1, 1e-9);
  // Three points on a line cannot be triangulated; three variables are not supported.
  EXPECT_NE(error_of(R"(<variableDef varID="x" units="nd"><isInput/></variableDef><variableDef varID="y" units="nd"><isInput/></variableDef>
<variableDef varID="z" units="nd"><isOutput/></variableDef>
<ungriddedTableDef utID="U"><dataPoint>0 0 1</dataPoint><dataPoint>1 1 2</dataPoint><dataPoint>2 2 3</dataPoint></ungriddedTableDef>
<function name="f"><independentVarRef varID="x"/><independentVarRef varID="y"/><dependentVarRef varID="z"/>
<functionDefn><ungriddedTableRef utID="U"/></functionDefn></function>)")
                .find("all lie on one line"),
            std::string::npos);
}

TEST(DaveMl, ATriangulationOfHundredsOfRandomPointsReproducesAPlaneEverywhereInside) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> unit(0, 1);
  std::vector<std::array<double, 3>> points;
  for (int i = 0; i < 400; ++i) {
    const double x = -20 + 60 * unit(rng), y = 0.1 + 0.8 * unit(rng);
    points.push_back({x, y, 0.5 * x - 4 * y + 2});
  }
  auto table = Scattered2D::build(points);
  ASSERT_TRUE(table.ok()) << table.error();
  EXPECT_GT(table->triangles(), 700u);  // a triangulation of n points in general position has about 2n triangles
  double worst = 0;
  for (int i = 0; i < 2000; ++i) {
    // Inside the hull of the points: the middle of the sampled rectangle.
    const double x = -10 + 40 * unit(rng), y = 0.2 + 0.6 * unit(rng);
    worst = std::max(worst, std::abs((*table)(x, y) - (0.5 * x - 4 * y + 2)));
  }
  EXPECT_LT(worst, 1e-9);
}

namespace {

using fvss::fdm::daveml::ScatteredND;

// A linear function of d variables of different scales, the kind of data an ungridded table
// reproduces exactly inside its points' hull.
double linear(const std::vector<double>& x) {
  double v = 2.5;
  for (std::size_t k = 0; k < x.size(); ++k) v += (k % 2 ? -1.0 : 0.5) * static_cast<double>(k + 1) * x[k];
  return v;
}

std::vector<double> with_value(std::vector<double> x, double value) {
  x.push_back(value);
  return x;
}

}  // namespace

// 300 random points in three variables (alpha-like degrees, Mach, a unit interval): a linear
// function comes back to 1e-9 everywhere inside, and every point's own value exactly.
TEST(DaveMlScattered, RandomPointsInThreeVariablesReproduceALinearFunctionInside) {
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> unit(0, 1);
  const std::array<double, 3> scale{40.0, 0.9, 1.0}, origin{-10.0, 0.1, 0.0};
  std::vector<std::vector<double>> points;
  for (int i = 0; i < 300; ++i) {
    std::vector<double> x;
    for (int k = 0; k < 3; ++k) x.push_back(origin[k] + scale[k] * unit(rng));
    points.push_back(with_value(x, linear(x)));
  }
  auto table = ScatteredND::build(3, points);
  ASSERT_TRUE(table.ok()) << table.error();
  EXPECT_GT(table->simplices(), 900u);  // about 6.5 n tetrahedra for n points in general position
  double worst = 0;
  for (int i = 0; i < 3000; ++i) {
    std::vector<double> x;
    for (int k = 0; k < 3; ++k) x.push_back(origin[k] + scale[k] * (0.2 + 0.6 * unit(rng)));
    worst = std::max(worst, std::abs((*table)(x) - linear(x)));
  }
  EXPECT_LT(worst, 1e-9);
  for (const auto& p : points) {
    const std::vector<double> x(p.begin(), p.end() - 1);
    EXPECT_NEAR((*table)(x), p.back(), 1e-12);
  }
}

// A 5 x 4 x 4 x 3 grid in four variables with a fifth of its inner points missing: every cell is
// cospherical (the case a floating-point Delaunay test gets wrong), yet a linear function comes
// back exactly everywhere in the box; beyond the box the value is the nearest hull point's (the
// box's clamp), and a bilinear function's own points come back exactly.
TEST(DaveMlScattered, APartialGridInFourVariablesIsTriangulatedSoundly) {
  const std::vector<std::vector<double>> axes{{-10, 0, 5, 10, 20}, {0.2, 0.5, 0.8, 0.9}, {0, 1, 2, 3}, {-1, 0, 1}};
  std::vector<std::vector<double>> points, bilinear;
  int inner = 0;
  for (double a : axes[0])
    for (double b : axes[1])
      for (double c : axes[2])
        for (double e : axes[3]) {
          const bool on_box = a == -10 || a == 20 || b == 0.2 || b == 0.9 || c == 0 || c == 3 || e == -1 || e == 1;
          if (!on_box && inner++ % 5 == 2) continue;
          const std::vector<double> x{a, b, c, e};
          points.push_back(with_value(x, linear(x)));
          bilinear.push_back(with_value(x, a * b + c * e));
        }
  auto table = ScatteredND::build(4, points);
  ASSERT_TRUE(table.ok()) << table.error();
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> unit(0, 1);
  double worst = 0, worst_outside = 0;
  for (int i = 0; i < 3000; ++i) {
    std::vector<double> x{-10 + 30 * unit(rng), 0.2 + 0.7 * unit(rng), 3 * unit(rng), -1 + 2 * unit(rng)};
    worst = std::max(worst, std::abs((*table)(x) - linear(x)));
    std::vector<double> beyond = x, clamped = x;
    beyond[0] = 20 + 15 * unit(rng);  // past the last alpha
    beyond[3] = -1 - unit(rng);       // and below the first of the fourth variable
    clamped[0] = 20;
    clamped[3] = -1;
    worst_outside = std::max(worst_outside, std::abs((*table)(beyond) - linear(clamped)));
  }
  EXPECT_LT(worst, 1e-9);
  EXPECT_LT(worst_outside, 1e-9);
  auto curved = ScatteredND::build(4, bilinear);
  ASSERT_TRUE(curved.ok()) << curved.error();
  for (const auto& p : bilinear) EXPECT_NEAR((*curved)(std::vector<double>(p.begin(), p.end() - 1)), p.back(), 1e-12);
}

// Continuous: along a line through the points' hull, no jump between samples a millionth apart.
TEST(DaveMlScattered, TheInterpolationHasNoJumps) {
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> unit(0, 1);
  std::vector<std::vector<double>> points;
  for (int i = 0; i < 200; ++i) {
    const std::vector<double> x{unit(rng), unit(rng), unit(rng)};
    points.push_back(with_value(x, std::sin(6 * x[0]) + x[1] * x[2]));
  }
  auto table = ScatteredND::build(3, points);
  ASSERT_TRUE(table.ok()) << table.error();
  double largest_step = 0, previous = (*table)(std::vector<double>{0.2, 0.3, 0.25});
  for (int i = 1; i <= 600000; ++i) {
    const double t = i / 600000.0;
    const double v = (*table)(std::vector<double>{0.2 + 0.6 * t, 0.3 + 0.4 * t, 0.25 + 0.5 * t});
    largest_step = std::max(largest_step, std::abs(v - previous));
    previous = v;
  }
  EXPECT_LT(largest_step, 1e-4) << "a step of 1.6e-6 along the line; the data's slopes are under 10";
}

TEST(DaveMlScattered, DegenerateAndOversizedPointSetsAreRefusedWithTheReason) {
  std::vector<std::vector<double>> flat;  // all on the plane z = x + y
  for (int i = 0; i < 5; ++i)
    for (int j = 0; j < 5; ++j) flat.push_back({double(i), double(j), double(i + j), 1.0});
  auto in_plane = ScatteredND::build(3, flat);
  ASSERT_FALSE(in_plane.ok());
  EXPECT_NE(in_plane.error().find("all lie in one hyperplane"), std::string::npos) << in_plane.error();
  std::vector<std::vector<double>> twice{{0, 0, 0, 1}, {1, 0, 0, 1}, {0, 1, 0, 1}, {0, 0, 1, 1}, {1, 0, 0, 2}};
  auto doubled = ScatteredND::build(3, twice);
  ASSERT_FALSE(doubled.ok());
  EXPECT_NE(doubled.error().find("two points at the same place"), std::string::npos) << doubled.error();
  std::vector<std::vector<double>> one_value{{0, 0, 5, 1}, {1, 0, 5, 1}, {0, 1, 5, 1}, {1, 1, 5, 1}};
  auto constant = ScatteredND::build(3, one_value);
  ASSERT_FALSE(constant.ok());
  EXPECT_NE(constant.error().find("one value of variable 3"), std::string::npos) << constant.error();
  std::vector<std::vector<double>> many(ScatteredND::kMaxPoints + 1, std::vector<double>{0, 0, 0, 0});
  auto oversized = ScatteredND::build(3, many);
  ASSERT_FALSE(oversized.ok());
  EXPECT_NE(oversized.error().find("more than the 2000 supported"), std::string::npos) << oversized.error();
  auto nan = ScatteredND::build(3, {{0, 0, 0, 1}, {1, 0, 0, 1}, {0, 1, 0, 1}, {0, 0, NAN, 1}});
  ASSERT_FALSE(nan.ok());
  EXPECT_NE(nan.error().find("not a finite number"), std::string::npos) << nan.error();
}
