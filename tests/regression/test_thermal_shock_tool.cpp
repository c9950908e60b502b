// examples/07_thermal_shock/plot_shock.py: its crack grouping on points placed here, and its
// Hasselman estimate for the example's own case against the formula written out here.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "support/shell.hpp"

namespace {

namespace fs = std::filesystem;

// Prints the sizes of the groups of (a line of 4 points 1 apart, a pair 1 apart, a lone point),
// linked below 1.5; then R and R / s*(Bi) for case.toml at sigma_f = 300 MPa, and Bi.
constexpr const char* kScript = R"(
import os, sys, tomllib
import numpy as np
example = os.path.join(sys.argv[1], "examples", "07_thermal_shock")
sys.path.insert(0, example)
import plot_shock
points = np.array([[0, 0, 0], [1, 0, 0], [2, 0, 0], [3, 0, 0], [10, 0, 0], [11, 0, 0], [20, 5, 0]], float)
print(*sorted(len(g) for g in plot_shock.cracks(points, 1.5)))
case = tomllib.load(open(os.path.join(example, "case.toml"), "rb"))
print(*plot_shock.hasselman(case, 300e6))
)";

TEST(ThermalShockTool, GroupsRemovalsIntoCracksAndGivesHasselmansEstimate) {
  const fs::path dir = fs::temp_directory_path() / "cobeam_thermal_shock_tool";
  fs::remove_all(dir);
  fs::create_directories(dir);
  const auto r = cobeam::test::python_check(dir, kScript, COBEAM_SOURCE_DIR);
  ASSERT_EQ(r.exit_code, 0) << r.output;
  std::istringstream in(r.output);
  int only = 0;
  double r_inf = 0, r_bi = 0, bi = 0;
  ASSERT_TRUE(in >> only >> r_inf >> r_bi >> bi) << r.output;
  EXPECT_EQ(only, 4) << "the line of four is a crack; the pair and the lone point are not (fewer than 3)";
  // The example's alumina: E = 370 GPa, nu = 0.22, alpha = 8e-6 /K, lambda = 30 W/(m K); h = 3e4
  // W/(m^2 K) on a half-thickness of 5 mm.
  const double expected_bi = 3e4 * 0.005 / 30.0, r_expected = 300e6 * (1 - 0.22) / (370e9 * 8e-6);
  const double s_star = 1 / (1.5 + 3.25 / expected_bi - 0.5 * std::exp(-16 / expected_bi));
  EXPECT_NEAR(bi, expected_bi, 1e-12);
  EXPECT_NEAR(r_inf, r_expected, 1e-9 * r_expected);
  EXPECT_NEAR(r_bi, r_expected / s_star, 1e-9 * r_expected);
}

}  // namespace
