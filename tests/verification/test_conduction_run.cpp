// temperature.source = "conduction" through a whole run, against the exact solution of its
// network: a bar of 40 x 2 x 2 simple-cubic spheres held at dT = 10 K on x = 0, every other face
// insulated. Each layer is then one node of a chain with rate nu = G / C, and the semi-discrete
// heat equation with a held end has the closed form (images about the held node, the lattice
// Green's function e^{-2 nu t} I_m(2 nu t)):
//   T_k(t) = dT (1 - e^{-2 nu t} sum_{m=-k}^{k-1} I_m(2 nu t)).
// G = lambda_mu pi a^2 / (2R) and C = c_p rho (2R)^3 (the particle mass with the packing-fraction
// correction: phi = pi/6 on this lattice) are written out here from the case's values.
#include <fmt/format.h>
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <array>
#include <fstream>
#include <numbers>
#include <sstream>
#include <string>
#include <utility>

#include "support/quench_case.hpp"
#include "support/shell.hpp"

namespace {

namespace fs = std::filesystem;

struct CaseRun {
  cobeam::test::ShellResult run, read;  // `cobeam run`, then the script reading its folder
};

// In a fresh folder temp/NAME: the case written out, `cobeam run` into NAME/run, and the Python
// `script` on that run folder (only when the run succeeded).
CaseRun run_and_read(const std::string& name, const std::string& case_text, const char* script) {
  const fs::path dir = fs::temp_directory_path() / name;
  fs::remove_all(dir);
  fs::create_directories(dir);
  std::ofstream(dir / "case.toml") << case_text;
  CaseRun r;
  r.run = cobeam::test::shell(
      fmt::format("{} run {} --out {} --quiet", COBEAM_BINARY, (dir / "case.toml").string(), (dir / "run").string()));
  if (r.run.exit_code == 0) r.read = cobeam::test::python_check(dir, script, dir / "run");
  return r;
}

constexpr const char* kCase = R"(title = "Heat conduction along a bar held hot at x = 0"
[packing]
source = "lattice"
lattice = "simple_cubic"
box = [0.0, 0.0, 0.0, 0.08, 0.004, 0.004]
sites_per_edge = 40
[bonding]
gap_tolerance = 0.001
[materials.bar]
density = 2200.0
youngs_modulus_micro = 220e9
radius_ratio = 0.722
cte = 2.25e-5
conductivity_micro = 1e4
specific_heat = 100.0
[phases]
default = "bar"
[dynamics]
steps = 20000
[temperature]
source = "conduction"
[temperature.faces.x_min]
type = "temperature"
temperature = 10.0
)";

// Prints "time" then "layer dT" for every particle of the last frame (layer from the initial x).
constexpr const char* kRead = R"(
import json, os, sys
import meshio
run = sys.argv[1]
print(json.load(open(run + "/summary.json"))["simulated_time"])
m = meshio.read(run + "/vtu/" + sorted(os.listdir(run + "/vtu"))[-1])
x0 = m.points[:, 0] - m.point_data["displacement"][:, 0]
for x, t in zip(x0, m.point_data["temperature_change"]):
    print(round((x - 1e-3) / 2e-3), repr(float(t)))
)";

TEST(ConductionRun, HeldEndOfABarFollowsTheExactChainSolution) {
  const auto [run, read] = run_and_read("cobeam_conduction_bar", kCase, kRead);
  ASSERT_EQ(run.exit_code, 0) << run.output;
  ASSERT_EQ(read.exit_code, 0) << read.output;

  const double R = 1e-3, a = 0.722 * R, dT = 10.0;
  const double G = 1e4 * std::numbers::pi * a * a / (2 * R), C = 100.0 * 2200.0 * std::pow(2 * R, 3);
  std::istringstream lines(read.output);
  double time = 0;
  lines >> time;
  const double z = 2 * G / C * time;
  ASSERT_GT(z, 20.0) << "the heat must have reached several layers in";
  // Forward Euler at the mechanical step: its error is below (nu dt / 2) dT over the run, nu dt =
  // G dt / C = 5.6e-4 here, so 3e-3 K.
  int layer = 0, particles = 0;
  double value = 0, deepest = 0;
  while (lines >> layer >> value) {
    double sum = 0;
    for (int m = -layer; m < layer; ++m) sum += std::cyl_bessel_i(std::abs(m), z) * std::exp(-z);
    const double exact = dT * (1 - sum);
    EXPECT_NEAR(value, exact, 3e-3) << "layer " << layer;
    if (layer == 6) deepest = value;
    ++particles;
  }
  EXPECT_EQ(particles, 160);
  EXPECT_GT(deepest, 1.0) << "layer 6 has warmed: the comparison is not of zeros";
}

}  // namespace

