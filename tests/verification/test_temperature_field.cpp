// A temperature per particle through the solvers, against a closed form. A free chain of spheres
// (alternating radii R and 1.5 R, each bonded to its neighbours only) is statically determinate:
// whatever the particles' temperatures, the state in which every bond has its free length and no
// particle turns carries no load, so it is the equilibrium. Each half of a beam expands with its
// own end's dT (docs/theory/thermal_expansion.md), so bond (i, j) must reach
//   L = L0 (1 + alpha (R_i dT_i + R_j dT_j) / (R_i + R_j)),
// written out here from the radii, not from Bonds::cte_end_i.
#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <random>
#include <vector>

#include "cobeam/model/model.hpp"
#include "cobeam/packing/bonding.hpp"
#include "cobeam/solver/constraints.hpp"
#include "cobeam/solver/static_solver.hpp"
#include "cobeam/solver/timestep.hpp"
#include "cobeam/solver/verlet.hpp"
#include "cobeam/thermal/temperature_source.hpp"
#include "support/two_particles.hpp"

namespace cobeam {
namespace {

constexpr std::size_t kParticles = 12;
constexpr double kRadius = 1e-3;

Model free_chain() {
  Packing p;
  double x = 0;
  for (std::size_t k = 0; k < kParticles; ++k) {
    const double r = k % 2 == 0 ? kRadius : 1.5 * kRadius;
    if (k > 0) x += p.radius.back() + r;
    p.centre.push_back(Vec3(x, 0, 0));
    p.radius.push_back(r);
  }
  p.box.lo = Vec3(-2 * kRadius, -2 * kRadius, -2 * kRadius);
  p.box.hi = Vec3(x + 2 * kRadius, 2 * kRadius, 2 * kRadius);
  ModelBuildOptions o;
  o.gap_tolerance = 1e-9 * kRadius;
  o.locality_order = false;  // model particle k = packing particle k
  return build_model(p, {test::test_material()}, std::vector<std::uint8_t>(kParticles, 0), o);
}

std::vector<double> random_temperatures(unsigned seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(-50.0, 50.0);
  std::vector<double> t(kParticles);
  for (double& v : t) v = u(rng);
  return t;
}

// Largest |L - L_expected| over the bonds, and the scale L0 alpha 50 K it is compared with.
struct ChainError {
  double length = 0, scale = 0;
};
ChainError chain_error(const Model& m, const std::vector<double>& t) {
  ChainError e;
  const Particles& p = m.particles;
  const Bonds& b = m.bonds;
  const double alpha = test::test_material().cte;
  for (std::size_t k = 0; k < b.size(); ++k) {
    const std::size_t i = b.i[k], j = b.j[k];
    const double ri = p.radius[i], rj = p.radius[j];
    const double expected = b.rest_length[k] * (1.0 + alpha * (ri * t[i] + rj * t[j]) / (ri + rj));
    e.length = std::max(e.length, std::abs((p.position[j] - p.position[i]).norm() - expected));
    e.scale = std::max(e.scale, b.rest_length[k] * alpha * 50.0);
  }
  return e;
}

TEST(TemperatureField, FreeChainStaticEquilibriumTakesEachHalfBeamsExpansion) {
  Model m = free_chain();
  ASSERT_EQ(m.bonds.size(), kParticles - 1);  // neighbours only
  const std::vector<double> t = random_temperatures(11);
  m.particles.temperature.set_per_particle(t);
  Constraints none(std::array<FaceSettings, 6>{}, FaceLayers{}, m.particles.size());
  StaticOptions o;
  o.residual_tolerance = 1e-8;  // round-off stops the measure near 5e-10 here
  const StaticResult s = solve_static(m, none, 0.0, o);
  ASSERT_TRUE(s.converged) << "residual " << s.residual;
  // Round-off only: measured 1.1e-12 of L0 alpha 50 K; 1e-10 leaves a margin for other draws. Each
  // half at the other end's dT (or the bond at the mean dT) misses by a tenth of it or more.
  const ChainError e = chain_error(m, t);
  EXPECT_LT(e.length, 1e-10 * e.scale) << "scale " << e.scale;
}

// A source that sets one dT per particle from t = 0 on (a step), to check that the integrator
// applies a per-particle field before each force evaluation.
class StepField final : public TemperatureSource {
 public:
  explicit StepField(std::vector<double> t) : t_(std::move(t)) {}
  void apply(double, Particles& p) override { p.temperature.set_per_particle(t_); }
  double settled_time() const override { return 0.0; }
  std::string describe() const override { return "a step to one dT per particle"; }

 private:
  std::vector<double> t_;
};

TEST(TemperatureField, FreeChainDampedDynamicsSettlesOnTheSameLengths) {
  Model m = free_chain();
  const std::vector<double> t = random_temperatures(13);
  Constraints none(std::array<FaceSettings, 6>{}, FaceLayers{}, m.particles.size());
  const double dt = 0.5 * estimate_critical_time_step(m).critical;
  VerletIntegrator integrator(m, none, {DampingKind::local, 0.7}, std::make_shared<StepField>(t), dt);
  integrator.initialise();
  for (int step = 0; step < 20000; ++step) integrator.step();
  // After 20000 damped steps the transient has died to round-off: measured 4.6e-13 of L0 alpha
  // 50 K; 1e-10 as in the static test.
  const ChainError e = chain_error(m, t);
  EXPECT_LT(e.length, 1e-10 * e.scale) << "scale " << e.scale;
  // The ledger's temperature and the series' column: the field's mean.
  double mean = 0;
  for (double v : t) mean += v;
  EXPECT_NEAR(integrator.temperature_change(), mean / kParticles, 1e-12 * 50.0);
}

}  // namespace
}  // namespace cobeam
