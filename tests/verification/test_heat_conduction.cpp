// The thermal network (docs/theory/heat_conduction.md) against closed forms: the series law of one
// bond, the steady slab (a linear profile and Fourier's flux), the decay of a Fourier mode of a
// chain under forward Euler (its exact discrete rate, and the stable step that bounds it), and the
// conservation and thread-count independence of the bond heat flow on a disordered sample.
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <numbers>
#include <numeric>
#include <numeric>
#include <random>
#include <vector>

#include "cobeam/calibrate/conductivity.hpp"
#include "cobeam/core/error.hpp"
#include "cobeam/geometry/face_layers.hpp"
#include "cobeam/geometry/face_layers.hpp"
#include "cobeam/packing/bonding.hpp"
#include "cobeam/thermal/backward_euler.hpp"
#include "cobeam/thermal/conduction.hpp"
#include "cobeam/thermal/steady_conduction.hpp"
#include "cobeam/thermal/thermal_network.hpp"
#include "support/lattice_sample.hpp"
#include "support/thread_count.hpp"
#include "support/two_particles.hpp"

namespace cobeam {
namespace {

constexpr double kPi = std::numbers::pi;
const ThermalMaterial kAlumina{30.0, 880.0};  // lambda_mu W/(m K), c_p J/(kg K)

// A simple-cubic lattice of nx x ny x nz touching spheres of radius r: its bonds are the axis
// neighbours only, all of length 2r.
Packing cubic_packing(int nx, int ny, int nz, double r) {
  Packing p;
  p.box.hi = Vec3(2 * r * nx, 2 * r * ny, 2 * r * nz);
  for (int i = 0; i < nx; ++i)
    for (int j = 0; j < ny; ++j)
      for (int k = 0; k < nz; ++k) {
        p.centre.emplace_back((2 * i + 1) * r, (2 * j + 1) * r, (2 * k + 1) * r);
        p.radius.push_back(r);
      }
  return p;
}

ModelBuildOptions touching_spheres(double r) {
  ModelBuildOptions o;
  o.gap_tolerance = 1e-6 * r;
  return o;
}

Model cubic_lattice(int nx, int ny, int nz, double r, Material mat = test::test_material()) {
  const Packing p = cubic_packing(nx, ny, nz, r);
  return build_model(p, {mat}, std::vector<std::uint8_t>(p.size(), 0), touching_spheres(r));
}

TEST(HeatConduction, BondConductanceIsTheSeriesLawOfItsHalves) {
  // Two materials and an interface conductance: the halves (cut where the spheres touch) and the
  // interface in series, each written out here.
  Material a = test::test_material(), b = test::test_material();
  a.name = "matrix";
  b.name = "fibre";
  Packing p;
  p.box.lo = Vec3::Constant(-1e-2), p.box.hi = Vec3::Constant(1e-2);
  const double ri = 1e-3, rj = 1.5e-3;
  p.centre = {Vec3::Zero(), Vec3(ri + rj, 0, 0)}, p.radius = {ri, rj};
  ModelBuildOptions o;
  o.gap_tolerance = 1e-9;
  const Model m = build_model(p, {a, b}, {0, 1}, o);
  ASSERT_EQ(m.bonds.size(), 1u);
  const ThermalNetwork net = build_thermal_network(m, {{30.0, 880.0}, {200.0, 900.0}}, {5e6, 1.0});
  const double L = ri + rj, area = kPi * std::pow(m.bonds.section_radius[0], 2);
  const double expected = 1.0 / (ri / (30.0 * area) + rj / (200.0 * area) + 1.0 / (5e6 * area));
  EXPECT_NEAR(net.conductance[0], expected, 1e-13 * expected);
  EXPECT_DOUBLE_EQ(L, m.bonds.rest_length[0]);
  // Capacities: c_p times the particle's mass (density scale 1).
  EXPECT_DOUBLE_EQ(net.capacity[0], 880.0 * m.particles.mass[0]);
  EXPECT_DOUBLE_EQ(net.capacity[1], 900.0 * m.particles.mass[1]);
  // Without an interface conductance, and inside one material, G = lambda A / L0.
  const Model same = build_model(p, {a}, {0, 0}, o);
  const ThermalNetwork plain = build_thermal_network(same, {kAlumina});
  const double area_same = kPi * std::pow(same.bonds.section_radius[0], 2);
  EXPECT_NEAR(plain.conductance[0], 30.0 * area_same / L, 1e-13 * plain.conductance[0]);
}

TEST(HeatConduction, MissingOrZeroPropertiesAreRefusedByName) {
  const Model m = test::two_particle_model();
  try {
    (void)build_thermal_network(m, {{0.0, 880.0}});
    FAIL() << "a zero conductivity must be refused";
  } catch (const UserError& e) {
    EXPECT_NE(std::string(e.what()).find("'test'"), std::string::npos) << e.what();
  }
  EXPECT_THROW((void)build_thermal_network(m, {{30.0, -1.0}}), UserError);
  EXPECT_THROW((void)build_thermal_network(m, {kAlumina}, {0.0, 1.0}), UserError);
}

// Steady conduction through a slab: the end layers held at 0 and dT, forward Euler run until the
// heat flow stops changing. The profile is linear in the layer index and every column carries
// G dT / (n - 1): Fourier's law on the lattice, exact for the discrete network.
TEST(HeatConduction, SteadySlabIsLinearAndCarriesFouriersFlux) {
  const int n = 8;
  const Model m = cubic_lattice(n, 3, 3, 1e-3);
  ThermalNetwork net = build_thermal_network(m, {kAlumina});
  const std::size_t count = m.particles.size();
  std::vector<double> T(count, 0.0), q(count, 0.0);
  const double dT = 50.0, dt = stable_thermal_step(m, net);
  auto layer = [&](std::size_t p) { return static_cast<int>(std::lround((m.particles.position[p].x() - 1e-3) / 2e-3)); };
  for (std::size_t p = 0; p < count; ++p)
    if (layer(p) == n - 1) T[p] = dT;
  for (int step = 0; step < 20000; ++step) {
    bond_heat_flow(m, net, T, q);
    for (std::size_t p = 0; p < count; ++p)
      if (layer(p) != 0 && layer(p) != n - 1) T[p] += dt * q[p] / net.capacity[p];
  }
  const double G = net.conductance[0];
  double into_cold = 0;
  for (std::size_t p = 0; p < count; ++p) {
    EXPECT_NEAR(T[p], dT * layer(p) / (n - 1), 1e-9 * dT) << "particle " << p;
    if (layer(p) == 0) into_cold += q[p];
  }
  // 9 columns, each G dT / (n - 1) into the cold face.
  EXPECT_NEAR(into_cold, 9 * G * dT / (n - 1), 1e-8 * 9 * G * dT / (n - 1));
}

// An insulated chain of n equal particles: cos(pi (k + 1/2) / n) is an eigenvector of its network
// with eigenvalue mu = 2 (1 - cos(pi / n)) G / C, so forward Euler multiplies it by (1 - dt mu) each
// step, exactly. The stable step is C / (2 G) (an interior particle's two bonds).
TEST(HeatConduction, ChainModeDecaysAtTheExactDiscreteRate) {
  const int n = 12;
  const Model m = cubic_lattice(n, 1, 1, 1e-3);
  ThermalNetwork net = build_thermal_network(m, {kAlumina});
  ASSERT_EQ(m.bonds.size(), static_cast<std::size_t>(n - 1));
  const double G = net.conductance[0], C = net.capacity[0];
  const double dt = stable_thermal_step(m, net);
  EXPECT_NEAR(dt, C / (2 * G), 1e-14 * dt);
  std::vector<double> T(n), q(n);
  for (int k = 0; k < n; ++k) T[static_cast<std::size_t>(k)] = std::cos(kPi * (k + 0.5) / n);
  const double mu = 2 * (1 - std::cos(kPi / n)) * G / C, factor = 1 - dt * mu;
  const int steps = 400;
  for (int s = 0; s < steps; ++s) {
    bond_heat_flow(m, net, T, q);
    for (int k = 0; k < n; ++k) T[static_cast<std::size_t>(k)] += dt * q[static_cast<std::size_t>(k)] / C;
  }
  const double amplitude = std::pow(factor, steps);
  for (int k = 0; k < n; ++k)
    EXPECT_NEAR(T[static_cast<std::size_t>(k)], amplitude * std::cos(kPi * (k + 0.5) / n), 1e-12)
        << "particle " << k;
  // At the stable step the fastest mode (alternating signs, mu close to 4 G / C) does not grow.
  for (int k = 0; k < n; ++k) T[static_cast<std::size_t>(k)] = std::cos(kPi * (k + 0.5) * (n - 1) / n);
  for (int s = 0; s < steps; ++s) {
    bond_heat_flow(m, net, T, q);
    for (int k = 0; k < n; ++k) T[static_cast<std::size_t>(k)] += dt * q[static_cast<std::size_t>(k)] / C;
  }
  for (double t : T) EXPECT_LE(std::abs(t), 1.0);
}

// Backward Euler on the same chain: the mode is multiplied by 1 / (1 + h mu) per step, exactly,
// at any step; at h = 50 stable steps the fastest mode, which forward Euler would amplify by
// about 99 per step, decays too. Tolerance 1e-10: the conjugate gradients' 1e-13 of the
// right-hand side, summed over the steps.
TEST(HeatConduction, BackwardEulerChainModeDecaysAtItsExactRateAtAnyStep) {
  const int n = 12;
  const Model m = cubic_lattice(n, 1, 1, 1e-3);
  ThermalNetwork net = build_thermal_network(m, {kAlumina});
  const double G = net.conductance[0], C = net.capacity[0], h = 50 * stable_thermal_step(m, net);
  const std::vector<std::uint8_t> free(n, 0);
  const SurfaceExchange none{std::vector<double>(n, 0.0), std::vector<double>(n, 0.0)};
  for (int wave : {1, n - 1}) {
    std::vector<double> T(n);
    for (int k = 0; k < n; ++k) T[static_cast<std::size_t>(k)] = std::cos(kPi * (k + 0.5) * wave / n);
    const double mu = 2 * (1 - std::cos(kPi * wave / n)) * G / C;
    const int steps = 20;
    for (int s = 0; s < steps; ++s) (void)backward_euler_step(m, net, free, none, h, T);
    const double amplitude = std::pow(1 / (1 + h * mu), steps);
    for (int k = 0; k < n; ++k)
      EXPECT_NEAR(T[static_cast<std::size_t>(k)], amplitude * std::cos(kPi * (k + 0.5) * wave / n), 1e-10)
          << "mode " << wave << ", particle " << k;
  }
}

// On a disordered sample the bond heat flows sum to zero (every watt leaving one particle enters
// another), a broken bond carries none (a removed particle's bonds are all broken, so it exchanges
// nothing), a bond broken between two calls stops at the second, and the bits do not depend on the
// thread count.
TEST(HeatConduction, BondHeatFlowConservesAndIsThreadCountIndependent) {
  Model m = test::jittered_cube(0.01, 8);
  m.bonds.broken[3] = 1;
  m.incidence.for_each(10, [&](std::uint32_t k, bool) { m.bonds.broken[k] = 1; });  // particle 10 removed
  m.particles.alive[10] = 0;
  ThermalNetwork net = build_thermal_network(m, {kAlumina});
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> u(-40.0, 40.0);
  std::vector<double> T(m.particles.size());
  for (double& t : T) t = u(rng);
  std::vector<double> one(T.size()), two(T.size());
  {
    test::ThreadCount threads(1);
    bond_heat_flow(m, net, T, one);
  }
  {
    test::ThreadCount threads(2);
    bond_heat_flow(m, net, T, two);
  }
  EXPECT_TRUE(test::same_bits(one, two));
  double sum = 0, scale = 0;
  for (double q : one) sum += q, scale += std::abs(q);
  EXPECT_LE(std::abs(sum), 1e-13 * scale);
  EXPECT_EQ(one[10], 0.0);
  // Each particle's heat written out from the bonds, skipping the broken ones.
  std::vector<double> expected(T.size(), 0.0);
  for (std::size_t k = 0; k < m.bonds.size(); ++k) {
    if (m.bonds.broken[k]) continue;
    const std::uint32_t i = m.bonds.i[k], j = m.bonds.j[k];
    expected[i] += net.conductance[k] * (T[j] - T[i]);
    expected[j] += net.conductance[k] * (T[i] - T[j]);
  }
  for (std::size_t p = 0; p < T.size(); ++p) EXPECT_NEAR(one[p], expected[p], 1e-12 * scale) << p;
  // A bond broken after the network was built: the next call follows it.
  const std::uint32_t k = 50, i = m.bonds.i[k], j = m.bonds.j[k];
  ASSERT_FALSE(m.bonds.broken[k]);
  m.bonds.broken[k] = 1;
  bond_heat_flow(m, net, T, two);
  EXPECT_NEAR(two[i], one[i] - net.conductance[k] * (T[j] - T[i]), 1e-12 * scale);
  EXPECT_NEAR(two[j], one[j] - net.conductance[k] * (T[i] - T[j]), 1e-12 * scale);
}

}  // namespace
}  // namespace cobeam

