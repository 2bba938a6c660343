// `fvss-fly fdm` as a user runs it: the paper's experiment writes the CSV of its plotted
// quantities and the PNG figures; the NASA style writes the check cases' own column names;
// every mistake is one line on stderr, a non-zero exit and no output file.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>

#include "tests/fdm/reference_csv.h"
#include "tests/support/process.h"
#include "tests/support/shared_data.h"

using fvss::test::count_lines;
using fvss::test::run_process;

namespace {
const std::string kData = std::string(FVSS_SOURCE_DIR) + "/data/";

std::string first_line(const std::filesystem::path& p) {
  std::ifstream in(p);
  std::string line;
  std::getline(in, line);
  return line;
}

bool is_png(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  char magic[8] = {};
  in.read(magic, 8);
  return in && std::string(magic + 1, 3) == "PNG" && std::filesystem::file_size(p) > 20000;
}
}  // namespace

TEST(FdmCommand, PaperExperimentWritesCsvAndFigures) {
  const auto dir = fvss::test::scratch_dir("fdm_paper_experiment");
  const auto csv = dir / "flight.csv";
  const auto r = run_process(FVSS_FLY_EXE, {"fdm", "--vehicle", kData + "aircraft/kitty_hawk_500.json", "--trim",
                                            "250,3000", "--input", "elevator=doublet,1,1,0.1", "--input",
                                            "aileron=pulse,5,1,0.1", "--duration", "20", "--sample", "0.05", "--csv",
                                            csv.string(), "--plots", (dir / "plots").string()});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("trim residuals"), std::string::npos) << r.out;
  const auto table = fvss::test::read_reference_csv(csv);
  EXPECT_EQ(table.rows, 401u);  // 20 s at 0.05 s, both ends
  // The paper's condition at t = 0 (FLIGHT-DATA.md: V = 69.44 m/s, Mach 0.2113, q = 2192 Pa).
  EXPECT_NEAR(table["airspeed_m_s"][0], 69.444, 0.001);
  EXPECT_NEAR(table["mach"][0], 0.2113, 0.0001);
  EXPECT_NEAR(table["dynamic_pressure_Pa"][0], 2192, 1);
  EXPECT_NEAR(table["altitude_m"][0], 3000, 1e-9);
  // The doublet moves the aircraft: pitch responds within the first 2 s, roll after 5 s.
  EXPECT_GT(std::abs(table["pitch_deg"][40] - table["pitch_deg"][0]), 0.5);
  EXPECT_GT(std::abs(table["roll_deg"][200]), 2.0);
  for (const char* name : {"u_m_s", "v_m_s", "w_m_s", "yaw_deg", "alpha_deg", "beta_deg"})
    EXPECT_EQ(table[name].size(), table.rows) << name;
  for (const char* png : {"fig4_air_data.png", "fig5_body_velocities.png", "fig6_attitude.png",
                          "fig_alpha_beta_altitude.png", "fig_controls.png"})
    EXPECT_TRUE(is_png(dir / "plots" / png)) << png;
}

