// End-to-end runs of the cobeam binary on examples/01_silica_cte: the CTE of a homogeneous sample
// (CTE within 1 % of alpha_mu and within 0.5 % of each other), the output files opened by real
// readers, and the exit code and messages for bad input.
#include <gtest/gtest.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>

#include <nlohmann/json.hpp>

#include "support/shell.hpp"

namespace {

namespace fs = std::filesystem;

using Result = cobeam::test::ShellResult;
using cobeam::test::shell;

fs::path fresh_dir(const std::string& name) {
  const fs::path d = fs::temp_directory_path() / ("cobeam_regression_" + name);
  fs::remove_all(d);
  return d;
}

const std::string kExample = std::string(COBEAM_SOURCE_DIR) + "/examples/01_silica_cte/case.toml";

TEST(SilicaExample, CteEqualsBondCteInEveryDirection) {
  const fs::path out = fresh_dir("silica");
  const Result r = shell(std::string(COBEAM_BINARY) + " run " + kExample + " --out " + out.string() + " --quiet");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  std::ifstream in(out / "summary.json");
  ASSERT_TRUE(in) << "no summary.json";
  const nlohmann::json s = nlohmann::json::parse(in);
  const double alpha = s["case"]["materials"]["silica"]["cte"].get<double>();
  const double cx = s["cte"]["x"], cy = s["cte"]["y"], cz = s["cte"]["z"];
  // Tolerances: 1 % of alpha_mu, 0.5 % between directions (the finite sample's scatter). The static answer is
  // exactly alpha_mu; what remains is the damped transient and the blocked layer's jitter.
  for (double c : {cx, cy, cz}) EXPECT_NEAR(c, alpha, 0.01 * alpha);
  const double hi = std::max({cx, cy, cz}), lo = std::min({cx, cy, cz});
  EXPECT_LT((hi - lo) / lo, 0.005);
  for (const char* key : {"dt", "steps", "wall_seconds", "version", "coordination"}) EXPECT_TRUE(s.contains(key)) << key;
  EXPECT_GT(s["counts"]["bonds"].get<int>(), 0);
  // Quasi-static at the end of the hold.
  EXPECT_LT(s["final"]["kinetic_energy"].get<double>(), 1e-4 * s["final"]["elastic_energy"].get<double>());

  const Result py = shell(std::string(COBEAM_PYTHON) + " " + COBEAM_SOURCE_DIR +
                          "/tests/regression/check_run_output.py " + out.string());
  EXPECT_EQ(py.exit_code, 0) << py.output;
}

// The same case with solver = static reaches the same equilibrium directly. The explicit
// run ends its hold with KE/E_el ~ 1e-10, so the two CTEs agree far below the 1 % criterion;
// measured 4e-8 relative, 1e-6 leaves a margin for the explicit run's transient remainder.
TEST(SilicaExample, StaticSolverAgreesWithExplicitRun) {
  const fs::path dyn = fresh_dir("silica_explicit"), stat = fresh_dir("silica_static");
  const std::string base = std::string(COBEAM_BINARY) + " run " + kExample + " --quiet --out ";
  const Result a = shell(base + dyn.string());
  ASSERT_EQ(a.exit_code, 0) << a.output;
  const Result b = shell(base + stat.string() + " --set solver=static");
  ASSERT_EQ(b.exit_code, 0) << b.output;
  const nlohmann::json e = nlohmann::json::parse(std::ifstream(dyn / "summary.json"));
  const nlohmann::json s = nlohmann::json::parse(std::ifstream(stat / "summary.json"));
  EXPECT_EQ(s["solver"], "static");
  EXPECT_TRUE(s["static"]["increments"][0]["residual"].get<double>() <= 1e-6);
  for (const char* k : {"x", "y", "z"})
    EXPECT_NEAR(s["cte"][k].get<double>(), e["cte"][k].get<double>(), 1e-6 * e["cte"][k].get<double>()) << k;
  const Result py = shell(std::string(COBEAM_PYTHON) + " " + COBEAM_SOURCE_DIR +
                          "/tests/regression/check_run_output.py " + stat.string());
  EXPECT_EQ(py.exit_code, 0) << py.output;
}

TEST(SilicaExample, InvalidCaseExitsWithCode2AndNoResult) {
  const fs::path dir = fresh_dir("invalid");
  fs::create_directories(dir);
  std::ifstream src(kExample);
  std::string text((std::istreambuf_iterator<char>(src)), std::istreambuf_iterator<char>());
  text.replace(text.find("radius_ratio = 0.722"), 20, "radius_ratio = 7.22");
  text.replace(text.find("[output]"), 8, "[output]\nvtu_evry = 3");
  std::ofstream(dir / "case.toml") << text;
  const Result r = shell(std::string(COBEAM_BINARY) + " run " + (dir / "case.toml").string() + " --out " +
                         (dir / "out").string());
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("materials.silica.radius_ratio"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("output.vtu_evry"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("(2 problems)"), std::string::npos) << r.output;
  EXPECT_FALSE(fs::exists(dir / "out" / "summary.json"));
}

TEST(SilicaExample, TimeStepAboveCriticalIsAnError) {
  // The example's critical estimate is about 5e-7 s; 1e-5 s is far above it.
  const fs::path out = fresh_dir("dt");
  const Result r = shell(std::string(COBEAM_BINARY) + " run " + kExample + " --out " + out.string() +
                         " --quiet --set dynamics.dt=1e-5");
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("exceeds the critical time step"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("allow_unstable_dt"), std::string::npos) << r.output;
  EXPECT_FALSE(fs::exists(out / "summary.json"));
}

}  // namespace
