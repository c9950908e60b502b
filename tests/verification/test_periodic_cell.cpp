// Periodic cells (model/periodic_cell.hpp, solver/periodic_cell_solver.hpp): bonds to the nearest
// image across a periodic face, the rigid motions a periodic axis leaves free, free thermal
// expansion (exact: a uniform CTE expands every bond freely under zero stress, whatever the
// stiffness), and the mean stress against an independent computation, the slope and curvature of
// the relaxed elastic energy in the cell's stretch.
#include <gtest/gtest.h>

#include <cmath>

#include "cobeam/packing/bonding.hpp"
#include "cobeam/packing/lubachevsky_stillinger.hpp"
#include "cobeam/physics/bond_kernel.hpp"
#include "cobeam/solver/periodic_cell_solver.hpp"
#include "support/two_particles.hpp"

namespace cobeam {
namespace {

constexpr double kSide = 0.01;  // m

Packing periodic_ls_packing(std::size_t n, std::uint64_t seed) {
  LsSettings s;
  s.box.hi = Vec3::Constant(kSide);
  s.particles = n;
  s.target_fraction = 0.6;
  s.growth_rate = 1e-2;
  s.periodic = {true, true, true};
  s.seed = seed;
  return generate_ls_packing(s).packing;
}

// FCC of `cells` cubic cells per edge filling the box exactly: every sphere touches its 12
// neighbours, across the faces too.
Packing periodic_fcc(int cells) {
  Packing p;
  p.box.hi = Vec3::Constant(kSide);
  p.periodic = {true, true, true};
  const double a = kSide / cells;
  const Vec3 basis[4] = {{0, 0, 0}, {0.5, 0.5, 0}, {0.5, 0, 0.5}, {0, 0.5, 0.5}};
  for (int x = 0; x < cells; ++x)
    for (int y = 0; y < cells; ++y)
      for (int z = 0; z < cells; ++z)
        for (const Vec3& b : basis) {
          p.centre.push_back(a * (Vec3(x, y, z) + b + Vec3::Constant(0.25)));
          p.radius.push_back(a / (2.0 * std::sqrt(2.0)));
        }
  return p;
}

// Two phases split at x = L/2 (the second four times stiffer), bonded at 0.1 mean diameters.
Model two_phase_cell(const Packing& p, double second_cte) {
  Material soft = test::test_material(), stiff = test::test_material();
  stiff.name = "stiff";
  stiff.youngs_modulus_micro *= 4.0;
  stiff.cte = second_cte;
  std::vector<std::uint8_t> phase(p.size());
  for (std::size_t k = 0; k < p.size(); ++k) phase[k] = p.centre[k].x() > 0.5 * kSide ? 1 : 0;
  ModelBuildOptions o;
  o.gap_tolerance = 0.1 * 2.0 * p.mean_radius();
  return build_model(p, {soft, stiff}, phase, o);
}

Constraints no_constraints(const Model& m) { return Constraints(std::array<FaceSettings, 6>{}, FaceLayers{}, m.particles.size()); }

double relaxed_energy(Model& m, const Constraints& c, const Vec3& strain) {
  stretch_cell(m, strain);
  EXPECT_TRUE(solve_static(m, c, 0.0).converged);
  compute_bond_loads(m.particles, m.bonds, {.with_energy = true});
  return total_bond_energy(m.bonds);
}

TEST(PeriodicCell, FccBondsEverySphereToTwelveNeighboursAcrossTheFaces) {
  const Packing p = periodic_fcc(4);
  ModelBuildOptions o;
  o.gap_tolerance = 0.01 * 2.0 * p.mean_radius();
  const Model m = build_model(p, {test::test_material()}, std::vector<std::uint8_t>(p.size(), 0), o);
  ASSERT_EQ(m.particles.size(), 256u);
  EXPECT_EQ(m.bonds.size(), 6u * 256u);  // 12 per sphere, each counted at both ends
  std::size_t crossing = 0;
  for (std::size_t k = 0; k < m.bonds.size(); ++k) {
    EXPECT_NEAR(bond_chord(m.particles, m.bonds, k).norm(), 2.0 * p.radius[0], 1e-12 * kSide) << k;
    // A bond goes to an image exactly when its ends, as they lie in the box, are not neighbours.
    const Vec3 direct = m.particles.position[m.bonds.j[k]] - m.particles.position[m.bonds.i[k]];
    EXPECT_EQ(crosses_cell(m.bonds, k), direct.norm() > 3.0 * p.radius[0]) << k;
    crossing += crosses_cell(m.bonds, k) ? 1 : 0;
  }
  // Layers of spheres a quarter of a cubic cell from each face; a face's last layer (32 spheres)
  // has 4 neighbours across it each, and the 3 x 8 spheres on the edges have one across two faces:
  // 3 x 128 - 24.
  EXPECT_EQ(crossing, 360u);
}

// LS periodic along x only: no overlap with the images across x (brute force), every sphere
// inside the y and z walls, spheres through the x faces, and bonds across x alone.
TEST(PeriodicCell, LsPacksPeriodicAlongOneAxisBetweenWallsOnTheOthers) {
  LsSettings s;
  s.box.hi = Vec3::Constant(kSide);
  s.particles = 1500;
  s.target_fraction = 0.58;
  s.growth_rate = 1e-2;
  s.periodic = {true, false, false};
  s.seed = 3;
  const Packing p = generate_ls_packing(s).packing;
  ASSERT_EQ(p.periodic, s.periodic);
  double worst = 0;
  bool through_x = false;
  for (std::size_t i = 0; i < p.size(); ++i) {
    const double r = p.radius[i];
    for (int a : {1, 2}) EXPECT_GE(std::min(p.centre[i][a], kSide - p.centre[i][a]), r * (1 - 1e-9)) << i;
    through_x = through_x || std::min(p.centre[i].x(), kSide - p.centre[i].x()) < r;
    for (std::size_t j = 0; j < i; ++j)
      for (int n = -1; n <= 1; ++n) {
        const Vec3 d = p.centre[j] + Vec3(n * kSide, 0, 0) - p.centre[i];
        worst = std::max(worst, (r + p.radius[j] - d.norm()) / (r + p.radius[j]));
      }
  }
  EXPECT_LE(worst, 1e-9);
  EXPECT_TRUE(through_x);
  ModelBuildOptions o;
  o.gap_tolerance = 0.1 * 2.0 * p.mean_radius();
  const Model m = build_model(p, {test::test_material()}, std::vector<std::uint8_t>(p.size(), 0), o);
  std::size_t across_x = 0;
  for (std::size_t k = 0; k < m.bonds.size(); ++k) {
    EXPECT_EQ(m.bonds.image[k][1], 0) << k;
    EXPECT_EQ(m.bonds.image[k][2], 0) << k;
    across_x += m.bonds.image[k][0] != 0;
  }
  EXPECT_GT(across_x, 0u);
}

TEST(PeriodicCell, RigidModesAreTheTranslationsAndTheRotationAboutASinglePeriodicAxis) {
  Packing p = periodic_ls_packing(1500, 5);
  Model all = two_phase_cell(p, test::test_material().cte);
  all.particles.temperature.set_uniform(10.0);
  EXPECT_EQ(solve_static(all, no_constraints(all), 0.0).rigid_modes, 3);
  p.periodic = {true, false, false};
  Model one = two_phase_cell(p, test::test_material().cte);
  one.particles.temperature.set_uniform(10.0);
  EXPECT_EQ(solve_static(one, no_constraints(one), 0.0).rigid_modes, 4);
}

TEST(PeriodicCell, UniformCteExpandsTheCellFreelyWhateverTheStiffness) {
  // Tolerance: the cell's loop stops at a mean stress of 1e-6 of the held cell's, so the strain
  // is right to about that fraction (the stiffness is well conditioned; measured: 4e-8).
  const double alpha = test::test_material().cte, dt = 10.0;
  Model m = two_phase_cell(periodic_ls_packing(1500, 5), alpha);
  const Constraints c = no_constraints(m);
  const PeriodicCellSolver solver(m, c, 0.0, {});
  m.particles.temperature.set_uniform(dt);
  const CellSolveResult r = solver.solve(m, c, 0.0);
  ASSERT_TRUE(r.converged);
  for (int a = 0; a < 3; ++a) EXPECT_NEAR(r.strain[a] / (alpha * dt), 1.0, 2e-6) << a;
  double largest = 0, scale = 0;
  for (std::size_t k = 0; k < m.bonds.size(); ++k) {
    largest = std::max(largest, m.bonds.force_on_i[k].norm());
    scale = std::max(scale, m.bonds.axial_stiffness[k] * m.bonds.rest_length[k] * alpha * dt);
  }
  EXPECT_LT(largest, 1e-6 * scale);  // every bond at its free length (measured: 4e-8)
}

TEST(PeriodicCell, MeanStressIsTheRelaxedEnergysSlopeAndTheStiffnessItsCurvature) {
  Model m = two_phase_cell(periodic_ls_packing(1500, 7), 3.0 * test::test_material().cte);
  const Constraints c = no_constraints(m);
  const PeriodicCellSolver solver(m, c, 0.0, {});  // at dT = 0: the stiffness about the reference
  const Model reference = m;
  const double v0 = m.box.volume(), h = 2e-5;
  // Tolerances: both sides agree to O(h) = 2e-5 relative (the beam law's geometric non-linearity
  // and the probes' own central differences; measured: 3e-6 and 8e-7). The energy at rest is
  // second order in the solver's residual, so that adds nothing visible.
  // Stiffness: W(h e_a) = V0 C_aa h^2 / 2.
  for (int a = 0; a < 3; ++a) {
    Model probe = reference;
    const double w = relaxed_energy(probe, c, h * Vec3::Unit(a));
    EXPECT_NEAR(2.0 * w / (v0 * h * h) / solver.stiffness()(a, a), 1.0, 2e-5) << a;
  }
  EXPECT_NEAR(solver.stiffness()(0, 1) / solver.stiffness()(1, 0), 1.0, 2e-5);  // Maxwell symmetry
  // Heated and held at a strain: sigma_a = (1 + strain_a) / V dW/dstrain_a, by central differences.
  m.particles.temperature.set_uniform(10.0);
  const Vec3 held(1e-4, -5e-5, 2e-5);
  Model at = m;
  relaxed_energy(at, c, held);
  compute_bond_loads(at.particles, at.bonds, {});
  const Vec3 stress = cell_mean_stress(at);
  for (int a = 0; a < 3; ++a) {
    Model plus = m, minus = m;
    const double slope =
        (relaxed_energy(plus, c, held + h * Vec3::Unit(a)) - relaxed_energy(minus, c, held - h * Vec3::Unit(a))) /
        (2.0 * h);
    const double volume = cell_length(at.box, at.cell).prod();
    EXPECT_NEAR(stress[a] * volume / (1.0 + held[a]) / slope, 1.0, 2e-5) << a;
  }
}

}  // namespace
}  // namespace cobeam
