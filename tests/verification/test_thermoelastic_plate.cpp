// Thermo-elasticity with conduction: an alumina plate 4 mm thick whose faces z = 0 and z = h are
// held at 0 and -100 K, run until the field is steady (four diffusion times h^2 / kappa; the
// profile is then linear between the held layers). Two closed forms of plate theory:
// - free (no face condition): each fibre contracts freely, eps = alpha T(z), so the plate bends to
//   the curvature w'' = -alpha dT/dz in x and y and carries no stress;
// - held flat (normal displacement blocked on the four side faces): no in-plane strain, so
//   sigma_xx = sigma_yy = -E alpha T(z) / (1 - nu) and sigma_zz = 0.
// The elastic constants are this packing's, from `cobeam tensile` on it: the in-plane compliance
// of its tests along x and y (the sample is slightly orthotropic: E_x 359, E_y 371 GPa).
#include <fmt/format.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <numeric>
#include <vector>
#include <fstream>
#include <sstream>
#include <string>

#include "support/shell.hpp"

namespace {

namespace fs = std::filesystem;

constexpr const char* kCase = R"(title = "A plate under a steady linear temperature through its thickness"
[packing]
source = "lubachevsky_stillinger"
box = [0.0, 0.0, 0.0, 0.01, 0.01, 0.004]
[packing.ls]
particles = 4000
[bonding]
coordination = 6.2
[materials.alumina]
density = 3900.0
cte = 8e-6
youngs_modulus_micro = 2.9e12
radius_ratio = 0.5
conductivity_micro = 100.0
specific_heat = 1.0         # a small capacity: the field is steady within 0.01 s
[phases]
default = "alumina"
[dynamics]
duration = 0.01
density_scale = 3e5         # the mechanical step near the thermal one
[dynamics.damping]
kind = "local"
coefficient = 0.3
[temperature]
source = "conduction"
[temperature.faces.z_min]
type = "temperature"
temperature = 0.0
[temperature.faces.z_max]
type = "temperature"
temperature = -100.0
)";

// Reads the tensile test's E and nu and the run's last frame; prints, for six layers of the
// interior (three diameters from the side faces, one from the held faces), the mean T and the
// mean sigma_xx, sigma_yy, sigma_zz over E alpha 100 K / (1 - nu) with the held-flat prediction;
// then the fitted curvature w'' of u_z(x, y) and -alpha dT/dz from the fitted profile.
constexpr const char* kRead = R"(
import json, os, sys
import numpy as np, meshio
run = sys.argv[1]
t = json.load(open(os.path.join(os.path.dirname(run), "tensile", "tensile.json")))
E, nu = t["youngs_modulus"], t["poisson_ratio"]
# The in-plane compliance of the orthotropic sample from the tests along x and y (symmetrised):
# S = [[1/E_x, -nu_yx/E_y], [-nu_xy/E_x, 1/E_y]], nu_ab = -strain[a][b] / strain[a][a].
Ex, Ey = t["youngs_modulus_xyz"][0], t["youngs_modulus_xyz"][1]
e = t["strain_xyz"]
nu_xy, nu_yx = -e[0][1] / e[0][0], -e[1][0] / e[1][1]
coupling = -0.5 * (nu_xy / Ex + nu_yx / Ey)
stiffness = np.linalg.inv(np.array([[1 / Ex, coupling], [coupling, 1 / Ey]]))
s = json.load(open(run + "/summary.json"))
alpha, d, hi = s["materials"]["alumina"]["cte"], 2 * s["mean_radius"], s["box"]["hi"]
m = meshio.read(run + "/vtu/" + sorted(os.listdir(run + "/vtu"))[-1])
u = m.point_data["displacement"]
x0 = m.points - u
T = m.point_data["temperature_change"]
sig = m.point_data["stress"].reshape(-1, 3, 3)
inner = (m.point_data["alive"] == 1) & (x0[:, 2] > d) & (x0[:, 2] < hi[2] - d)
for a in (0, 1):
    inner &= (x0[:, a] > 3 * d) & (x0[:, a] < hi[a] - 3 * d)
scale = E * alpha * 100.0 / (1 - nu)
edges = np.linspace(d, hi[2] - d, 7)
for lo, up in zip(edges[:-1], edges[1:]):
    b = inner & (x0[:, 2] >= lo) & (x0[:, 2] < up)
    held = stiffness @ np.array([-alpha * T[b].mean()] * 2) / scale
    print(T[b].mean(), *(sig[b, k, k].mean() / scale for k in range(3)), *held)
slope = np.polyfit(x0[inner, 2], T[inner], 1)[0]
X, Y = x0[:, 0], x0[:, 1]
A = np.column_stack([np.ones_like(X), X, Y, X * X + Y * Y, X * Y])
curvature = 2 * np.linalg.lstsq(A, u[:, 2], rcond=None)[0][3]
print("curvature", curvature, -alpha * slope)
import csv
last = list(csv.DictReader(open(run + "/series.csv")))[-1]
mean = stiffness @ np.array([-alpha * np.average(T, weights=m.point_data["radius"] ** 3)] * 2) / scale
face = [float(last["reaction_x_max_N"]) / (hi[1] * hi[2]), float(last["reaction_y_max_N"]) / (hi[0] * hi[2])]
print("reaction", face[0] / scale, face[1] / scale, *mean)
)";

struct Layer {
  double temperature = 0, xx = 0, yy = 0, zz = 0;  // K; stresses over E alpha 100 K / (1 - nu)
  double held_xx = 0, held_yy = 0;                 // the held-flat prediction, on the same scale
};

