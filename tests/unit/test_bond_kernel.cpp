// The production bond kernel (blocks of SIMD lanes, beam_lanes.hpp) against the readable beam law
// of beam_bond.hpp evaluated bond by bond here, on a bonded cube whose particles are displaced and
// rotated at random. Three regimes are mixed in one state, so every path of the kernel is taken:
// small rotations (the lane series), rotations of 0.05-0.5 rad (past the series' |s| < 1e-2 c range,
// so those bonds must be redone exactly: a lane series used there would be off by about x^8/9 ~ 1e-6
// relative), and broken bonds (zero loads). Bond counts below one block and with a partial last
// block are covered by truncating the bond list.
//
// Tolerance: the two paths differ only in rounding (operation order, FMA contraction). The
// elongation L - L_free is a difference of two lengths, so its absolute round-off is a few eps L;
// everything else is products and sums of O(1)-conditioned terms. Per bond: force components within
// 1e-12 |F_ref| + 64 eps k_n L, moments within 1e-12 |M_ref| + 64 eps k_b (k_b |theta| is the moment
// scale, theta carrying round-off of order eps), energy within 1e-10 E_ref + 64 eps k_n L |delta|.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <limits>
#include <random>

#include "cobeam/physics/bond_geometry.hpp"
#include "cobeam/physics/bond_kernel.hpp"
#include "cobeam/physics/thermal_work.hpp"
#include "support/lattice_sample.hpp"