namespace {

namespace fs = std::filesystem;

// The quench of tests/support/quench_case.hpp, heated by a flux on y_max and held at +20 K on
// z_min, with or without RDEF removals.
std::string heat_case(bool removals, bool implicit = false) {
  std::string text = cobeam::test::quench_case() + R"([temperature.faces.y_max]
type = "flux"
flux = 2e7
[temperature.faces.z_min]
type = "temperature"
temperature = 20.0
[output]
series_every = 50
)";
  if (removals) text += cobeam::test::quench_removals();
  const std::string source = "source = \"conduction\"";
  if (implicit) text.replace(text.find(source), source.size(), source + "\nintegration = \"implicit\"");
  return text;
}

// Prints, per row of series.csv, the time, the flux face's heat, the others' heat, stored,
// removed and the balance error.
constexpr const char* kSeries = R"(
import csv, sys
rows = list(csv.DictReader(open(sys.argv[1] + "/series.csv")))
faces = ["x_min", "x_max", "y_min", "y_max", "z_min", "z_max"]
for r in rows:
    print(r["time_s"], r["heat_y_max_J"], r["heat_x_min_J"], r["heat_z_min_J"],
          sum(abs(float(r[f"heat_{f}_J"])) for f in faces), r["stored_heat_J"], r["removed_heat_J"],
          r["heat_balance_error_J"], r.get("removed_particles", 0))
)";

// The books close at every row: the heat through the faces equals the stored heat plus what left
// with removed particles, to round-off (the bonds only exchange heat). The flux face takes in
// exactly q A t (its area shared among its particles, none removed without damage), the
// convective face gives heat to the cold fluid, the held face takes heat in to stay at +20 K.
// Backward Euler (integration = "implicit") books the same way; its balance holds to the
// conjugate gradients' tolerance (1e-13 of the right-hand side each step): 1e-10 of the heat moved.
TEST(ConductionRun, HeatBooksCloseAndTheFluxFaceTakesInQAT) {
  for (const auto& [removals, implicit] : {std::pair{false, false}, std::pair{true, false}, std::pair{false, true}}) {
    const auto [run, read] = run_and_read(fmt::format("cobeam_heat_books_{}_{}", removals, implicit),
                                          heat_case(removals, implicit), kSeries);
    ASSERT_EQ(run.exit_code, 0) << run.output;
    ASSERT_EQ(read.exit_code, 0) << read.output;
    std::istringstream lines(read.output);
    double t, flux_face, convective, held, total, stored, removed, error, removed_particles;
    int rows = 0;
    while (lines >> t >> flux_face >> convective >> held >> total >> stored >> removed >> error >> removed_particles) {
      ++rows;
      // 1e-12 of the heat moved: the books are sums of the same products, in another order.
      EXPECT_LE(std::abs(error), (implicit ? 1e-10 : 1e-12) * total + 1e-300)
          << "t = " << t << (removals ? " (removals)" : "") << (implicit ? " (implicit)" : "");
      if (!removals) {
        // 1e-9: series.csv prints 10 significant digits (of the heat and of the time).
        EXPECT_NEAR(flux_face, 2e7 * 0.02 * 0.02 * t, 1e-9 * 2e7 * 0.02 * 0.02 * t + 1e-300) << t;
      }
      if (t > 0) {
        EXPECT_LT(convective, 0.0) << t;
        EXPECT_GT(held, 0.0) << t;
      }
    }
    EXPECT_EQ(rows, 31);
    if (removals) {
      EXPECT_GT(removed_particles, 0) << "the quench must remove particles";
      EXPECT_NE(removed, 0.0) << "removed particles take heat with them";
    }
  }
}

}  // namespace

