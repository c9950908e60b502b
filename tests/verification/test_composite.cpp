// The composite pipeline (phases from geometry, mixed bonds, probes, axial/transverse CTE) on a
// small cylinder composite whose two phases have different stiffness but the same CTE (c = 1).
// Then the homothety x -> (1 + alpha dT) x is still an exact equilibrium (every bond's free length
// grows by the same factor, docs/theory/thermal_expansion.md), so the analytic answer is: zero stress in every
// particle and CTE = alpha_m on every axis, whatever the stiffness contrast.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <vector>
#include <string>

#include "cobeam/io/case_reader.hpp"
#include "cobeam/io/summary_json.hpp"
#include "cobeam/sim/simulation.hpp"

namespace {

namespace fs = std::filesystem;

std::string composite_case(const std::string& boundary) {
  return R"(
[packing]
source = "lubachevsky_stillinger"
box = [0.0, 0.0, 0.0, 0.1, 0.1, 0.1]
[packing.ls]
particles = 1500
[bonding]
coordination = 6.2
[materials.matrix]
density = 3900.0
cte = 7.5e-6
youngs_modulus = 350e9
poisson_ratio = 0.22
youngs_modulus_micro = 2.0e12
radius_ratio = 0.57
[materials.fibre]
density = 2700.0
cte = 7.5e-6
youngs_modulus = 69e9
poisson_ratio = 0.28
youngs_modulus_micro = 2.4e12
radius_ratio = 0.29
[phases]
default = "matrix"
[[phases.inclusions]]
material = "fibre"
shape = "cylinder"
centre = [0.05, 0.05, 0.05]
axis = [1.0, 0.0, 0.0]
radius = 0.025
[probes.centre]
position = [0.05, 0.05, 0.05]
[dynamics]
duration = 5e-4
[temperature]
ramp_to = 10.0
ramp_time = 1.5e-4
[output]
progress = false
[output.slice]
normal = "x"
)" + boundary;
}

nlohmann::json run(const std::string& name, const std::string& boundary) {
  const fs::path out = fs::temp_directory_path() / ("cobeam_composite_" + name);
  fs::remove_all(out);
  const auto rc = cobeam::io::read_run_case_string(composite_case(boundary), name + ".toml");
  cobeam::RunContext context;
  context.out_dir = out, context.resolved_case = rc.config.resolved();
  return cobeam::io::summary_json(cobeam::run_simulation(rc.settings, context));
}

TEST(Composite, EqualCtesGiveZeroStressAndMatrixCteInAFreeBody) {
  const nlohmann::json s = run("free", "");
  const double alpha = 7.5e-6;
  // Phase fractions: the geometric one is pi/16; by particle volume it differs by the discreteness
  // of the interface (about one particle layer: 2 pi r D / L^2 of 6.5 mm particles is ~10 %).
  EXPECT_DOUBLE_EQ(s["phases"]["fibre"]["geometric_volume_fraction"].get<double>(), 3.14159265358979323846 / 16);
  EXPECT_NEAR(s["phases"]["fibre"]["volume_fraction"].get<double>(), 0.196, 0.03);
  EXPECT_EQ(s["axial_axis"], "x");
  // The relaxed free body: CTE = alpha in each direction. Local damping does not conserve momentum,
  // so the free body picks up a small rigid motion during the ramp that enters the face means
  // (measured: 1.4e-4 alpha); 1e-3 alpha is ten times the measured error and 100 times below the
  // c = 3 effect (CTE 1.2 alpha).
  for (const char* k : {"cte_axial", "cte_transverse"}) EXPECT_NEAR(s[k].get<double>(), alpha, 1e-3 * alpha) << k;
  // Zero stress: compare with the stress scale of a c = 3 case, E_m alpha_m (c - 1) dT = 52 MPa.
  // Measured: 5e-3 Pa, the remainder of the transient.
  EXPECT_LT(std::abs(s["probes"]["centre"]["trace"].get<double>()), 1e-6 * 52e6);
  EXPECT_LT(s["probes"]["centre"]["von_mises"].get<double>(), 1e-6 * 52e6);
  EXPECT_GT(s["probes"]["centre"]["particles"].get<int>(), 20);

  // The slab: one file per VTU frame (first and last), holding exactly the particles whose initial
  // centre is within half a thickness of x = L/2, with both phases present.
  const fs::path slice = fs::temp_directory_path() / "cobeam_composite_free" / "slices" / "slice_000001.csv";
  std::ifstream in(slice);
  ASSERT_TRUE(in) << slice;
  std::string line;
  std::getline(in, line);
  EXPECT_EQ(line.rfind("# slice normal x at 0.05 m", 0), 0u) << line;
  std::getline(in, line);
  EXPECT_EQ(line.rfind("id,u_m,v_m,x_m,", 0), 0u) << line;
  const double half = 0.5 * s["slice"]["thickness"].get<double>();
  int rows = 0, fibre = 0;
  while (std::getline(in, line)) {
    std::stringstream ss(line);
    std::vector<double> v;
    for (std::string cell; std::getline(ss, cell, ',');) v.push_back(std::stod(cell));
    ASSERT_EQ(v.size(), 19u);
    EXPECT_LT(std::abs(v[3] - 0.05), half + 1e-6);  // current x within the slab (displacements ~1e-6 m)
    EXPECT_EQ(v[18], 10.0);                          // the last frame's temperature change, uniform
    fibre += v[7] == 1 ? 1 : 0;
    ++rows;
  }
  EXPECT_GT(rows, 50);
  EXPECT_GT(fibre, 5);
}

}  // namespace