TEST(FdmCommand, NasaStyleUsesTheCheckCaseColumns) {
  FVSS_SHARED_FILE_OR_SKIP(reference, "checkcases/Atmos_02_TumblingBrickNoDamping/Atmos_02_sim_05.csv");
  const auto dir = fvss::test::scratch_dir("fdm_nasa_style");
  const auto csv = dir / "brick.csv";
  const auto r = run_process(FVSS_FLY_EXE, {"fdm", "--vehicle", kData + "aircraft/nasa_tumbling_brick.json", "--earth",
                                            "wgs84", "--initial", kData + "checkcases/atmos_02_initial.json",
                                            "--duration", "30", "--rate", "200", "--sample", "0.1", "--csv",
                                            csv.string(), "--csv-style", "nasa"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  // Every column we write is one of NASA's, so the files compare column by column.
  std::stringstream ours(first_line(csv));
  std::stringstream header(first_line(reference));
  std::set<std::string> theirs;
  for (std::string name; std::getline(header, name, ',');) theirs.insert(name);
  for (std::string name; std::getline(ours, name, ',');) EXPECT_TRUE(theirs.count(name)) << name;
  const auto table = fvss::test::read_reference_csv(csv);
  const auto ref = fvss::test::read_reference_csv(reference);
  ASSERT_EQ(table.rows, 301u);
  // Same run as CheckCase.Atmos02TumblingBrick, through the command line and the CSV's %.10g.
  EXPECT_NEAR(table["eulerAngle_deg_Roll"].back(), ref["eulerAngle_deg_Roll"].back(), 0.005);
  EXPECT_NEAR(table["altitudeMsl_ft"].back(), ref["altitudeMsl_ft"].back(), 0.01);
}

TEST(FdmCommand, MistakesAreOneLineAndWriteNothing) {
  const auto dir = fvss::test::scratch_dir("fdm_mistakes");
  const std::string csv = (dir / "out.csv").string();
  const std::string kh = kData + "aircraft/kitty_hawk_500.json";
  const std::vector<std::pair<std::vector<std::string>, std::string>> cases = {
      {{"fdm", "--vehicle", "/nonexistent.json", "--trim", "250,3000", "--csv", csv}, "/nonexistent.json"},
      {{"fdm", "--vehicle", kh, "--trim", "250", "--csv", csv}, "expected 2 numbers"},
      {{"fdm", "--vehicle", kh, "--trim", "900,3000", "--csv", csv}, "throttle"},
      {{"fdm", "--vehicle", kh, "--trim", "250,3000", "--input", "flaps=pulse,1,1,0.1", "--csv", csv}, "axis 'flaps'"},
      {{"fdm", "--vehicle", kh, "--trim", "250,3000", "--earth", "round", "--csv", csv}, "--earth 'round'"},
      {{"fdm", "--vehicle", kh, "--initial", "/nonexistent/state.json", "--csv", csv}, "/nonexistent/state.json"},
      {{"fdm", "--vehicle", kh, "--trim", "250,3000"}, "--csv"},
      {{"fdm", "--vehicle", kh, "--trim", "250,3000", "--duration", "-1", "--csv", csv}, "--duration"},
  };
  for (const auto& [args, fragment] : cases) {
    const auto r = run_process(FVSS_FLY_EXE, args);
    EXPECT_NE(r.exit_code, 0) << args[4];
    EXPECT_EQ(count_lines(r.err), 1) << r.err;
    EXPECT_EQ(r.err.rfind("fvss-fly: error: ", 0), 0u) << r.err;
    EXPECT_NE(r.err.find(fragment), std::string::npos) << r.err;
    EXPECT_FALSE(std::filesystem::exists(csv)) << r.err;
  }
}

// A DAVE-ML vehicle from the command line: NASA's F-16 trimmed through its control law's trimmed
// positions at case 11's condition (10,013 ft, 565.7 ft/s, heading 45 deg over Kill Devil Hills)
// on the rotating Earth, flown 20 s on its stability augmentation, written in NASA's columns.
TEST(FdmCommand, ADaveMlF16TrimsAndFliesFromTheCommandLine) {
  FVSS_SHARED_FILE_OR_SKIP(aero, "checkcases/models/F16_S119_source/F16_aero.dml");
  const auto dir = fvss::test::scratch_dir("fdm_f16");
  const auto csv = dir / "f16.csv";
  const auto r = run_process(FVSS_FLY_EXE, {"fdm", "--vehicle", kData + "aircraft/nasa_f16_s119.json", "--trim",
                                            "620.6,3052.0", "--heading", "45", "--earth", "wgs84", "--origin",
                                            "36.01916667,-75.67444444", "--duration", "20", "--rate", "200",
                                            "--sample", "0.1", "--csv", csv.string(), "--csv-style", "nasa"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("trim (DAVE-ML control law): alpha 2.6"), std::string::npos) << r.out;
  const auto table = fvss::test::read_reference_csv(csv);
  ASSERT_EQ(table.rows, 201u);
  EXPECT_NEAR(table["altitudeMsl_ft"].front(), 10013.1, 0.1);
  EXPECT_NEAR(table["altitudeMsl_ft"].back(), table["altitudeMsl_ft"].front(), 3.0);
  EXPECT_NEAR(table["eulerAngle_deg_Roll"].back(), 0.0, 0.5);
  // A turn is not a trim this control law's positions can hold: one line, no file.
  const auto csv2 = dir / "turn.csv";
  const auto bad = run_process(FVSS_FLY_EXE, {"fdm", "--vehicle", kData + "aircraft/nasa_f16_s119.json", "--trim",
                                              "620,3000", "--turn", "3", "--csv", csv2.string()});
  EXPECT_NE(bad.exit_code, 0);
  EXPECT_NE(bad.err.find("trims in level or climbing flight, not in a turn"), std::string::npos) << bad.err;
  EXPECT_EQ(count_lines(bad.err), 1);
  EXPECT_FALSE(std::filesystem::exists(csv2));
}