namespace {

namespace fs = std::filesystem;

// A cube of side 0.04 m, n^3 simple-cubic spheres (d = 2R = 0.04 / n), cooled for 2.4 ms by
// convection on all six faces at Biot number 1 (h = lambda_eff / L, L = 0.02 m the half-side; the
// lattice's lambda_eff = G / d = lambda_mu pi r_mu^2 / 4 and its diffusivity do not depend on n).
constexpr double kCubeSide = 0.04, kCubeLambda = 2690.0, kCubeHeat = 10.0, kCubeDensity = 2200.0;
constexpr double kCubeRatio = 0.722, kFluid = -10.0, kCubeTime = 2.4e-3;

double cube_radius(int n) { return kCubeSide / (2 * n); }
double cube_conductance(int n) {  // G of one bond, W/K
  const double a = kCubeRatio * cube_radius(n);
  return kCubeLambda * std::numbers::pi * a * a / (2 * cube_radius(n));
}
double cube_capacity(int n) { return kCubeHeat * kCubeDensity * std::pow(2 * cube_radius(n), 3); }  // J/K
double cube_lambda_effective() { return kCubeLambda * std::numbers::pi * kCubeRatio * kCubeRatio / 4; }
double cube_h() { return cube_lambda_effective() / (kCubeSide / 2); }

std::string cube_case(int n) {
  std::string text = fmt::format(R"(title = "A cube cooled by convection at Biot number 1"
[packing]
source = "lattice"
lattice = "simple_cubic"
box = [0.0, 0.0, 0.0, {L}, {L}, {L}]
sites_per_edge = {n}
[bonding]
gap_tolerance = 0.001
[materials.block]
density = {rho}
youngs_modulus_micro = 220e9
radius_ratio = {ratio}
cte = 2.25e-5
conductivity_micro = {lambda}
specific_heat = {c}
[phases]
default = "block"
[dynamics]
duration = {time}
[temperature]
source = "conduction"
)",
                                 fmt::arg("L", kCubeSide), fmt::arg("n", n), fmt::arg("rho", kCubeDensity),
                                 fmt::arg("ratio", kCubeRatio), fmt::arg("lambda", kCubeLambda),
                                 fmt::arg("c", kCubeHeat), fmt::arg("time", kCubeTime));
  for (auto face : {"x_min", "x_max", "y_min", "y_max", "z_min", "z_max"})
    text += fmt::format("[temperature.faces.{}]\ntype = \"convection\"\nh = {:.17g}\nambient = {}\n", face, cube_h(),
                        kFluid);
  return text;
}

// Prints the time, the step count, then "i j k dT" per particle of the last frame (lattice indices).
constexpr const char* kCubeRead = R"(
import json, os, sys
import meshio
run = sys.argv[1]
s = json.load(open(run + "/summary.json"))
print(s["simulated_time"], s["steps"])
m = meshio.read(run + "/vtu/" + sorted(os.listdir(run + "/vtu"))[-1])
x0 = m.points - m.point_data["displacement"]
for x, r, t in zip(x0, m.point_data["radius"], m.point_data["temperature_change"]):
    print(*(round((c - r) / (2 * r)) for c in x), repr(float(t)))
)";

struct CubeRun {
  double time = 0;
  std::int64_t steps = 0;
  std::vector<std::array<int, 3>> index;
  std::vector<double> temperature;
};

CubeRun run_cube(int n) {
  CubeRun out;
  const auto [run, read] = run_and_read(fmt::format("cobeam_conduction_cube_{}", n), cube_case(n), kCubeRead);
  EXPECT_EQ(run.exit_code, 0) << run.output;
  EXPECT_EQ(read.exit_code, 0) << read.output;
  std::istringstream lines(read.output);
  lines >> out.time >> out.steps;
  std::array<int, 3> ijk{};
  double T = 0;
  while (lines >> ijk[0] >> ijk[1] >> ijk[2] >> T) out.index.push_back(ijk), out.temperature.push_back(T);
  EXPECT_EQ(out.index.size(), static_cast<std::size_t>(n) * n * n);
  return out;
}

// The cube's network written out as a stencil: n^3 nodes of capacity C, bonds G to the axis
// neighbours, and each face node exchanging h d^2 with the fluid per face it lies on. Returns
// u = T - T_fluid (index (i n + j) n + k) after `steps` forward-Euler steps of length dt from u = 1.
std::vector<double> cube_euler(int n, double G, double C, double hA, double dt, std::int64_t steps) {
  const auto at = [n](int i, int j, int k) { return static_cast<std::size_t>((i * n + j) * n + k); };
  const std::array<std::array<int, 3>, 6> neighbours{{{1, 0, 0}, {-1, 0, 0}, {0, 1, 0}, {0, -1, 0}, {0, 0, 1}, {0, 0, -1}}};
  std::vector<double> u(static_cast<std::size_t>(n) * n * n, 1.0), next(u.size());
  for (std::int64_t s = 0; s < steps; ++s) {
    for (int i = 0; i < n; ++i)
      for (int j = 0; j < n; ++j)
        for (int k = 0; k < n; ++k) {
          const double own = u[at(i, j, k)];
          double q = 0;
          for (const auto& [di, dj, dk] : neighbours) {
            const int a = i + di, b = j + dj, c = k + dk;
            if (a < 0 || a >= n || b < 0 || b >= n || c < 0 || c >= n)
              q -= hA * own;  // a face of the cube: the fluid
            else
              q += G * (u[at(a, b, c)] - own);
          }
          next[at(i, j, k)] = own + dt * q / C;
        }
    u.swap(next);
  }
  return u;
}

