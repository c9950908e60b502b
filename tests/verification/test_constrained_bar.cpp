// Constrained thermal expansion ("stress -E alpha dT for 1D fixed ends") on lattices
// whose discrete answer is known in closed form. For a lattice the continuum E is replaced by the
// discrete stiffness of one bond row: a row of beams of section A = pi a^2 (a = r_mu R) at spacing
// L0 = 2R carries the force k_n L0 alpha dT = E_mu A alpha dT when its length is held fixed, and
// over the cell area A_cell = (2R)^2 that is the stress -E_eff alpha dT with
//   E_eff = k_n L0 / A_cell = E_mu pi r_mu^2 / 4.
// Sign convention (Constraints::reactions(): the support force ON the sample): heating a held bar
// compresses it, the bar pushes outward on both supports, so the supports push inward: the x_min
// reaction is +x (positive) and the x_max reaction -x, each of magnitude k_n L0 alpha dT per row.
// The bar's axial force is N = -R_x(x_min) < 0 (compression) and its stress sigma = N / A_cell.
//
// Every run starts from random small velocities, so the equilibrium is reached by damped dynamics
// (local damping, then a hold) and not simply inherited from the initial state.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <random>
#include <vector>

#include "cobeam/packing/bonding.hpp"
#include "cobeam/solver/constraints.hpp"
#include "cobeam/solver/timestep.hpp"
#include "cobeam/solver/verlet.hpp"
#include "support/two_particles.hpp"

