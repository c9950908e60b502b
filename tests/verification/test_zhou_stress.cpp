// Zhou particle stress (paper eqs. 8-9) against closed forms.
#include <gtest/gtest.h>

#include <algorithm>
#include <limits>

#include <random>

#include "cobeam/measure/stress_zhou.hpp"
#include "cobeam/packing/bonding.hpp"
#include "support/lattice_sample.hpp"

namespace cobeam {
namespace {

// A simple-cubic lattice held at its initial positions and heated by dT: every bond is compressed
// by L alpha dT, so an interior particle (six bonds) carries sigma = -(k_n alpha dT / L) I, with
// Omega = V / phi = (4/3 pi R^3) / (pi/6) = L^3 (L = 2R). Exact for the discrete system: the only
// error is round-off, and it is that of the elongation L - L0 (1 + alpha dT), a difference of two
// numbers that agree to alpha dT = 2.25e-4, so its relative error is a few eps / (alpha dT) = 1e-12:
// the tolerance is 8 of those.
TEST(ZhouStress, HeatedHeldCubicLatticeIsHydrostatic) {
  Box box;
  box.hi = Vec3::Constant(0.01);
  const Packing packing = make_lattice_packing(box, LatticeKind::simple_cubic, 5);
  ModelBuildOptions options;
  options.gap_tolerance = 1e-9;
  Model m = build_model(packing, {test::test_material()}, std::vector<std::uint8_t>(packing.size(), 0), options);
  const double dT = 10, alpha = m.materials[0].cte, length = 2 * packing.radius[0];
  const double kn = m.bonds.axial_stiffness[0];
  test::evaluate(m, dT);
  const ParticleStress s = zhou_particle_stress(m);
  const double expected = -kn * alpha * dT / length;
  const double tol = 8 * std::numeric_limits<double>::epsilon() / (alpha * dT) * std::abs(expected);
  int interior = 0;
  for (std::size_t i = 0; i < m.particles.size(); ++i) {
    if (m.incidence.degree(i) != 6) continue;
    ++interior;
    EXPECT_LT((s.tensor[i] - expected * Mat3::Identity()).norm(), tol) << "particle " << i;
    EXPECT_NEAR(s.first_invariant[i], 3 * expected, 3 * tol);
    EXPECT_NEAR(s.mean[i], expected, tol);
    EXPECT_LT(s.von_mises[i], 1e-9 * std::abs(expected));
  }
  EXPECT_EQ(interior, 27);  // the 3 x 3 x 3 core of a 5^3 lattice
}

// Love-Weber identity: sum_i Omega_i sigma_i = sum_bonds sym(d (x) F_i), whatever the state, since
// each bond's dyad is split in halves between its two particles. Round-off only: 1e-12.
TEST(ZhouStress, VolumeWeightedSumIsTheBondVirial) {
  Model m = test::jittered_cube(0.02, 8);
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> u(-1, 1);
  for (std::size_t k = 0; k < m.particles.size(); ++k) {
    m.particles.position[k] += 1e-3 * m.particles.radius[k] * Vec3(u(rng), u(rng), u(rng));
    m.particles.orientation[k] = quat_from_rotation_vector(1e-3 * Vec3(u(rng), u(rng), u(rng)));
  }
  test::evaluate(m, 4.0);
  const double pi = 3.14159265358979323846;
  Mat3 rhs = Mat3::Zero();
  for (std::size_t k = 0; k < m.bonds.size(); ++k) {
    const Vec3 d = m.particles.position[m.bonds.j[k]] - m.particles.position[m.bonds.i[k]];
    rhs += sym(d * m.bonds.force_on_i[k].transpose());
  }
  for (StressVolume rule : {StressVolume::sample, StressVolume::layered}) {
    const ParticleStress s = zhou_particle_stress(m, rule);
    const std::vector<double> phi = particle_packing_fraction(m, rule);
    Mat3 lhs = Mat3::Zero();
    double omega = 0;
    for (std::size_t i = 0; i < m.particles.size(); ++i) {
      const double v = 4.0 / 3.0 * pi * std::pow(m.particles.radius[i], 3) / phi[i];
      lhs += v * s.tensor[i];
      omega += v;
    }
    EXPECT_LT((lhs - rhs).norm(), 1e-12 * rhs.norm());
    // The layered rule splits the box into its surface layer and bulk, each with its own phi, so
    // the particle volumes add up to the box exactly (the sample rule: up to the one unbonded
    // particle the model leaves out, if any).
    if (rule == StressVolume::layered) {
      EXPECT_NEAR(omega, m.box.volume(), 1e-12 * m.box.volume());
    }
  }
  // The layer next to the walls is looser than the bulk.
  const std::vector<double> phi = particle_packing_fraction(m, StressVolume::layered);
  EXPECT_LT(*std::min_element(phi.begin(), phi.end()), m.packing_fraction);
  EXPECT_GT(*std::max_element(phi.begin(), phi.end()), m.packing_fraction);
}

}  // namespace
}  // namespace cobeam