// The plane wall of half-thickness L with convection Bi on both faces (Carslaw and Jaeger):
// theta / theta_0 = sum_n C_n exp(-zeta_n^2 Fo) cos(zeta_n x / L), zeta tan zeta = Bi,
// C_n = 4 sin zeta_n / (2 zeta_n + sin 2 zeta_n), x from the mid-plane.
double plane_wall(double Bi, double Fo, double x_over_L) {
  double sum = 0;
  for (int n = 0; n < 200; ++n) {
    double lo = n * std::numbers::pi + 1e-12, hi = n * std::numbers::pi + std::numbers::pi / 2 - 1e-12;
    for (int it = 0; it < 200; ++it) {
      const double mid = 0.5 * (lo + hi);
      (mid * std::tan(mid) < Bi ? lo : hi) = mid;
    }
    const double z = 0.5 * (lo + hi);
    sum += 4 * std::sin(z) / (2 * z + std::sin(2 * z)) * std::exp(-z * z * Fo) * std::cos(z * x_over_L);
  }
  return sum;
}

// The largest difference of a run to the continuum, the product of three plane walls at Bi = 1.
double worst_to_continuum(const CubeRun& r, int n) {
  const double L = kCubeSide / 2, d = 2 * cube_radius(n);
  const double Fo = cube_lambda_effective() / (kCubeHeat * kCubeDensity) * r.time / (L * L);
  EXPECT_GT(Fo, 0.2) << "the cube must have cooled well inside";
  std::vector<double> wall(static_cast<std::size_t>(n));
  for (int k = 0; k < n; ++k) wall[static_cast<std::size_t>(k)] = plane_wall(1.0, Fo, ((k + 0.5) * d - L) / L);
  double worst = 0;
  for (std::size_t p = 0; p < r.index.size(); ++p) {
    const auto& [i, j, k] = r.index[p];
    const double continuum = kFluid - kFluid * wall[static_cast<std::size_t>(i)] * wall[static_cast<std::size_t>(j)] *
                                          wall[static_cast<std::size_t>(k)];
    worst = std::max(worst, std::abs(r.temperature[p] - continuum));
  }
  return worst;
}

// (1) A run against the forward-Euler solution of its network written out here as a stencil (a
// face particle's share of the face is d^2; a corner's convection is the sum of its faces'), to
// round-off. (2) Against the continuum, the product of three plane walls (Carslaw and Jaeger), at
// two resolutions: the network puts a face's exchange at the centres of its surface layer, d/2
// inside the face, which is first order in d/L, so the difference must fall about as d from
// n = 10 to n = 20 (to at most 0.6 of it) and be a couple of per cent of the initial difference
// at n = 20 (d/L = 0.1).
TEST(ConductionRun, CubeCooledByConvectionAtBiotOne) {
  const CubeRun coarse = run_cube(10);
  const std::vector<double> stencil = cube_euler(10, cube_conductance(10), cube_capacity(10),
                                                 cube_h() * std::pow(2 * cube_radius(10), 2),
                                                 coarse.time / static_cast<double>(coarse.steps), coarse.steps);
  for (std::size_t p = 0; p < coarse.index.size(); ++p) {
    const auto& [i, j, k] = coarse.index[p];
    // 1e-9: the same sums in another order, over the run's steps.
    EXPECT_NEAR(coarse.temperature[p], kFluid - kFluid * stencil[static_cast<std::size_t>((i * 10 + j) * 10 + k)],
                1e-9 * std::abs(kFluid))
        << i << " " << j << " " << k;
  }
  const CubeRun fine = run_cube(20);
  const double e10 = worst_to_continuum(coarse, 10), e20 = worst_to_continuum(fine, 20);
  std::printf("largest difference to the continuum: %.4f K at n = 10, %.4f K at n = 20\n", e10, e20);
  EXPECT_LT(e20, 0.6 * e10);
  EXPECT_LT(e20, 0.02 * std::abs(kFluid));
}

}  // namespace