namespace cobeam {
namespace {

// The steady slab on a simple-cubic lattice: each column of n spheres carries G dT / (n - 1)
// between layers (n - 1) d apart, so the effective conductivity is G / d = lambda_mu pi r_mu^2 / 4
// along every axis, whatever the lattice's size.
TEST(SteadyConduction, SimpleCubicSlabGivesLambdaMuPiRmuSquaredOverFour) {
  const double r = 1e-3;
  const Model m = cubic_lattice(8, 5, 6, r);
  const ThermalNetwork net = build_thermal_network(m, {kAlumina});
  const double expected = kAlumina.conductivity_micro * kPi * std::pow(test::test_material().radius_ratio, 2) / 4;
  for (int axis = 0; axis < 3; ++axis) {
    const SteadySlab slab = steady_slab(m, net, axis, 1.2 * r);
    EXPECT_NEAR(slab.conductivity, expected, 1e-8 * expected) << "axis " << axis;
    const int n = std::array<int, 3>{8, 5, 6}[axis];
    EXPECT_NEAR(slab.length, 2 * r * (n - 1), 1e-15) << "axis " << axis;
    // The profile is linear between the held layers.
    for (std::size_t p = 0; p < m.particles.size(); ++p) {
      const double layer = (m.particles.position[p][axis] - r) / (2 * r);
      EXPECT_NEAR(slab.temperature[p], layer / (n - 1), 1e-8) << p;
    }
  }
  EXPECT_THROW((void)steady_slab(m, net, 0, 0.1 * r), UserError);  // a layer too thin to hold a particle
}

}  // namespace
}  // namespace cobeam

