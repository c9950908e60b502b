// materials.NAME.calibration = "auto": the first run calibrates and writes calibration.file, the
// second reuses it (same packing, same targets), a changed packing recalibrates; summary.json
// records which and the values used.
#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>

#include <nlohmann/json.hpp>

#include "support/shell.hpp"

namespace {

namespace fs = std::filesystem;

using cobeam::test::run;

nlohmann::json summary(const fs::path& out) {
  std::ifstream in(out / "summary.json");
  return nlohmann::json::parse(in);
}

const char* kCase = R"([packing]
source = "jittered"
box = [0.0, 0.0, 0.0, 0.02, 0.02, 0.02]
sites_per_edge = 8

[materials.glass]
density = 2200.0
cte = 1e-5
youngs_modulus = 60e9
poisson_ratio = 0.2
calibration = "auto"

[phases]
default = "glass"

[calibration]
file = "cal/calibration.json"

[dynamics]
steps = 20
)";

TEST(AutoCalibration, CalibratesThenReusesThenRecalibratesForAnotherPacking) {
  const fs::path dir = fs::temp_directory_path() / "cobeam_auto_calibration";
  fs::remove_all(dir);
  fs::create_directories(dir);
  std::ofstream(dir / "case.toml") << kCase;
  const std::string base = std::string(COBEAM_BINARY) + " run " + (dir / "case.toml").string() + " --quiet --out ";
  std::string out;
  ASSERT_EQ(run(base + (dir / "a").string(), out), 0) << out;
  const nlohmann::json a = summary(dir / "a");
  EXPECT_EQ(a["calibration"]["source"], "computed");
  ASSERT_TRUE(fs::exists(dir / "cal" / "calibration.json"));
  // The run used the calibrated values, and they meet the targets in the check tensile tests.
  EXPECT_EQ(a["materials"]["glass"]["radius_ratio"], a["calibration"]["materials"]["glass"]["micro"]["radius_ratio"]);
  EXPECT_NEAR(a["calibration"]["materials"]["glass"]["check"]["youngs_modulus"].get<double>(), 60e9, 0.01 * 60e9);
  EXPECT_NEAR(a["calibration"]["materials"]["glass"]["check"]["poisson_ratio"].get<double>(), 0.2, 0.005);

  ASSERT_EQ(run(base + (dir / "b").string(), out), 0) << out;
  const nlohmann::json b = summary(dir / "b");
  EXPECT_EQ(b["calibration"]["source"], "reused");
  EXPECT_EQ(b["materials"]["glass"]["youngs_modulus_micro"], a["materials"]["glass"]["youngs_modulus_micro"]);

  ASSERT_EQ(run(base + (dir / "c").string() + " --set packing.seed=2", out), 0) << out;
  const nlohmann::json c = summary(dir / "c");
  EXPECT_EQ(c["calibration"]["source"], "computed");
  EXPECT_EQ(c["calibration"]["not_reused_because"], "it was made on another packing");
}

TEST(AutoCalibration, MicroParametersAndAutoTogetherAreAnError) {
  const fs::path dir = fs::temp_directory_path() / "cobeam_auto_calibration_conflict";
  fs::remove_all(dir);
  fs::create_directories(dir);
  std::string text = kCase;
  text.replace(text.find("calibration = \"auto\""), 20, "calibration = \"auto\"\nradius_ratio = 0.5");
  std::ofstream(dir / "case.toml") << text;
  std::string out;
  EXPECT_EQ(run(std::string(COBEAM_BINARY) + " run " + (dir / "case.toml").string() + " --out " + (dir / "o").string(), out), 2);
  EXPECT_NE(out.find("materials.glass.radius_ratio"), std::string::npos) << out;
  EXPECT_NE(out.find("remove one of the two"), std::string::npos) << out;
}

// A conductivity target with calibration = "auto": lambda_mu found on the run's packing (after r_mu)
// and used by the run, its check meeting the target; a changed target recalibrates.
TEST(AutoCalibration, ConductivityTargetFindsLambdaMu) {
  const fs::path dir = fs::temp_directory_path() / "cobeam_auto_calibration_conductivity";
  fs::remove_all(dir);
  fs::create_directories(dir);
  std::string text = kCase;
  text.replace(text.find("calibration = \"auto\""), 20, "calibration = \"auto\"\nconductivity = 1.4\nspecific_heat = 800.0");
  std::ofstream(dir / "case.toml") << text;
  const std::string base = std::string(COBEAM_BINARY) + " run " + (dir / "case.toml").string() + " --quiet --out ";
  std::string out;
  ASSERT_EQ(run(base + (dir / "a").string(), out), 0) << out;
  const nlohmann::json a = summary(dir / "a");
  const auto& cal = a["calibration"]["materials"]["glass"];
  EXPECT_EQ(a["materials"]["glass"]["conductivity_micro"], cal["micro"]["conductivity"]);
  EXPECT_NEAR(cal["conductivity_check"]["conductivity"].get<double>(), 1.4, 1e-8 * 1.4);

  ASSERT_EQ(run(base + (dir / "b").string() + " --set materials.glass.conductivity=2.8", out), 0) << out;
  const nlohmann::json b = summary(dir / "b");
  EXPECT_EQ(b["calibration"]["not_reused_because"], "the conductivity target of 'glass' differs");
  // Linear in lambda_mu: twice the target, twice lambda_mu (to the solves' tolerance).
  EXPECT_NEAR(b["materials"]["glass"]["conductivity_micro"].get<double>(),
              2 * a["materials"]["glass"]["conductivity_micro"].get<double>(),
              1e-7 * a["materials"]["glass"]["conductivity_micro"].get<double>());
}

}  // namespace