namespace {

// temperature.initial_by_material: a fibre starting 120 K hotter than its matrix, every face
// insulated. The heat stays in the body, so the field settles to the capacity-weighted mean of the
// initial one, sum C_i T0_i / sum C_i with C_i proportional to c_p rho R_i^3 (the packing-fraction
// factor is common). Run for about 20 diffusion times of the cube: the slowest mode has decayed to
// round-off, so 1e-9 K for both the spread and the mean (measured 2e-13).
constexpr const char* kPhaseCase = R"(title = "Two materials starting at different temperatures, insulated"
[packing]
source = "jittered"
box = [0.0, 0.0, 0.0, 0.02, 0.02, 0.02]
sites_per_edge = 10
[materials.matrix]
density = 3900.0
youngs_modulus_micro = 3.2e12
radius_ratio = 0.5
cte = 7.5e-6
conductivity_micro = 2000.0
specific_heat = 2.0
[materials.fibre]
density = 2700.0
youngs_modulus_micro = 2.4e12
radius_ratio = 0.3
cte = 2.25e-5
conductivity_micro = 5000.0
specific_heat = 3.0
[phases]
default = "matrix"
[[phases.inclusions]]
material = "fibre"
shape = "cylinder"
centre = [0.01, 0.01, 0.01]
axis = [1.0, 0.0, 0.0]
radius = 0.005
[dynamics]
duration = 0.05
density_scale = 1e4
[dynamics.damping]
kind = "local"
coefficient = 0.3
[temperature]
source = "conduction"
initial = -20.0
[temperature.initial_by_material]
fibre = 100.0
)";

// Prints the weighted mean of the first frame's field, the last frame's min and max, and the first
// frame's lowest fibre and highest matrix value.
constexpr const char* kPhaseRead = R"(
import json, os, sys
import numpy as np, meshio
run = sys.argv[1]
s = json.load(open(run + "/summary.json"))
names = sorted(s["phases"], key=lambda n: s["phases"][n]["index"])
frames = sorted(os.listdir(run + "/vtu"))
first, last = meshio.read(run + "/vtu/" + frames[0]), meshio.read(run + "/vtu/" + frames[-1])
phase = first.point_data["phase"].astype(int)
mat = [s["materials"][n] for n in names]
weight = np.array([mat[k]["specific_heat"] * mat[k]["density"] for k in phase]) * first.point_data["radius"] ** 3
T0, T1 = first.point_data["temperature_change"], last.point_data["temperature_change"]
print(repr(np.sum(weight * T0) / np.sum(weight)), repr(T1.min()), repr(T1.max()), T0[phase == 1].min(), T0[phase == 0].max())
)";

TEST(ConductionRun, InitialFieldPerMaterialSettlesToTheCapacityWeightedMean) {
  const auto [run, read] = run_and_read("cobeam_conduction_initial_phase", kPhaseCase, kPhaseRead);
  ASSERT_EQ(run.exit_code, 0) << run.output;
  ASSERT_EQ(read.exit_code, 0) << read.output;
  std::istringstream in(read.output);
  double mean = 0, low = 0, high = 0, fibre_start = 0, matrix_start = 0;
  ASSERT_TRUE(in >> mean >> low >> high >> fibre_start >> matrix_start) << read.output;
  EXPECT_EQ(fibre_start, 100.0);
  EXPECT_EQ(matrix_start, -20.0);
  EXPECT_NEAR(low, mean, 1e-9);
  EXPECT_NEAR(high, mean, 1e-9);
  EXPECT_GT(mean, 0.0) << "the fibre's heat reached the matrix";
}

TEST(ConductionRun, InitialFieldOfAnUnknownMaterialIsAnError) {
  std::string text = kPhaseCase;
  text.replace(text.find("fibre = 100.0"), 13, "fiber = 100.0");
  const auto [run, read] = run_and_read("cobeam_conduction_initial_unknown", text, kPhaseRead);
  EXPECT_EQ(run.exit_code, 2) << run.output;
  EXPECT_NE(run.output.find("temperature.initial_by_material.fiber"), std::string::npos) << run.output;
  EXPECT_NE(run.output.find("no material named 'fiber'"), std::string::npos) << run.output;
}

}  // namespace

namespace {

// A static run of a conducting field must say when its last increment is (the field never
// settles); implicit_step belongs to integration = "implicit". Both are input errors, named.
TEST(ConductionRun, StaticWithoutLoadTimeAndAnExplicitImplicitStepAreErrors) {
  std::string text = "solver = \"static\"\n" + cobeam::test::quench_case();
  const std::string source = "source = \"conduction\"";
  text.replace(text.find(source), source.size(), source + "\nimplicit_step = 1e-3");
  const auto [run, read] = run_and_read("cobeam_conduction_static_errors", text, "");
  EXPECT_EQ(run.exit_code, 2) << run.output;
  EXPECT_NE(run.output.find("static.load_time"), std::string::npos) << run.output;
  EXPECT_NE(run.output.find("implicit_step is the step of integration = \"implicit\""), std::string::npos)
      << run.output;
}

}  // namespace