namespace cobeam {
namespace {

// The calibration of lambda_mu inverts the simple-cubic closed form above: lambda_mu =
// 4 lambda / (pi r_mu^2), to the conjugate gradients' tolerance (1e-10 of the heat: 1e-8 is ample).
TEST(ConductivityCalibration, SimpleCubicGivesFourLambdaOverPiRmuSquared) {
  const double r = 1e-3, target = 30.0;
  const Material mat = test::test_material();
  const ConductivityCalibration c = calibrate_conductivity(cubic_packing(7, 5, 6, r), mat, target, touching_spheres(r));
  const double expected = 4 * target / (kPi * mat.radius_ratio * mat.radius_ratio);
  EXPECT_NEAR(c.conductivity_micro, expected, 1e-8 * expected);
  for (int axis = 0; axis < 3; ++axis) EXPECT_NEAR(c.check.conductivity[axis], target, 1e-8 * target) << axis;
  EXPECT_NEAR(c.unit.conductivity_micro, 1.0, 0.0);
}

// On a random packing the check meets the target (lambda is linear in lambda_mu); the three axes
// differ by the packing's anisotropy, a few per cent at 512 particles, and lambda_mu / lambda is of
// order 1 / (pi r_mu^2 / 4 x coordination / 6), the simple-cubic value scaled by the bonds per particle.
TEST(ConductivityCalibration, RandomPackingMeetsTheTargetOnAverage) {
  const double target = 30.0;
  Box box;
  box.hi = Vec3::Constant(0.02);
  const Packing p = make_jittered_packing(box, 8, 0.05, 3);
  ModelBuildOptions build;
  build.gap_tolerance = 0.1 * 2.0 * p.mean_radius();
  const Material mat = test::test_material();
  const ConductivityCalibration c = calibrate_conductivity(p, mat, target, build);
  EXPECT_NEAR(c.check.mean(), target, 1e-8 * target);
  EXPECT_LT(c.check.anisotropy(), 0.1);
  const double simple_cubic = 4 * target / (kPi * mat.radius_ratio * mat.radius_ratio);
  EXPECT_GT(c.conductivity_micro, 0.2 * simple_cubic);
  EXPECT_LT(c.conductivity_micro, 2.0 * simple_cubic);
}

}  // namespace
}  // namespace cobeam

