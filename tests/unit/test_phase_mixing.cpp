// Bonds between two phases take the mixing rules of docs/theory/composite.md, and probes average the
// particle stress as section 5 says. Expected values are written out from the formulas, not
// taken from the code under test.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "cobeam/measure/probes.hpp"
#include "cobeam/packing/bonding.hpp"
#include "cobeam/packing/phase_geometry.hpp"
#include "cobeam/physics/bond_geometry.hpp"

namespace {

using namespace cobeam;
constexpr double pi = 3.14159265358979323846;

Material material(const char* name, double e, double r, double nu, double cte) {
  Material m;
  m.name = name;
  m.density = 1000;
  m.youngs_modulus_micro = e;
  m.radius_ratio = r;
  m.poisson_ratio_micro = nu;
  m.cte = cte;
  return m;
}

// Two touching spheres of radii 1 mm and 2 mm, of phases `phases` (materials a and b below).
Bonds pair_bond(const ModelBuildOptions& options, std::vector<std::uint8_t> phases = {0, 1}) {
  Packing p;
  p.box.lo = Vec3::Constant(-0.01);
  p.box.hi = Vec3::Constant(0.01);
  p.centre = {Vec3::Zero(), Vec3(3e-3, 0, 0)};
  p.radius = {1e-3, 2e-3};
  ModelBuildOptions o = options;
  o.gap_tolerance = 1e-9;
  return build_model(p, {material("a", 100e9, 0.6, 0.2, 1e-5), material("b", 300e9, 0.4, 0.3, 4e-5)}, phases, o)
      .bonds;
}

// The pair with sphere 1 of phase 1.
Bonds mixed_bond(MixingRules rules) {
  ModelBuildOptions o;
  o.mixing = rules;
  return pair_bond(o);
}

TEST(PhaseMixing, HarmonicStiffnessAndSeriesCteByDefault) {
  const Bonds b = mixed_bond({});
  ASSERT_EQ(b.size(), 1u);
  const double e = 2 * 100e9 * 300e9 / 400e9;   // 150 GPa
  const double a = 0.5 * (0.6 + 0.4) * 1.5e-3;  // r_mu mean x mean radius
  const double g = e / (2 * (1 + 0.25));
  EXPECT_DOUBLE_EQ(b.section_radius[0], a);
  EXPECT_NEAR(b.axial_stiffness[0], e * pi * a * a / 3e-3, 1e-12 * b.axial_stiffness[0]);
  EXPECT_NEAR(b.torsion_stiffness[0], 2 * g * 0.25 * pi * std::pow(a, 4) / 3e-3, 1e-12 * b.torsion_stiffness[0]);
  EXPECT_NEAR(b.cte[0], (1e-3 * 1e-5 + 2e-3 * 4e-5) / 3e-3, 1e-20);  // 3e-5: radius-weighted
}

// Rigidity: the two half-beams (lengths 1 mm and 2 mm of the 3 mm bond, each its own material's
// E_mu and section r_mu x 1.5 mm) in series, axially and in bending; springs in series add
// compliances.
TEST(PhaseMixing, RigidityRulePutsTheHalfBeamsInSeries) {
  const Bonds b = mixed_bond({.stiffness = StiffnessMixing::rigidity});
  ASSERT_EQ(b.size(), 1u);
  const double ra = 0.6 * 1.5e-3, rb = 0.4 * 1.5e-3;
  const double axial = 1.0 / (1e-3 / (100e9 * pi * ra * ra) + 2e-3 / (300e9 * pi * rb * rb));
  const double bending = 1.0 / (1e-3 / (100e9 * 0.25 * pi * std::pow(ra, 4)) + 2e-3 / (300e9 * 0.25 * pi * std::pow(rb, 4)));
  EXPECT_NEAR(b.axial_stiffness[0], axial, 1e-12 * axial);
  EXPECT_NEAR(b.bending_stiffness[0], 2 * bending, 1e-12 * bending);  // Bonds: 2 E I / L0
  EXPECT_NEAR(b.cte[0], (1e-3 * 1e-5 + 2e-3 * 4e-5) / 3e-3, 1e-20);   // the CTE rule is its own
}

TEST(PhaseMixing, ArithmeticAndMatrixRules) {
  const Bonds arith = mixed_bond({StiffnessMixing::arithmetic, CteMixing::arithmetic});
  const double a = 0.5 * 1.5e-3;
  EXPECT_NEAR(arith.axial_stiffness[0], 200e9 * pi * a * a / 3e-3, 1e-12 * arith.axial_stiffness[0]);
  EXPECT_NEAR(arith.cte[0], 2.5e-5, 1e-20);
  const Bonds matrix = mixed_bond({StiffnessMixing::matrix, CteMixing::matrix});
  const double am = 0.6 * 1.5e-3;
  EXPECT_DOUBLE_EQ(matrix.section_radius[0], am);
  EXPECT_NEAR(matrix.axial_stiffness[0], 100e9 * pi * am * am / 3e-3, 1e-12 * matrix.axial_stiffness[0]);
  EXPECT_NEAR(matrix.torsion_stiffness[0], 2 * (100e9 / 2.4) * 0.25 * pi * std::pow(am, 4) / 3e-3,
              1e-12 * matrix.torsion_stiffness[0]);
  EXPECT_EQ(matrix.cte[0], 1e-5);
}

// With its two ends at different dT, each half of the bond expands with its own material over its
// share of the length: R_i/(R_i + R_j) for the series and matrix rules, one half each for the
// arithmetic mean. The end-i part of alpha, written out for the 1 mm / 2 mm pair.
TEST(PhaseMixing, EachHalfOfABondCarriesItsOwnPartOfTheCte) {
  EXPECT_NEAR(mixed_bond({}).cte_end_i[0], 1e-3 * 1e-5 / 3e-3, 1e-20);
  EXPECT_NEAR(mixed_bond({StiffnessMixing::arithmetic, CteMixing::arithmetic}).cte_end_i[0], 0.5e-5, 1e-20);
  EXPECT_NEAR(mixed_bond({StiffnessMixing::matrix, CteMixing::matrix}).cte_end_i[0], 1e-5 / 3, 1e-20);
  // The free length at dT_i = 30 K, dT_j = -10 K against the two halves' expansions.
  const Bonds b = mixed_bond({});
  const double l0 = b.rest_length[0];
  const double halves = l0 * (1e-3 * 1e-5 * 30.0 + 2e-3 * 4e-5 * -10.0) / 3e-3;
  // free - L0 loses the digits of L0 against a growth of 1e-4 L0: about 1e-12 relative round-off.
  EXPECT_NEAR(free_length(l0, b.cte[0], b.cte_end_i[0], 30.0, -10.0) - l0, halves, 1e-11 * std::abs(halves));
}

// The geometric rules on the 1 mm / 2 mm pair, with phase 1 a sphere of radius 1.8 mm about the
// second centre: the segment (0 to 3 mm) is 0.4 in phase 0 and 0.6 in phase 1, and end i's part
// (0 to 1 mm, its radius) all in phase 0. Written out: alpha = 0.4 alpha_a + 0.6 alpha_b, end i
// 1/3 alpha_a; 1/E = 0.4/E_a + 0.6/E_b; nu_mu and r_mu the length-weighted means.
TEST(PhaseMixing, GeometricRulesWeightBySegmentLengthInEachPhase) {
  Inclusion ball;
  ball.phase = 1;
  ball.shape.kind = ShapeKind::sphere;
  ball.shape.centre = Vec3(3e-3, 0, 0);
  ball.shape.radius = 1.8e-3;
  ModelBuildOptions o;
  o.mixing = {StiffnessMixing::geometric, CteMixing::geometric};
  o.inclusions = {ball};
  const Bonds b = pair_bond(o);
  ASSERT_EQ(b.size(), 1u);
  EXPECT_NEAR(b.cte[0], 0.4 * 1e-5 + 0.6 * 4e-5, 1e-20);
  EXPECT_NEAR(b.cte_end_i[0], 1e-5 / 3, 1e-20);
  const double e = 1 / (0.4 / 100e9 + 0.6 / 300e9), nu = 0.4 * 0.2 + 0.6 * 0.3;
  const double a = (0.4 * 0.6 + 0.6 * 0.4) * 1.5e-3;
  EXPECT_NEAR(b.section_radius[0], a, 1e-18);
  EXPECT_NEAR(b.axial_stiffness[0], e * pi * a * a / 3e-3, 1e-12 * b.axial_stiffness[0]);
  EXPECT_NEAR(b.torsion_stiffness[0], 2 * e / (2 * (1 + nu)) * 0.25 * pi * std::pow(a, 4) / 3e-3,
              1e-12 * b.torsion_stiffness[0]);
  // A bond that no surface cuts keeps its material's values exactly.
  o.inclusions[0].shape.centre = Vec3(0, 0, 0.009);
  const Bonds far = pair_bond(o, {0, 0});
  EXPECT_EQ(far.cte[0], 1e-5);
  EXPECT_EQ(far.section_radius[0], 0.6 * 1.5e-3);
}

TEST(Probes, VolumeWeightedAverageCountAndSpread) {
  Particles p;
  p.resize(4);
  p.initial_position = {Vec3(0, 0, 0), Vec3(1e-3, 0, 0), Vec3(0, 2e-3, 0), Vec3(0, 0, 9e-3)};
  p.position = p.initial_position;
  p.radius = {1e-3, 2e-3, 1e-3, 1e-3};
  p.alive = {1, 1, 1, 1};
  ParticleStress s;
  for (double tr : {3.0, 12.0, 6.0, 1000.0}) {
    s.tensor.push_back((tr / 3) * Mat3::Identity());
    s.first_invariant.push_back(tr);
    s.mean.push_back(tr / 3);
    s.von_mises.push_back(0);
  }
  // Particles 0-2 are within 3 mm of the origin; weights R^3 = 1, 8, 1.
  const ProbeValue v = probe_stress(p, s, Vec3::Zero(), 3e-3);
  EXPECT_EQ(v.particles, 3u);
  const double mean = (3.0 + 8 * 12.0 + 6.0) / 10;
  EXPECT_DOUBLE_EQ(v.first_invariant, mean);
  EXPECT_DOUBLE_EQ(v.mean, mean / 3);
  EXPECT_NEAR(v.von_mises, 0, 1e-12);
  const double var = (std::pow(3 - mean, 2) + 8 * std::pow(12 - mean, 2) + std::pow(6 - mean, 2)) / 10;
  EXPECT_NEAR(v.first_invariant_std, std::sqrt(var), 1e-12);
  // A removed particle does not count.
  p.alive[1] = 0;
  EXPECT_DOUBLE_EQ(probe_stress(p, s, Vec3::Zero(), 3e-3).first_invariant, 4.5);
  // An empty sphere says so.
  const ProbeValue empty = probe_stress(p, s, Vec3(0, 0, -9e-3), 1e-3);
  EXPECT_EQ(empty.particles, 0u);
  EXPECT_TRUE(std::isnan(empty.first_invariant));
}

}  // namespace
