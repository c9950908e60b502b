// `cobeam fem` against closed forms of a homogeneous cube under a uniform dT (quadratic
// tetrahedra represent these linear displacement fields exactly, so a coarse mesh is enough and
// the tolerances are the solver's round-off):
// - symmetric faces x = 0, y = 0, z = 0, the others free: free expansion, CTE = alpha on every
//   axis and no stress;
// - all six faces symmetric: no strain, sigma = -E alpha dT / (1 - 2 nu) on each axis.
// And a fibre composite with the fibre's CTE equal to the matrix's (c = 1): still a free
// expansion whatever the stiffness contrast; and a periodic laminate, whose effective CTEs have a
// closed form (its strain is piecewise uniform, which quadratic tetrahedra represent exactly).
#include <fmt/format.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>

#include <nlohmann/json.hpp>

#include "support/shell.hpp"

namespace {

namespace fs = std::filesystem;

constexpr const char* kCube = R"(title = "A homogeneous cube heated by 10 K"
solver = "static"
[packing]
source = "lubachevsky_stillinger"
box = [0.0, 0.0, 0.0, 0.1, 0.1, 0.1]
[packing.ls]
particles = 1000
[materials.alumina]
density = 3900.0
cte = 7.5e-6
youngs_modulus = 350e9
poisson_ratio = 0.22
youngs_modulus_micro = 3.2e12
radius_ratio = 0.5
[materials.metal]
density = 2700.0
cte = 7.5e-6
youngs_modulus = 69e9
poisson_ratio = 0.28
youngs_modulus_micro = 2.4e12
radius_ratio = 0.3
[phases]
default = "alumina"
[boundary.x_min]
type = "symmetric"
[boundary.y_min]
type = "symmetric"
[boundary.z_min]
type = "symmetric"
[temperature]
ramp_to = 10.0
ramp_time = 1e-3
[probes.centre]
position = [0.05, 0.05, 0.05]
radius = 2.0
)";

nlohmann::json fem(const std::string& name, const std::string& text, const std::string& sets) {
  const fs::path dir = fs::temp_directory_path() / name;
  fs::remove_all(dir);
  fs::create_directories(dir);
  std::ofstream(dir / "case.toml") << text;
  const auto r = cobeam::test::shell(fmt::format("{} fem {} --out {} --quiet --mesh-size 0.034 {}", COBEAM_BINARY,
                                                 (dir / "case.toml").string(), (dir / "out").string(), sets));
  EXPECT_EQ(r.exit_code, 0) << r.output;
  std::ifstream in(dir / "out" / "summary.json");
  return in ? nlohmann::json::parse(in) : nlohmann::json{};
}

TEST(FemCommand, FreeCubeExpandsByAlphaWithoutStress) {
  const nlohmann::json j = fem("cobeam_fem_free", kCube, "");
  ASSERT_TRUE(j.contains("cte")) << j.dump();
  for (const char* axis : {"x", "y", "z"}) EXPECT_NEAR(j["cte"][axis].get<double>(), 7.5e-6, 1e-9 * 7.5e-6) << axis;
  const double scale = 350e9 * 7.5e-6 * 10;  // 26 MPa: the stress a held cube would carry
  EXPECT_NEAR(j["probes"]["centre"]["trace"].get<double>(), 0.0, 1e-8 * scale);
  EXPECT_GT(j["probes"]["centre"]["elements"].get<int>(), 0);
}

// Read as a DEM run reads its own (the mean displacement on the planes of a compared run's face
// layers, here a stand-in run folder with only the keys --compare reads): a free expansion is
// uniform, so every pair of planes gives alpha, to the 7 digits CalculiX prints each nodal
// displacement with (the planes cut elements between nodes of generic coordinates).
TEST(FemCommand, FreeCubeReadOnADemRunsGaugePlanesExpandsByAlpha) {
  const fs::path dem = fs::temp_directory_path() / "cobeam_fem_gauge_dem";
  fs::remove_all(dem);
  fs::create_directories(dem);
  const nlohmann::json summary = {{"mean_radius", 0.004},
                                  {"gauge_length", {{"x", 0.093}, {"y", 0.0851}, {"z", 0.0777}}},
                                  {"cte", {{"x", 7.5e-6}, {"y", 7.5e-6}, {"z", 7.5e-6}}}};
  std::ofstream(dem / "summary.json") << summary.dump();
  const nlohmann::json j = fem("cobeam_fem_gauge", kCube, "--compare " + dem.string());
  ASSERT_TRUE(j.contains("at_gauge")) << j.dump();
  EXPECT_EQ(j["at_gauge"]["gauge_length"], nlohmann::json({0.093, 0.0851, 0.0777}));
  for (const char* axis : {"x", "y", "z"})
    EXPECT_NEAR(j["at_gauge"]["cte"][axis].get<double>(), 7.5e-6, 1e-6 * 7.5e-6) << axis;
  EXPECT_NEAR(j["compare"]["cte_x"]["relative"].get<double>(), 0.0, 1e-9);
}