namespace cobeam {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kR = 1e-3;  // m, mean particle radius
constexpr double kDT = 10.0; // K

/// Touching spheres centred on the x axis (x of the first centre = its radius), in a box that just
/// contains them.
Packing chain_packing(const std::vector<double>& radii) {
  Packing p;
  double x = 0, r_max = 0;
  for (std::size_t k = 0; k < radii.size(); ++k) {
    x += k == 0 ? radii[0] : radii[k - 1] + radii[k];
    p.centre.push_back(Vec3(x, 0, 0));
    p.radius.push_back(radii[k]);
    r_max = std::max(r_max, radii[k]);
  }
  p.box.lo = Vec3(0, -r_max, -r_max);
  p.box.hi = Vec3(x + radii.back(), r_max, r_max);
  return p;
}

Model bond_touching(const Packing& p) {
  ModelBuildOptions o;
  o.gap_tolerance = 1e-6 * kR;  // touching neighbours only (diagonal gaps are ~0.8 R)
  return build_model(p, {test::test_material()}, std::vector<std::uint8_t>(p.size(), 0), o);
}

void random_velocities(Particles& p, double amplitude, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (std::size_t k = 0; k < p.size(); ++k) {
    p.velocity[k] = amplitude * Vec3(u(rng), u(rng), u(rng));
    p.angular_velocity[k] = amplitude / p.radius[k] * Vec3(u(rng), u(rng), u(rng));
  }
}

struct Equilibrium {
  std::array<Vec3, 6> reactions;
  double kinetic = 0, elastic = 0;
  std::int64_t steps = 0;
};

/// Ramps dT over `ramp_steps`, holds for `hold_steps`, with local damping 0.7, dt = 0.5 dt_crit.
Equilibrium heat_and_relax(Model& m, const std::array<FaceSettings, 6>& faces, double layer, int ramp_steps,
                           int hold_steps) {
  const double dt = 0.5 * estimate_critical_time_step(m).critical;
  const FaceLayers layers = find_face_layers(m.particles, m.box, layer);
  Constraints constraints(faces, layers, m.particles.size());
  VerletIntegrator integrator(m, constraints, {DampingKind::local, 0.7},
                              PiecewiseLinear({0, ramp_steps * dt}, {0, kDT}), dt);
  integrator.initialise();
  for (int s = 0; s < ramp_steps + hold_steps; ++s) integrator.step();
  EXPECT_DOUBLE_EQ(integrator.temperature_change(), kDT);
  Equilibrium eq;
  eq.reactions = constraints.reactions();
  eq.kinetic = integrator.kinetic_energy();
  eq.elastic = integrator.elastic_energy();
  eq.steps = integrator.steps_done();
  return eq;
}

std::array<FaceSettings, 6> fixed_x_faces(FaceKind lateral) {
  std::array<FaceSettings, 6> faces;
  faces[0].kind = faces[1].kind = FaceKind::fixed;
  for (std::size_t f = 2; f < 6; ++f) faces[f].kind = lateral;
  return faces;
}

// A single chain of equal spheres along x, both end particles FIXED, lateral faces free.
// Reference: every beam is held at L = L0 while its free length becomes L0 (1 + alpha dT), so each
// carries the axial force -k_n L0 alpha dT (compression; no bending, no twist), and the supports
// react with +-k_n L0 alpha dT = +-E_mu pi a^2 alpha dT along x, nothing else. As a stress on the
// cell area (2R)^2 this is sigma = -E_eff alpha dT, E_eff = k_n L0 / (2R)^2 (see the file comment).
// Tolerance 1e-6 relative: the answer is exact for the discrete system (not a continuum limit), so
// the only errors are round-off (~1e-15) and what the damping has left of the initial random
// motion (velocities 0.1 m/s, i.e. displacements ~1e-7 m, comparable to alpha dT L0 = 4.5e-7 m);
// 1e-6 bounds the latter, and a wrong factor (L0 vs L, sign, a missing end) is O(1). Measured:
// 8e-13 after 3500 steps (1.1e-12 already after 1000; lateral modes of the slender chain are the
// slowest to settle, which is why the hold is 3000 steps).
TEST(ConstrainedBar, FixedChainCarriesKnL0AlphaDt) {
  const int n = 12;
  Model m = bond_touching(chain_packing(std::vector<double>(n, kR)));
  ASSERT_EQ(m.particles.size(), static_cast<std::size_t>(n));
  ASSERT_EQ(m.bonds.size(), static_cast<std::size_t>(n - 1));
  random_velocities(m.particles, 0.1, 7);
  const Material mat = test::test_material();
  const double a = mat.radius_ratio * kR;
  const double row_force = mat.youngs_modulus_micro * kPi * a * a * mat.cte * kDT;  // k_n L0 alpha dT

  const Equilibrium eq = heat_and_relax(m, fixed_x_faces(FaceKind::free), 1.5 * kR, 500, 3000);
  const Vec3 expected(row_force, 0, 0);
  const double e_eff = m.bonds.axial_stiffness[0] * m.bonds.rest_length[0] / (4 * kR * kR);
  const double sigma = -eq.reactions[0].x() / (4 * kR * kR);
  std::printf("  steps %lld, R(x_min) %.10g N, R(x_max) %.10g N, k_n L0 alpha dT %.10g N, rel err %.2g\n"
              "  sigma %.6g Pa vs -E_eff alpha dT %.6g Pa (E_eff %.4g Pa), KE/EE %.2g\n",
              static_cast<long long>(eq.steps), eq.reactions[0].x(), eq.reactions[1].x(), row_force,
              std::abs(eq.reactions[0].x() - row_force) / row_force, sigma, -e_eff * mat.cte * kDT, e_eff,
              eq.kinetic / eq.elastic);
  EXPECT_LT((eq.reactions[0] - expected).norm(), 1e-6 * row_force) << eq.reactions[0].transpose();
  EXPECT_LT((eq.reactions[1] + expected).norm(), 1e-6 * row_force) << eq.reactions[1].transpose();
  EXPECT_NEAR(sigma, -e_eff * mat.cte * kDT, 1e-6 * e_eff * mat.cte * kDT);
  for (std::size_t f = 2; f < 6; ++f) EXPECT_EQ(eq.reactions[f], Vec3::Zero()) << "free face " << f;
}

// A chain of unequal spheres (radii uniform in [0.8, 1.2] R), both ends FIXED. The interior
// particles must move: bond b (rest length L0_b = R_b + R_{b+1}, stiffness
// k_b = E_mu pi a_b^2 / L0_b, a_b = r_mu L0_b / 2) is a spring in series with the others, with a
// common axial force F and a fixed total length:
//   sum_b (L_b - L0_b) = 0,  F = k_b (L_b - L0_b (1 + alpha dT))
//   =>  F = -alpha dT sum_b L0_b / sum_b (1/k_b),   u_k = sum_{b<k} (F/k_b + alpha dT L0_b).
// Compared: both x reactions against -+F, every particle's x displacement against u_k.
// Tolerance: 1e-6 of F and 1e-6 of the largest |u_k|, for the reason given above (exact discrete
// answer; the tolerance bounds the residual of the damped dynamics). Measured: reaction 7e-13
// relative, displacements 1e-11 of max |u| = 2.8e-7 m.
TEST(ConstrainedBar, FixedPolydisperseChainIsSeriesOfSprings) {
  const int n = 12;
  std::vector<double> radii(n);
  std::mt19937_64 rng(13);
  std::uniform_real_distribution<double> u(0.8 * kR, 1.2 * kR);
  for (double& r : radii) r = u(rng);
  Model m = bond_touching(chain_packing(radii));
  ASSERT_EQ(m.bonds.size(), static_cast<std::size_t>(n - 1));
  random_velocities(m.particles, 0.1, 17);
  const Material mat = test::test_material();
  double sum_l0 = 0, sum_compliance = 0;
  std::vector<double> l0(n - 1), k(n - 1);
  for (int b = 0; b < n - 1; ++b) {
    const auto bi = static_cast<std::size_t>(b);
    l0[bi] = radii[bi] + radii[bi + 1];
    const double a = mat.radius_ratio * 0.5 * l0[bi];
    k[bi] = mat.youngs_modulus_micro * kPi * a * a / l0[bi];
    sum_l0 += l0[bi];
    sum_compliance += 1.0 / k[bi];
  }
  const double force = -mat.cte * kDT * sum_l0 / sum_compliance;  // < 0: compression

  const Equilibrium eq = heat_and_relax(m, fixed_x_faces(FaceKind::free), 1.5 * kR, 500, 3000);
  double worst_u = 0, max_u = 0, expected_u = 0;
  for (int p = 0; p < n; ++p) {
    const auto q = static_cast<std::size_t>(p);
    if (p > 0) expected_u += force / k[q - 1] + mat.cte * kDT * l0[q - 1];
    const double got = m.particles.position[q].x() - m.particles.initial_position[q].x();
    worst_u = std::max(worst_u, std::abs(got - expected_u));
    max_u = std::max(max_u, std::abs(expected_u));
  }
  std::printf("  steps %lld, R(x_min) %.10g N vs -F %.10g N (rel err %.2g); max |u| %.4g m, worst u error %.2g m;"
              " KE/EE %.2g\n",
              static_cast<long long>(eq.steps), eq.reactions[0].x(), -force,
              std::abs(eq.reactions[0].x() + force) / -force, max_u, worst_u, eq.kinetic / eq.elastic);
  EXPECT_GT(max_u, 0.01 * mat.cte * kDT * kR);  // the interior really moves
  EXPECT_LT((eq.reactions[0] - Vec3(-force, 0, 0)).norm(), -1e-6 * force) << eq.reactions[0].transpose();
  EXPECT_LT((eq.reactions[1] - Vec3(force, 0, 0)).norm(), -1e-6 * force) << eq.reactions[1].transpose();
  EXPECT_LT(worst_u, 1e-6 * max_u);
}

// A simple-cubic block (8 x 4 x 4 sites, bonds between face neighbours only) with both x faces
// FIXED and all four lateral faces SYMMETRIC, so no strain is possible in any direction. The
// unique equilibrium is the undeformed lattice: every bond (x, y or z) is held at L0 with free
// length L0 (1 + alpha dT) and carries -k_n L0 alpha dT axially, with no bending or twist (chords
// and orientations unchanged), and each interior particle's six bonds cancel. Reference: the x_min
// reaction is (number of x-bond rows = 4 x 4) x k_n L0 alpha dT along +x, the x_max one its
// opposite; the normal reaction of each y (z) face is (8 x 4 rows) x k_n L0 alpha dT pointing into
// the sample. In stress terms: sigma_xx = sigma_yy = sigma_zz = -E_eff alpha dT on the row cells.
// Also every bond's load is compared with -k_n L0 alpha dT along its initial direction, zero moments.
// Tolerance 1e-6 relative, as for the chain (exact discrete answer, residual dynamics only).
// Measured: reactions 1e-13, bond loads 4e-12, displacements 2e-18 m.
TEST(ConstrainedBar, BlockWithFixedEndsAndSymmetricSidesCarriesRowForces) {
  const int nx = 8, ny = 4, nz = 4;
  Box box;
  box.hi = Vec3(2 * nx * kR, 2 * ny * kR, 2 * nz * kR);
  const Packing packing = make_lattice_packing(box, LatticeKind::simple_cubic, nx);
  ASSERT_EQ(packing.size(), static_cast<std::size_t>(nx * ny * nz));
  ASSERT_NEAR(packing.radius[0], kR, 1e-15);
  Model m = bond_touching(packing);
  ASSERT_EQ(m.bonds.size(), static_cast<std::size_t>((nx - 1) * ny * nz + nx * (ny - 1) * nz + nx * ny * (nz - 1)));
  random_velocities(m.particles, 0.1, 23);
  const Material mat = test::test_material();
  const double a = mat.radius_ratio * kR;
  const double row_force = mat.youngs_modulus_micro * kPi * a * a * mat.cte * kDT;

  const Equilibrium eq = heat_and_relax(m, fixed_x_faces(FaceKind::symmetric), 1.5 * kR, 500, 3000);
  const double rx = ny * nz * row_force, ry = nx * nz * row_force, rz = nx * ny * row_force;
  double worst_u = 0;
  for (std::size_t p = 0; p < m.particles.size(); ++p)
    worst_u = std::max(worst_u, (m.particles.position[p] - m.particles.initial_position[p]).norm());
  std::printf("  steps %lld, R_x(x_min) %.10g N vs %d x k_n L0 alpha dT = %.10g N (rel err %.2g); "
              "R_y(y_min) %.10g vs %.10g; max |u| %.2g m; KE/EE %.2g\n",
              static_cast<long long>(eq.steps), eq.reactions[0].x(), ny * nz, rx,
              std::abs(eq.reactions[0].x() - rx) / rx, eq.reactions[2].y(), ry, worst_u, eq.kinetic / eq.elastic);
  EXPECT_NEAR(eq.reactions[0].x(), rx, 1e-6 * rx);
  EXPECT_NEAR(eq.reactions[1].x(), -rx, 1e-6 * rx);
  EXPECT_NEAR(eq.reactions[2].y(), ry, 1e-6 * ry);
  EXPECT_NEAR(eq.reactions[3].y(), -ry, 1e-6 * ry);
  EXPECT_NEAR(eq.reactions[4].z(), rz, 1e-6 * rz);
  EXPECT_NEAR(eq.reactions[5].z(), -rz, 1e-6 * rz);
  // The equilibrium is the undeformed lattice: displacements are a vanishing fraction of the
  // thermal length change alpha dT L0 that each bond is denied.
  EXPECT_LT(worst_u, 1e-6 * mat.cte * kDT * 2 * kR);
  // Every bond, whatever its direction, carries the same axial compression and no moment (the bond
  // buffers hold the loads of the final state: elastic_energy() re-ran the kernel there).
  double worst_bond = 0;
  for (std::size_t b = 0; b < m.bonds.size(); ++b) {
    const Vec3 n0 = (m.particles.initial_position[m.bonds.j[b]] - m.particles.initial_position[m.bonds.i[b]]).normalized();
    const Vec3 expected = -row_force * n0;
    worst_bond = std::max({worst_bond, (m.bonds.force_on_i[b] - expected).norm() / row_force,
                           m.bonds.moment_on_i[b].norm() / (row_force * kR),
                           m.bonds.moment_on_j[b].norm() / (row_force * kR)});
  }
  std::printf("  worst bond load error %.2g of k_n L0 alpha dT\n", worst_bond);
  EXPECT_LT(worst_bond, 1e-6);
}

}  // namespace
}  // namespace cobeam
