// End to end: `cobeam calibrate` on examples/02_calibrate_silica (4000 LS spheres, Z 6.2, targets
// 71 GPa and 0.15) meets the targets on its own check tensile tests: E within 1 %, nu within
// 0.005 (the search's stopping tolerance). The check is a fresh set of x, y, z tensile tests with the
// parameters found, not the search's last evaluation, so this is a round trip through the CLI.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>

#include <nlohmann/json.hpp>

#include "support/shell.hpp"

namespace {

namespace fs = std::filesystem;

TEST(CalibrateExample, SilicaCheckHitsTheTargets) {
  const fs::path out = fs::temp_directory_path() / "cobeam_regression_calibrate_02";
  fs::remove_all(out);
  const auto r = cobeam::test::shell(std::string(COBEAM_BINARY) + " calibrate " + COBEAM_SOURCE_DIR +
                                     "/examples/02_calibrate_silica/case.toml --quiet --out " + out.string());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  std::ifstream in(out / "calibration.json");
  ASSERT_TRUE(in) << "no calibration.json";
  const nlohmann::json j = nlohmann::json::parse(in);
  const auto& m = j["materials"]["silica"];
  const double e = m["check"]["youngs_modulus"], nu = m["check"]["poisson_ratio"];
  EXPECT_LT(std::abs(e / 71e9 - 1), 0.01);
  EXPECT_LT(std::abs(nu - 0.15), 0.005);
  EXPECT_NEAR(j["packing"]["coordination"].get<double>(), 6.2, 0.01);
  EXPECT_GT(m["micro"]["radius_ratio"].get<double>(), 0);
  EXPECT_GT(m["micro"]["youngs_modulus"].get<double>(), 0);
}

}  // namespace
