// Vehicle files: the shipped ones load into the values their notes document; every kind of
// bad file gives exactly one error line that names the field at fault, never a crash.
#include <gtest/gtest.h>

#include <numbers>

#include "runtime/fdm_io/vehicle_file.h"

using fvss::fdm_io::load_vehicle_file;
using fvss::fdm_io::parse_vehicle;

namespace {
const std::string kSource = FVSS_SOURCE_DIR;

std::string minimal(const std::string& extra = "") {
  return R"({"format": "fvss-vehicle-1", "name": "box", "mass": {"mass_kg": 2,
             "inertia_kg_m2": {"xx": 1, "yy": 1, "zz": 1}})" + extra + "}";
}

void expect_error(const std::string& json, const std::string& fragment) {
  const auto v = parse_vehicle(json, "test.json");
  ASSERT_FALSE(v.ok()) << "accepted: " << json;
  EXPECT_NE(v.error().find(fragment), std::string::npos) << v.error();
  EXPECT_EQ(v.error().find('\n'), std::string::npos) << v.error();
  EXPECT_EQ(v.error().rfind("test.json: ", 0), 0u) << v.error();
}
}  // namespace

TEST(VehicleFile, KittyHawkLoadsInSi) {
  const auto v = load_vehicle_file(kSource + "/data/aircraft/kitty_hawk_500.json");
  ASSERT_TRUE(v.ok()) << v.error();
  EXPECT_EQ(v->name, "Kitty Hawk 500");
  EXPECT_EQ(v->mass.mass, 1000);
  EXPECT_EQ(v->mass.inertia(0, 2), -60);  // Ixz = +60 kg m^2 enters the tensor negated
  EXPECT_EQ(v->aero.reference.span, 10);
  EXPECT_EQ(v->aero.reference.chord, 1.9);
  EXPECT_NEAR(v->surfaces.elevator_up, 25 * std::numbers::pi / 180, 1e-15);
  ASSERT_TRUE(v->powerplant.has_value());
  EXPECT_NEAR(v->powerplant->engine.rated_speed, 2575 * 2 * std::numbers::pi / 60, 1e-12);
  EXPECT_EQ(v->powerplant->engine.max_power, 186400);
  ASSERT_EQ(v->gear.size(), 3u);
  EXPECT_TRUE(v->gear[0].steerable);
  EXPECT_EQ(v->gear[1].brake, fvss::fdm::BrakeSide::kLeft);
  EXPECT_NEAR(v->aero.lift.alpha.x.back(), std::numbers::pi, 1e-15);
}

TEST(VehicleFile, MinimalRigidBodyLoads) {
  const auto v = parse_vehicle(minimal(), "test.json");
  ASSERT_TRUE(v.ok()) << v.error();
  EXPECT_FALSE(v->aero.present);
  EXPECT_FALSE(v->powerplant.has_value());
}

TEST(VehicleFile, BadFilesNameTheField) {
  expect_error("{", "not valid JSON");
  expect_error("[1, 2]", "must be a JSON object");
  expect_error(R"({"name": "x"})", "missing field format");
  expect_error(R"({"format": "fvss-vehicle-9", "name": "x"})", "fvss-vehicle-9");
  expect_error(R"({"format": "fvss-vehicle-1", "name": "x"})", "missing field mass");
  expect_error(R"({"format": "fvss-vehicle-1", "name": "x", "mass": {"mass_kg": 1}})", "missing field mass.inertia_kg_m2");
  expect_error(R"({"format": "fvss-vehicle-1", "name": "x", "mass": {"mass_kg": "heavy", "inertia_kg_m2": {}}})",
               "mass.mass_kg: expected a number");
  expect_error(R"({"format": "fvss-vehicle-1", "name": "x", "mass": {"mass_kg": -3, "inertia_kg_m2": {}}})",
               "mass.mass_kg: -3 is not positive");
  expect_error(minimal(R"(, "aerodynamics": {"reference": {"wing_area_m2": 1, "span_m": 1}})"),
               "missing field aerodynamics.reference.chord_m");
  expect_error(minimal(R"(, "aerodynamics": {"reference": {"wing_area_m2": 1, "span_m": 1, "chord_m": 1},
                          "lift": {"cl_alpah": 5}})"),
               "unknown field aerodynamics.lift.cl_alpah");
  expect_error(minimal(R"(, "aerodynamics": {"reference": {"wing_area_m2": 1, "span_m": 1, "chord_m": 1},
                          "lift": {"alpha_deg": [0, 10], "cl": [0]}})"),
               "aerodynamics.lift.cl: expected an array of at least 2 numbers");
  expect_error(minimal(R"(, "aerodynamics": {"reference": {"wing_area_m2": 1, "span_m": 1, "chord_m": 1},
                          "lift": {"alpha_deg": [10, 0], "cl": [0, 1]}})"),
               "alpha_deg must be strictly increasing");
  expect_error(minimal(R"(, "gear": {"legs": [{"name": "nose", "position_m": [1, 0], "spring_N_m": 1,
                          "damping_N_s_m": 1, "stroke_m": 0.1}]})"),
               "gear.legs[0].position_m: expected an array of at least 3 numbers");
  expect_error(minimal(R"(, "gear": {"legs": [{"name": "nose", "position_m": [1, 0, 1], "spring_N_m": 1,
                          "damping_N_s_m": 1, "stroke_m": 0.1, "brake": "both"}]})"),
               "gear.legs[0].brake: 'both' is not one of none, left, right");
  // Parses, but is not a physical body.
  expect_error(R"({"format": "fvss-vehicle-1", "name": "x", "mass": {"mass_kg": 1,
                  "inertia_kg_m2": {"xx": 1, "yy": 1, "zz": 5}}})",
               "triangle inequality");
}

TEST(VehicleFile, MissingFileIsOneLine) {
  const auto v = load_vehicle_file("/nonexistent/plane.json");
  ASSERT_FALSE(v.ok());
  EXPECT_NE(v.error().find("/nonexistent/plane.json"), std::string::npos) << v.error();
}
