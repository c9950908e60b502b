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
#include <fstream>
#include <numbers>
#include <sstream>
#include <string>

#include "support/quench_case.hpp"
#include "support/shell.hpp"

namespace {

namespace fs = std::filesystem;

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
  const fs::path dir = fs::temp_directory_path() / "cobeam_conduction_bar";
  fs::remove_all(dir);
  fs::create_directories(dir);
  std::ofstream(dir / "bar.toml") << kCase;
  const auto run = cobeam::test::shell(
      fmt::format("{} run {} --out {} --quiet", COBEAM_BINARY, (dir / "bar.toml").string(), (dir / "run").string()));
  ASSERT_EQ(run.exit_code, 0) << run.output;
  const auto read = cobeam::test::python_check(dir, kRead, dir / "run");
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
std::string heat_case(bool removals) {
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
TEST(ConductionRun, HeatBooksCloseAndTheFluxFaceTakesInQAT) {
  for (const bool removals : {false, true}) {
    const fs::path dir = fs::temp_directory_path() / fmt::format("cobeam_heat_books_{}", removals);
    fs::remove_all(dir);
    fs::create_directories(dir);
    std::ofstream(dir / "case.toml") << heat_case(removals);
    const auto run = cobeam::test::shell(
        fmt::format("{} run {} --out {} --quiet", COBEAM_BINARY, (dir / "case.toml").string(), (dir / "run").string()));
    ASSERT_EQ(run.exit_code, 0) << run.output;
    const auto read = cobeam::test::python_check(dir, kSeries, dir / "run");
    ASSERT_EQ(read.exit_code, 0) << read.output;
    std::istringstream lines(read.output);
    double t, flux_face, convective, held, total, stored, removed, error, removed_particles;
    int rows = 0;
    while (lines >> t >> flux_face >> convective >> held >> total >> stored >> removed >> error >> removed_particles) {
      ++rows;
      // 1e-12 of the heat moved: the books are sums of the same products, in another order.
      EXPECT_LE(std::abs(error), 1e-12 * total + 1e-300) << "t = " << t << (removals ? " (removals)" : "");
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