namespace cobeam {
namespace {

constexpr double eps = std::numeric_limits<double>::epsilon();

Quat quat_of(const Vec3& rotation) {
  const double a = rotation.norm();
  if (a == 0) return Quat::Identity();
  return Quat(Eigen::AngleAxisd(a, rotation / a));
}

/// Displaces every particle by up to 1e-3 R, rotates most by up to 1e-3 rad and every seventh by
/// 0.05-0.5 rad, and breaks every eleventh bond.
Model deformed_cube() {
  Model m = test::jittered_cube(0.01, 10);
  std::mt19937_64 rng(17);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  const double r = m.particles.mean_radius();
  for (std::size_t k = 0; k < m.particles.size(); ++k) {
    m.particles.position[k] += 1e-3 * r * Vec3(u(rng), u(rng), u(rng));
    Vec3 axis(u(rng), u(rng), u(rng));
    axis.normalize();
    const double angle = k % 7 == 0 ? 0.05 + 0.45 * (0.5 + 0.5 * u(rng)) : 1e-3 * u(rng);
    m.particles.orientation[k] = quat_of(angle * axis) * m.particles.orientation[k];
  }
  for (std::size_t b = 0; b < m.bonds.size(); b += 11) m.bonds.broken[b] = 1;
  return m;
}

void truncate_bonds(Bonds& b, std::size_t n) {
  for (auto* v : {&b.i, &b.j}) v->resize(n);
  for (auto* v : {&b.rest_length, &b.cte, &b.cte_end_i, &b.axial_stiffness, &b.bending_stiffness, &b.torsion_stiffness,
                  &b.section_radius})
    v->resize(n);
  b.axis.resize(n);
  for (auto* v : {&b.broken, &b.law}) v->resize(n);
  b.force_on_i.clear(), b.moment_on_i.clear(), b.moment_on_j.clear(), b.energy.clear();
}

// The free length by the series rule written out here, independently of Bonds::cte_end_i: each
// half of the beam (length share R / (R_i + R_j), one material) expands by alpha dT of its own end.
double series_free_length(const Model& m, std::size_t k, const TemperatureField& t) {
  const Particles& p = m.particles;
  const Bonds& b = m.bonds;
  const std::size_t i = b.i[k], j = b.j[k];
  const double ri = p.radius[i], rj = p.radius[j];
  return b.rest_length[k] * (1.0 + b.cte[k] * (ri * t.at(i) + rj * t.at(j)) / (ri + rj));
}
double series_free_length(const Model& m, std::size_t k) { return series_free_length(m, k, m.particles.temperature); }

// Its growth from the field `before` to the particles' own, by the same rule.
double series_growth(const Model& m, std::size_t k, const TemperatureField& before) {
  const Particles& p = m.particles;
  const Bonds& b = m.bonds;
  const std::size_t i = b.i[k], j = b.j[k];
  const double ri = p.radius[i], rj = p.radius[j];
  const double di = p.temperature.at(i) - before.at(i), dj = p.temperature.at(j) - before.at(j);
  return b.rest_length[k] * b.cte[k] * (ri * di + rj * dj) / (ri + rj);
}

// A field of random dT in [-20, 20] K per particle.
TemperatureField random_field(std::size_t n, unsigned seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(-20.0, 20.0);
  std::vector<double> t(n);
  for (double& v : t) v = u(rng);
  TemperatureField f;
  f.set_per_particle(std::move(t));
  return f;
}

void expect_matches_beam_law(const Model& m) {
  const Particles& p = m.particles;
  const Bonds& b = m.bonds;
  ASSERT_EQ(b.force_on_i.size(), b.size());
  for (std::size_t k = 0; k < b.size(); ++k) {
    if (b.broken[k]) {
      EXPECT_EQ(b.force_on_i[k].norm() + b.moment_on_i[k].norm() + b.moment_on_j[k].norm() + b.energy[k], 0.0);
      continue;
    }
    BeamGeometry g = beam_geometry(p, b, k);
    g.free_length = series_free_length(m, k);
    const BeamStiffness s = beam_stiffness_of(b, k);
    const BeamStrain strain = beam_strain(g);
    const BeamLoad ref = beam_load(g, s, strain);
    const double length = g.chord.norm();
    const double f_tol = 1e-12 * ref.force_on_i.norm() + 64 * eps * s.axial * length;
    const double m_tol = 1e-12 * (ref.moment_on_i.norm() + ref.moment_on_j.norm()) + 64 * eps * s.bending;
    const double e_ref = beam_energy(s, strain);
    const double e_tol = 1e-10 * e_ref + 64 * eps * s.axial * length * std::abs(strain.elongation);
    EXPECT_LT((b.force_on_i[k] - ref.force_on_i).lpNorm<Eigen::Infinity>(), f_tol) << "bond " << k;
    EXPECT_LT((b.moment_on_i[k] - ref.moment_on_i).lpNorm<Eigen::Infinity>(), m_tol) << "bond " << k;
    EXPECT_LT((b.moment_on_j[k] - ref.moment_on_j).lpNorm<Eigen::Infinity>(), m_tol) << "bond " << k;
    EXPECT_NEAR(b.energy[k], e_ref, e_tol) << "bond " << k;
  }
}

TEST(BondKernel, MatchesTheBeamLawInEveryRegime) {
  Model m = deformed_cube();
  ASSERT_GT(m.bonds.size(), 1000u);
  m.particles.temperature.set_uniform(7.0);
  compute_bond_loads(m.particles, m.bonds, {true});
  expect_matches_beam_law(m);

  // The state really has bonds on both sides of the series range (else one path is untested).
  int large = 0;
  for (std::size_t k = 0; k < m.bonds.size(); ++k) {
    const Vec3 n = (m.particles.position[m.bonds.j[k]] - m.particles.position[m.bonds.i[k]]).normalized();
    const Vec3 a = m.particles.orientation[m.bonds.i[k]] * m.bonds.axis[k];
    large += n.cross(a).norm() > 1e-2 * n.dot(a);
  }
  EXPECT_GT(large, 100);
  EXPECT_LT(large, static_cast<int>(m.bonds.size()) / 2);
}

TEST(BondKernel, ShortAndPartialBlocksMatchTheBeamLaw) {
  for (std::size_t n : {1u, 5u, 8u, 13u, 203u}) {
    Model m = deformed_cube();
    truncate_bonds(m.bonds, n);
    m.particles.temperature.set_uniform(-3.0);
    compute_bond_loads(m.particles, m.bonds, {true});
    SCOPED_TRACE(n);
    expect_matches_beam_law(m);
  }
}

// The observations the kernel fills (virial d.f and the bond's thermal work) against the same
// quantities formed here from the loads it stored, and the ledger's sum against thermal_work(),
// the separate pass over the bonds it replaces. Velocities up to 0.1 m/s and a dt at which the kick
// term is a sizeable part of the work (checked, so that a kernel reading no velocities fails).
// Tolerance: rounding only. Each product is within 64 eps of the sum of its terms' magnitudes
// (|d||f| for the virial; |T g| + k g^2 + dt k |g| |v| for the work), and the ledger's sum within
// 64 eps of the sum of those magnitudes over the bonds. With a temperature per particle the growth
// g of the free length is itself a sum of terms L0 alpha dT of either sign, so it carries an
// absolute round-off of order eps L0 |alpha| (|dT_i| + |dT_j| + |dT_i'| + |dT_j'|), which enters
// the work through its derivative |T| + k |g| + dt k |v|: that product is added to the magnitude
// (for those fields only).
void expect_observations_match(const Model& m, const TemperatureField& before, double dt) {
  const Particles& p = m.particles;
  const Bonds& b = m.bonds;
  ASSERT_EQ(b.virial.size(), b.size());
  ASSERT_EQ(b.thermal_work.size(), b.size());
  double magnitude_sum = 0;
  for (std::size_t k = 0; k < b.size(); ++k) {
    if (b.broken[k]) {
      EXPECT_EQ(b.virial[k], 0.0) << "bond " << k;
      EXPECT_EQ(b.thermal_work[k], 0.0) << "bond " << k;
      continue;
    }
    const Vec3 d = p.position[b.j[k]] - p.position[b.i[k]];
    const Vec3 f = b.force_on_i[k];
    EXPECT_NEAR(b.virial[k], d.dot(f), 64 * eps * d.norm() * f.norm()) << "bond " << k;
    const Vec3 n = d.normalized();
    const double g = series_growth(m, k, before), kn = b.axial_stiffness[k];
    const double rate = (p.velocity[b.j[k]] - p.velocity[b.i[k]]).dot(n);
    const double speed = (p.velocity[b.j[k]] - p.velocity[b.i[k]]).norm();
    const std::size_t i = b.i[k], j = b.j[k];
    const bool uniform = p.temperature.uniform() && before.uniform();  // then g = L0 alpha (dT - dT')
    const double g_scale = uniform ? 0.0
                                   : b.rest_length[k] * std::abs(b.cte[k]) *
                                         (std::abs(p.temperature.at(i)) + std::abs(p.temperature.at(j)) +
                                          std::abs(before.at(i)) + std::abs(before.at(j)));
    const double magnitude = std::abs(f.dot(n) * g) + kn * g * g + dt * kn * std::abs(g) * speed +
                             (std::abs(f.dot(n)) + kn * std::abs(g) + dt * kn * speed) * g_scale;
    EXPECT_NEAR(b.thermal_work[k], bond_thermal_work(f.dot(n), g, kn, rate, dt), 64 * eps * magnitude) << "bond " << k;
    magnitude_sum += magnitude;
  }
  const double reference = thermal_work(p, b, before, dt);
  EXPECT_NEAR(observed_thermal_work(b), reference, 64 * eps * magnitude_sum);
  // The kick term matters at this dt: leaving it out moves the sum by far more than the tolerance.
  EXPECT_GT(std::abs(reference - thermal_work(p, b, before, 0.0)), 1e6 * 64 * eps * magnitude_sum);
}

// The kernel pass observing the step from `before` to the particles' field, then the checks above.
void observe_and_check(Model& m, const TemperatureField& before, double dt) {
  BondKernelOptions o{false};
  o.observe = true, o.previous_temperature = &before, o.dt = dt;
  compute_bond_loads(m.particles, m.bonds, o);
  expect_observations_match(m, before, dt);
}

TEST(BondKernel, ObservationsMatchTheReferencePasses) {
  TemperatureField before;
  before.set_uniform(6.75);
  for (std::size_t n : {5u, 13u, 203u, 0u}) {  // 0: all bonds
    Model m = deformed_cube();
    if (n > 0) truncate_bonds(m.bonds, n);
    test::give_velocities(m.particles, 0.1, 23);
    m.particles.temperature.set_uniform(7.0);
    SCOPED_TRACE(n);
    observe_and_check(m, before, 1e-4);
  }
}

// A temperature per particle: each half of a beam expands with its own end's dT. The lanes read
// both ends' values; against the series rule written out in the test (series_free_length), with
// the tolerances above. Every regime of the kernel is taken, as in the uniform tests.
TEST(BondKernel, PerParticleTemperaturesMatchTheBeamLaw) {
  for (std::size_t n : {5u, 203u, 0u}) {
    Model m = deformed_cube();
    if (n > 0) truncate_bonds(m.bonds, n);
    m.particles.temperature = random_field(m.particles.size(), 3);
    compute_bond_loads(m.particles, m.bonds, {true});
    SCOPED_TRACE(n);
    expect_matches_beam_law(m);
  }
}

TEST(BondKernel, PerParticleObservationsMatchTheReferencePasses) {
  for (bool uniform_before : {false, true}) {
    Model m = deformed_cube();
    test::give_velocities(m.particles, 0.1, 23);
    TemperatureField before = random_field(m.particles.size(), 5);
    if (uniform_before) before.set_uniform(-4.0);
    m.particles.temperature = random_field(m.particles.size(), 7);
    SCOPED_TRACE(uniform_before);
    observe_and_check(m, before, 1e-4);
  }
}

// Uniform fields take the lanes' one-dT path; the same dT on every particle as a per-particle field
// takes the other path, whose free length is written so that equal ends give the same bits
// (physics/bond_geometry.hpp). Every buffer, observations included, must be equal byte for byte.
TEST(BondKernel, EqualPerParticleTemperaturesGiveTheUniformBits) {
  Model uniform = deformed_cube();
  test::give_velocities(uniform.particles, 0.1, 23);
  Model spread = uniform;
  TemperatureField before_uniform, before_spread;
  before_uniform.set_uniform(6.75);
  before_spread.set_per_particle(std::vector<double>(uniform.particles.size(), 6.75));
  uniform.particles.temperature.set_uniform(7.0);
  spread.particles.temperature.set_per_particle(std::vector<double>(uniform.particles.size(), 7.0));
  BondKernelOptions o{true};
  o.observe = true, o.dt = 1e-4;
  o.previous_temperature = &before_uniform;
  compute_bond_loads(uniform.particles, uniform.bonds, o);
  o.previous_temperature = &before_spread;
  compute_bond_loads(spread.particles, spread.bonds, o);
  const Bonds &a = uniform.bonds, &b = spread.bonds;
  const std::size_t n = a.size();
  EXPECT_EQ(std::memcmp(a.force_on_i.data(), b.force_on_i.data(), n * sizeof(Vec3)), 0);
  EXPECT_EQ(std::memcmp(a.moment_on_i.data(), b.moment_on_i.data(), n * sizeof(Vec3)), 0);
  EXPECT_EQ(std::memcmp(a.moment_on_j.data(), b.moment_on_j.data(), n * sizeof(Vec3)), 0);
  EXPECT_EQ(std::memcmp(a.energy.data(), b.energy.data(), n * sizeof(double)), 0);
  EXPECT_EQ(std::memcmp(a.virial.data(), b.virial.data(), n * sizeof(double)), 0);
  EXPECT_EQ(std::memcmp(a.thermal_work.data(), b.thermal_work.data(), n * sizeof(double)), 0);
}

}  // namespace
}  // namespace cobeam