namespace cobeam {
namespace {

// A semi-infinite solid whose surface is stepped to dT at t = 0: T = dT erfc(x / (2 sqrt(kappa t))).
// The solid is a bar along x whose x = 0 face layer is held; kappa = lambda / (rho c) with lambda
// the network's own, from the steady slab along x, and rho c = sum C / box volume, so the
// comparison is of the network's transient with the continuum's at the same properties. Returns
// the largest difference of a layer's mean (one diameter wide) from erfc at its mean distance
// from the held plane, when sqrt(kappa t) has reached `depth` diameters.
double worst_erfc_difference(const Model& m, double depth) {
  ThermalNetwork net = build_thermal_network(m, {kAlumina});
  const double d = 2 * m.particles.mean_radius();
  const double lambda = steady_slab(m, net, 0, d).conductivity;
  const double kappa = lambda / (std::accumulate(net.capacity.begin(), net.capacity.end(), 0.0) / m.box.volume());
  const FaceLayers layers = find_face_layers(m.particles, m.box, d);
  std::vector<std::uint8_t> held(m.particles.size(), 0);
  std::vector<double> T(m.particles.size(), 0.0), q(m.particles.size(), 0.0);
  double surface = 0;
  for (std::uint32_t p : layers.members[0]) held[p] = 1, T[p] = 1.0, surface += m.particles.position[p].x();
  surface /= static_cast<double>(layers.members[0].size());
  const double dt = 0.5 * stable_thermal_step(m, net), end = std::pow(depth * d, 2) / kappa;
  double t = 0;
  for (; t < end; t += dt) {
    bond_heat_flow(m, net, T, q);
    for (std::size_t p = 0; p < T.size(); ++p)
      if (!held[p]) T[p] += dt * q[p] / net.capacity[p];
  }
  const auto bins = static_cast<std::size_t>(4 * depth);  // the far end stays at erfc(2) of the step
  std::vector<double> x_sum(bins, 0), t_sum(bins, 0), count(bins, 0);
  for (std::size_t p = 0; p < T.size(); ++p) {
    const double x = m.particles.position[p].x() - surface;
    const auto bin = static_cast<std::size_t>(std::floor(x / d + 0.5));
    if (held[p] || bin >= bins) continue;
    x_sum[bin] += x, t_sum[bin] += T[p], count[bin] += 1;
  }
  double worst = 0;
  for (std::size_t b = 1; b < bins; ++b)
    if (count[b] > 0)
      worst = std::max(worst, std::abs(t_sum[b] / count[b] - std::erfc(x_sum[b] / count[b] / (2 * std::sqrt(kappa * t)))));
  return worst;
}

Model jittered_bar(int sites) {
  Box box;
  box.hi = Vec3(1e-3 * sites, 0.006, 0.006);
  const Packing packing = make_jittered_packing(box, sites, 0.05, 7);
  ModelBuildOptions build;
  build.gap_tolerance = 0.1 * 2 * packing.mean_radius();
  return build_model(packing, {test::test_material()}, std::vector<std::uint8_t>(packing.size(), 0), build);
}

// On a simple-cubic bar the network is the heat equation's central-difference scheme: erfc to
// second order in d / sqrt(kappa t) (1e-3 of dT at 10 diameters; measured 1e-4). On a jittered
// FCC bar (coordination 6.4) the difference is first order: the layer at the held face has
// smaller spheres (they touch the wall), hence thinner bonds, a surface resistance the transient
// feels at once and the steady slab spreads over the bar. Measured 6.3 % of dT at 10 diameters and
// 3.5 % at 20: at most 4 % at 20, and at most 0.65 of the coarser difference (first order: 0.5).
TEST(HeatConduction, SurfaceStepIntoASemiInfiniteSolidFollowsErfc) {
  EXPECT_LT(worst_erfc_difference(cubic_lattice(60, 4, 4, 5e-4), 10), 1e-3);
  const double coarse = worst_erfc_difference(jittered_bar(60), 10);
  const double fine = worst_erfc_difference(jittered_bar(120), 20);
  EXPECT_LT(fine, 0.04);
  EXPECT_LT(fine, 0.65 * coarse);
}

}  // namespace
}  // namespace cobeam