struct PlateRun {
  std::vector<Layer> layers;
  double curvature = 0, free_curvature = 0;  // fitted w'', and -alpha dT/dz, 1/m
  // The side faces' reactions over their sections (held flat: the mean sigma_xx, sigma_yy), and
  // the prediction at the mean temperature; on the layers' scale.
  double reaction_xx = 0, reaction_yy = 0, mean_xx = 0, mean_yy = 0;
};

PlateRun run_plate(const fs::path& dir, const std::string& name, const std::string& sets) {
  const auto run = cobeam::test::shell(fmt::format("{} run {} --out {} --quiet {}", COBEAM_BINARY,
                                                   (dir / "case.toml").string(), (dir / name).string(), sets));
  EXPECT_EQ(run.exit_code, 0) << run.output;
  const auto read = cobeam::test::python_check(dir, kRead, dir / name);
  EXPECT_EQ(read.exit_code, 0) << read.output;
  PlateRun out;
  std::istringstream lines(read.output);
  Layer l;
  while (lines >> l.temperature >> l.xx >> l.yy >> l.zz >> l.held_xx >> l.held_yy) out.layers.push_back(l);
  lines.clear();
  std::string word;
  lines >> word >> out.curvature >> out.free_curvature;
  EXPECT_EQ(word, "curvature") << read.output;
  lines >> word >> out.reaction_xx >> out.reaction_yy >> out.mean_xx >> out.mean_yy;
  EXPECT_EQ(word, "reaction") << read.output;
  return out;
}

void check_held_flat(const PlateRun& held) {
  ASSERT_EQ(held.layers.size(), 6u);
  EXPECT_NEAR(held.reaction_xx, held.mean_xx, 0.03 * held.mean_xx);
  EXPECT_NEAR(held.reaction_yy, held.mean_yy, 0.03 * held.mean_yy);
  std::vector<double> ratio;
  for (const Layer& l : held.layers) {
    ratio.push_back(0.5 * (l.xx / l.held_xx + l.yy / l.held_yy));
    EXPECT_NEAR(l.zz, 0.0, 0.015) << "T " << l.temperature;
  }
  const double mean_ratio = std::accumulate(ratio.begin(), ratio.end(), 0.0) / static_cast<double>(ratio.size());
  EXPECT_NEAR(mean_ratio, 1.0, 0.08);
  for (std::size_t k = 0; k < ratio.size(); ++k)
    EXPECT_NEAR(ratio[k], mean_ratio, 0.05 * mean_ratio) << "layer " << k << " at T " << held.layers[k].temperature;
  EXPECT_GT(held.layers.back().held_xx, 0.8) << "the hot-to-cold difference reaches the last layer";
}

TEST(ThermoelasticPlate, FreeBendsWithoutStressAndHeldFlatCarriesMinusEAlphaTOverOneMinusNu) {
  const fs::path dir = fs::temp_directory_path() / "cobeam_thermoelastic_plate";
  fs::remove_all(dir);
  fs::create_directories(dir);
  std::ofstream(dir / "case.toml") << kCase;
  const auto tensile = cobeam::test::shell(fmt::format("{} tensile {} --out {} --quiet", COBEAM_BINARY,
                                                       (dir / "case.toml").string(), (dir / "tensile").string()));
  ASSERT_EQ(tensile.exit_code, 0) << tensile.output;

  // Free: each layer's stress within 1.5 % of E alpha dT / (1 - nu) (measured at most 0.7 %: the
  // particle stresses' scatter about a zero mean), the curvature within 2 % (measured 0.2 %).
  const PlateRun free = run_plate(dir, "free", "");
  ASSERT_EQ(free.layers.size(), 6u);
  for (const Layer& l : free.layers) {
    EXPECT_NEAR(l.xx, 0.0, 0.015) << "T " << l.temperature;
    EXPECT_NEAR(l.yy, 0.0, 0.015) << "T " << l.temperature;
    EXPECT_NEAR(l.zz, 0.0, 0.015) << "T " << l.temperature;
  }
  EXPECT_NEAR(free.curvature, free.free_curvature, 0.02 * std::abs(free.free_curvature));
  EXPECT_GT(free.free_curvature, 0.1) << "the field has its gradient (about 2.3e-1 1/m)";

  // Held flat. The side faces' reactions are the mean stress of the section: within 3 % of the
  // prediction at the mean temperature (measured 1.3 %). The interior layers' particle stresses
  // follow -E alpha T(z) / (1 - nu) up to one factor: each layer's ratio (xx and yy averaged)
  // within 5 % of the layers' mean ratio (measured at most 3 %), and that mean within 8 % of 1
  // (measured 1.055: in a plate eight diameters thick the interior particles carry a few per cent
  // more than the section's mean, the face layers less).
  std::string held_sets;
  for (const char* face : {"x_min", "x_max", "y_min", "y_max"})
    held_sets += fmt::format(" --set boundary.{}.type='\"symmetric\"'", face);
  check_held_flat(run_plate(dir, "held", held_sets));
  // The same through the static solver, the field advanced by one backward-Euler step per
  // increment (quasi-static coupling): five increments of 2 ms, each its equilibrium.
  check_held_flat(run_plate(dir, "held_static",
                            held_sets + " --set solver='\"static\"' --set static.increments=5 --set static.load_time=0.01"
                                        " --set temperature.integration='\"implicit\"'"));
}

}  // namespace
