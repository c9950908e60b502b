// Every run case in examples/ reads without a problem (a key renamed in the schema must not leave an
// example behind), and the quick variants are what the tutorial says: 5000 spheres, both phases
// calibrated on the fly, and the debonding of example 06 visible in seconds.
#include <fmt/format.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <cmath>
#include <fstream>
#include <set>
#include <string>

#include <nlohmann/json.hpp>

#include "cobeam/core/error.hpp"
#include "cobeam/io/case_reader.hpp"
#include "support/shell.hpp"

namespace {

namespace fs = std::filesystem;

// The run cases (calibration cases such as calibrate_*.toml and example 02 have another schema).
std::set<fs::path> run_cases() {
  std::set<fs::path> cases;
  for (const auto& dir : fs::directory_iterator(fs::path(COBEAM_SOURCE_DIR) / "examples"))
    for (const char* name : {"case.toml", "quick.toml", "paper_scale.toml", "strength.toml"})
      if (fs::exists(dir.path() / name) && dir.path().filename() != "02_calibrate_silica")
        cases.insert(dir.path() / name);
  return cases;
}

TEST(ExampleCases, EveryRunCaseReads) {
  const std::set<fs::path> cases = run_cases();
  EXPECT_GE(cases.size(), 16u);  // 01, 03-08: a default each, five quick variants, three paper-scale, 07's strength
  for (const fs::path& path : cases) {
    try {
      const cobeam::io::RunCase rc = cobeam::io::read_run_case(path.string());
      EXPECT_TRUE(rc.config.resolved().contains("title")) << path << " has no title for its figures";
    } catch (const std::exception& e) {
      ADD_FAILURE() << path << ": " << e.what();
    }
  }
}

TEST(ExampleCases, QuickVariantsAreSmallAndCalibrateOnTheFly) {
  int quick = 0;
  for (const fs::path& path : run_cases()) {
    if (path.filename() != "quick.toml") continue;
    ++quick;
    const nlohmann::json c = cobeam::io::read_run_case(path.string()).config.resolved();
    EXPECT_EQ(c["packing"]["ls"]["particles"], 5000) << path;
    for (const auto& [name, material] : c["materials"].items())
      EXPECT_EQ(material["calibration"], "auto") << path << ": " << name;
  }
  EXPECT_EQ(quick, 5);  // examples 03 to 07
}

// The quick variant of example 06, calibration included (into a file of the test's own): the interface
// springs must break nearly all round, as on the default packing (2647 of 2655 at -40 K).
TEST(ExampleCases, QuickCoolingVariantDebonds) {
  const fs::path out = fs::temp_directory_path() / "cobeam_quick_06";
  fs::remove_all(out);
  const fs::path calibration = fs::temp_directory_path() / "cobeam_quick_06_calibration.json";
  fs::remove(calibration);
  const auto run = cobeam::test::shell(
      fmt::format("{} run {}/examples/06_cooling_debonding/quick.toml --out {} --quiet --set 'calibration.file=\"{}\"'",
                  COBEAM_BINARY, COBEAM_SOURCE_DIR, out.string(), calibration.string()));
  ASSERT_EQ(run.exit_code, 0) << run.output;
  EXPECT_TRUE(fs::exists(calibration)) << "the calibration went to the file given";
  std::ifstream in(out / "summary.json");
  const nlohmann::json s = nlohmann::json::parse(in);
  const double springs = s["damage"]["interface"]["springs"], broken = s["damage"]["interface_springs_broken"];
  EXPECT_GT(springs, 500);  // about 830 on 5000 spheres
  // 90 %: the default case's 99.7 % less the scatter of a packing with a sixth of the springs.
  EXPECT_GT(broken / springs, 0.9) << broken << " of " << springs;
  fs::remove_all(out);
  fs::remove(calibration);
}

// Example 08's periodic cell on 3000 spheres: the run finds the cell's stretch under zero mean
// stress, and its CTEs lie near the composite-cylinder values. Tolerance 5 %: measured +2.9 %
// (axial) and +0.7 % (transverse) here, a fibre of 600 spheres; +0.7 % and +0.1 % at the
// example's 30 000.
TEST(ExampleCases, PeriodicCellFindsItsStretchNearTheCompositeCylinder) {
  const fs::path out = fs::temp_directory_path() / "cobeam_periodic_08";
  fs::remove_all(out);
  const auto run = cobeam::test::shell(fmt::format("{} run {}/examples/08_periodic_cell/case.toml --out {} --quiet "
                                                   "--set packing.ls.particles=3000",
                                                   COBEAM_BINARY, COBEAM_SOURCE_DIR, out.string()));
  ASSERT_EQ(run.exit_code, 0) << run.output;
  std::ifstream in(out / "summary.json");
  const nlohmann::json s = nlohmann::json::parse(in);
  EXPECT_EQ(s["periodic_cell"]["periodic"], "xyz");
  const double held = 350e9 * 7.5e-6 * 10;  // the stress scale of a held cell, 26 MPa
  for (const char* a : {"x", "y", "z"}) {
    EXPECT_LT(std::abs(s["periodic_cell"]["mean_stress"][a].get<double>()), 1e-6 * held) << a;
    EXPECT_DOUBLE_EQ(s["cte"][a].get<double>(), s["periodic_cell"]["strain"][a].get<double>() / 10.0) << a;
  }
  EXPECT_NEAR(s["cte_axial"].get<double>() / s["analytic"]["cca_axial"].get<double>(), 1.0, 0.05);
  EXPECT_NEAR(s["cte_transverse"].get<double>() / s["analytic"]["cca_transverse"].get<double>(), 1.0, 0.05);
  fs::remove_all(out);
}

}  // namespace