// Refinement stops once two refinements in a row change the values by less than the tolerance:
// for the free cube, exact at any mesh, at the third level of four (its zero stress compared on
// 1e-6 of E alpha dT).
TEST(FemCommand, RefinementStopsWhenTheValuesSettle) {
  const nlohmann::json j = fem("cobeam_fem_refine", kCube, "--refine 4");
  ASSERT_TRUE(j.contains("refinement")) << j.dump();
  EXPECT_TRUE(j["refinement"]["converged"].get<bool>());
  ASSERT_EQ(j["refinement"]["levels"].size(), 3u);
  for (int k : {1, 2}) {
    EXPECT_LT(j["refinement"]["levels"][k]["change_from_previous"].get<double>(), 1e-6) << k;
    EXPECT_GT(j["refinement"]["levels"][k]["mesh"]["elements"].get<int>(),
              j["refinement"]["levels"][k - 1]["mesh"]["elements"].get<int>()) << k;
  }
  EXPECT_EQ(j["mesh"], j["refinement"]["levels"][2]["mesh"]);
}

TEST(FemCommand, HeldCubeCarriesMinusEAlphaDTOverOneMinusTwoNu) {
  std::string sets;
  for (const char* face : {"x_max", "y_max", "z_max"}) sets += fmt::format(" --set boundary.{}.type='\"symmetric\"'", face);
  const nlohmann::json j = fem("cobeam_fem_held", kCube, sets);
  ASSERT_TRUE(j.contains("probes")) << j.dump();
  const double sigma = -350e9 * 7.5e-6 * 10 / (1 - 2 * 0.22);
  EXPECT_NEAR(j["probes"]["centre"]["trace"].get<double>(), 3 * sigma, 1e-8 * std::abs(3 * sigma));
  for (const char* c : {"xx", "yy", "zz"})
    EXPECT_NEAR(j["probes"]["centre"]["tensor"][c].get<double>(), sigma, 1e-8 * std::abs(sigma)) << c;
  EXPECT_NEAR(j["probes"]["centre"]["tensor"]["xy"].get<double>(), 0.0, 1e-8 * std::abs(sigma));
}

TEST(FemCommand, FibreOfTheMatrixCteExpandsFreelyWhateverItsStiffness) {
  const std::string text = std::string(kCube) + R"([[phases.inclusions]]
material = "metal"
shape = "cylinder"
centre = [0.05, 0.05, 0.05]
axis = [1.0, 0.0, 0.0]
radius = 0.025
)";
  const nlohmann::json j = fem("cobeam_fem_fibre", text, "");
  ASSERT_TRUE(j.contains("cte_axial_relative")) << j.dump();
  EXPECT_EQ(j["axial_axis"], "x");
  EXPECT_NEAR(j["cte_axial_relative"].get<double>(), 1.0, 1e-9);
  EXPECT_NEAR(j["cte_transverse_relative"].get<double>(), 1.0, 1e-9);
  EXPECT_NEAR(j["probes"]["centre"]["trace"].get<double>(), 0.0, 1e-8 * 350e9 * 7.5e-6 * 10);
}

// A periodic cell of two layers (docs/theory/periodic_cell.md; cobeam fem solves it through its
// mirror planes: the near faces symmetric, the far ones plane and free of net force). Alumina
// around a metal layer 0.025 < z < 0.075, so f = 1/2. Laminate theory, phases i, M_i = E_i /
// (1 - nu_i): the in-plane strain is shared and the in-plane stresses average to zero, so
// e_p = dT sum f_i M_i alpha_i / sum f_i M_i; sigma_z = 0, so each layer's through-thickness
// strain is alpha_i dT - 2 nu_i / (1 - nu_i) (e_p - alpha_i dT), averaged over f_i. Tolerance:
// CalculiX's 7 printed digits.
TEST(FemCommand, PeriodicLaminateHasTheLaminateCtes) {
  std::string text = kCube;
  text = text.substr(0, text.find("[boundary.x_min]"));
  text.replace(text.find("cte = 7.5e-6\nyoungs_modulus = 69e9"), 12, "cte = 2.25e-5");
  text.replace(text.find("[packing]\n"), 10, "[packing]\nperiodic = \"xyz\"\n");
  text += R"([temperature]
ramp_to = 10.0
ramp_time = 1e-3
[[phases.inclusions]]
material = "metal"
shape = "box"
box = [0.0, 0.0, 0.025, 0.1, 0.1, 0.075]
)";
  const nlohmann::json j = fem("cobeam_fem_laminate", text, "");
  ASSERT_TRUE(j.contains("cte")) << j.dump();
  const double e[2] = {350e9, 69e9}, nu[2] = {0.22, 0.28}, alpha[2] = {7.5e-6, 2.25e-5};
  double num = 0, den = 0;
  for (int i = 0; i < 2; ++i) num += 0.5 * e[i] / (1 - nu[i]) * alpha[i], den += 0.5 * e[i] / (1 - nu[i]);
  const double in_plane = num / den;
  double through = 0;
  for (int i = 0; i < 2; ++i) through += 0.5 * (alpha[i] - 2 * nu[i] / (1 - nu[i]) * (in_plane - alpha[i]));
  EXPECT_NEAR(j["cte"]["x"].get<double>() / in_plane, 1.0, 1e-6);
  EXPECT_NEAR(j["cte"]["y"].get<double>() / in_plane, 1.0, 1e-6);
  EXPECT_NEAR(j["cte"]["z"].get<double>() / through, 1.0, 1e-6);
}

}  // namespace
