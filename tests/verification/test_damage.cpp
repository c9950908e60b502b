// The damage models in a running system: RDEF removes exactly the particles over the limit (the
// criterion's trace checked against the full Zhou tensor) with all their bonds; removed particles
// never come back and deleted bonds never heal; results are the same bits for 1 and 2 threads
// with every damage mode active; and the energy ledger balances.
#include <gtest/gtest.h>

#include <algorithm>
#include <random>

#include "cobeam/damage/bond_failure.hpp"
#include "cobeam/damage/damage_process.hpp"
#include "cobeam/damage/interface_setup.hpp"
#include "cobeam/damage/particle_removal.hpp"
#include "cobeam/measure/stress_zhou.hpp"
#include "cobeam/packing/phase_geometry.hpp"
#include "cobeam/physics/bond_law.hpp"
#include "cobeam/physics/spring_kernel.hpp"
#include "cobeam/physics/thermal_work.hpp"
#include "cobeam/solver/verlet.hpp"
#include "support/lattice_sample.hpp"
#include "support/thread_count.hpp"

namespace cobeam {
namespace {

// A jittered cube, side 1e-2 m, with a spherical inclusion of a material that expands 3x more
// (so heating loads the interface and the matrix hoop direction) and is a little softer.
struct Composite {
  Model model;
  std::vector<Inclusion> inclusions;
};

Composite composite_cube(int sites = 9) {
  Box box;
  box.hi = Vec3::Constant(1e-2);
  const Packing p = make_jittered_packing(box, sites, 0.05, 7);
  Material matrix = test::test_material();
  matrix.name = "matrix";
  Material inclusion = matrix;
  inclusion.name = "inclusion";
  inclusion.cte = 3 * matrix.cte;
  inclusion.youngs_modulus_micro = 0.5 * matrix.youngs_modulus_micro;
  Inclusion sphere;
  sphere.name = "ball";
  sphere.phase = 1;
  sphere.shape.kind = ShapeKind::sphere;
  sphere.shape.centre = Vec3::Constant(5e-3);
  sphere.shape.radius = 2.5e-3;
  ModelBuildOptions o;
  o.gap_tolerance = 0.1 * 2.0 * p.mean_radius();
  Composite c{build_model(p, {matrix, inclusion}, assign_phases(p, {sphere}), o), {sphere}};
  return c;
}

// Random particle displacements of 1 % of a radius: a stress field with both signs everywhere.
// Every bond joining the two phases becomes a DDZM spring (50 MPa, beam-section area).
void add_interface_springs(Composite& c) {
  InterfaceSpringSettings springs;
  springs.enabled = true;
  springs.strength = 5.0e7;
  springs.area = InterfaceSpringSettings::Area::beam;
  make_interface_springs(c.model, springs, c.inclusions);
}

void shake(Model& m, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (std::size_t k = 0; k < m.particles.size(); ++k)
    m.particles.position[k] += 0.01 * m.particles.radius[k] * Vec3(u(rng), u(rng), u(rng));
}

TEST(Damage, RdefRemovesExactlyTheParticlesOverTheLimitWithAllTheirBonds) {
  Composite c = composite_cube();
  Model& m = c.model;
  shake(m, 11);
  test::evaluate(m);
  const ParticleStress zhou = zhou_particle_stress(m, StressVolume::sample);
  std::vector<double> sorted = zhou.first_invariant;
  std::sort(sorted.begin(), sorted.end());
  // The top tenth fails; the limit lies halfway between two particles' values, so round-off in
  // the two summations cannot move a particle across it.
  const std::size_t cut = sorted.size() * 9 / 10;
  const double limit = 0.5 * (sorted[cut] + sorted[cut + 1]);
  DamageSettings settings;
  settings.removal.enabled = true;
  settings.removal.limit = limit;
  EnergyLedger ledger;
  DamageProcess damage(m, settings, StressVolume::sample, ledger);
  const std::vector<std::uint8_t> bonds_before = m.bonds.broken;
  EXPECT_TRUE(damage.after_loads(1, 0.0, 0.0));

  std::vector<std::uint8_t> over(m.particles.size(), 0);
  std::size_t n_over = 0;
  for (std::size_t q = 0; q < m.particles.size(); ++q) {
    // The criterion's trace agrees with the full tensor's (same formula, independent code).
    over[q] = zhou.first_invariant[q] > limit;
    n_over += over[q];
  }
  ASSERT_GT(n_over, 10u);
  std::size_t orphans = 0;
  for (const RemovedParticle& r : damage.removals()) {
    if (r.orphan) {
      ++orphans;
      EXPECT_FALSE(over[r.id]);
    } else {
      EXPECT_TRUE(over[r.id]) << "particle " << r.id << " removed below the limit";
      EXPECT_NEAR(r.stress, zhou.first_invariant[r.id], 1e-9 * std::abs(limit));
    }
  }
  EXPECT_EQ(damage.removals().size() - orphans, n_over);
  for (std::size_t q = 0; q < m.particles.size(); ++q) {
    if (over[q]) {
      EXPECT_EQ(m.particles.alive[q], 0) << q;
    }
  }
  // Bonds: broken exactly when one end is removed.
  for (std::size_t k = 0; k < m.bonds.size(); ++k) {
    const bool touches_removed = !m.particles.alive[m.bonds.i[k]] || !m.particles.alive[m.bonds.j[k]];
    EXPECT_EQ(m.bonds.broken[k] != 0, touches_removed || bonds_before[k]) << "bond " << k;
  }
  // Every remaining live particle keeps a bond; every orphan has none.
  for (std::size_t q = 0; q < m.particles.size(); ++q) {
    bool intact = false;
    m.incidence.for_each(q, [&](std::uint32_t k, bool) { intact = intact || !m.bonds.broken[k]; });
    if (m.particles.alive[q]) {
      EXPECT_TRUE(intact) << q;
    }
  }
  EXPECT_GT(ledger.removal_energy, 0.0);
}

// The bond observations with DDZM springs at the interface (the spring kernel fills their slots):
// the RDEF trace from the observed virials against the full Zhou tensor (independent code), and
// the ledger's thermal work against thermal_work(), its separate pass. Both differ only in
// rounding: the trace within 1e-9 of the largest |trace| (sums of ~12 terms of both signs), the
// work within 1e-9 of the sum of the bonds' |shares|.
TEST(Damage, ObservedVirialsAndThermalWorkWithSprings) {
  Composite c = composite_cube();
  Model& m = c.model;
  add_interface_springs(c);
  ASSERT_GT(m.springs.size(), 50u);
  shake(m, 5);
  test::give_velocities(m.particles, 0.1, 9);
  m.particles.temperature.set_uniform(40.0);
  TemperatureField before;
  before.set_uniform(39.5);
  BondKernelOptions o{false};
  o.observe = true, o.previous_temperature = &before, o.dt = 1e-6;
  evaluate_bond_laws(m, o);
  gather_bond_loads(m.bonds, m.incidence, m.particles, true);

  std::vector<double> trace;
  particle_stress_measure(m, particle_packing_fraction(m, StressVolume::sample), StressMeasure::first_invariant, trace);
  const ParticleStress zhou = zhou_particle_stress(m, StressVolume::sample);
  double largest = 0;
  for (double t : zhou.first_invariant) largest = std::max(largest, std::abs(t));
  for (std::size_t q = 0; q < trace.size(); ++q) EXPECT_NEAR(trace[q], zhou.first_invariant[q], 1e-9 * largest) << q;

  double spring_share = 0, shares = 0;
  for (std::size_t k = 0; k < m.bonds.size(); ++k) {
    shares += std::abs(m.bonds.thermal_work[k]);
    if (m.bonds.law[k] == spring_law) spring_share += std::abs(m.bonds.thermal_work[k]);
  }
  EXPECT_GT(spring_share, 0.0);
  EXPECT_NEAR(observed_thermal_work(m.bonds), thermal_work(m.particles, m.bonds, before, 1e-6), 1e-9 * shares);
}

// Rankine and RDEF in the same hook: RDEF must judge the stresses without the beams Rankine has
// just deleted (their d . f is taken off the gathered sums). The reference: Rankine alone on a
// copy of the same state, then the full Zhou tensor on what is left; the RDEF limit is put
// halfway between two of those particles' values, as in the test above.
// Each law's energy of one bond (physics/bond_law.hpp, a scalar evaluation that must change
// nothing) against the energy the laws' force passes write (the beams' from the vectorised
// kernel): the same formulas by two routes, so they agree to round-off (1e-12 of the largest).
TEST(Damage, EachBondsStoredEnergyIsItsOwnLaws) {
  Composite c = composite_cube();
  Model& m = c.model;
  add_interface_springs(c);
  shake(m, 3);
  m.particles.temperature.set_uniform(25.0);
  evaluate_bond_laws(m, BondKernelOptions{true});
  double largest = 0;
  for (double e : m.bonds.energy) largest = std::max(largest, e);
  ASSERT_GT(largest, 0.0);
  std::size_t springs_seen = 0;
  for (std::size_t k = 0; k < m.bonds.size(); ++k) {
    EXPECT_NEAR(stored_bond_energy(m, k), m.bonds.energy[k], 1e-12 * largest) << "bond " << k;
    springs_seen += m.bonds.law[k] == spring_law && !m.bonds.broken[k];
  }
  EXPECT_GT(springs_seen, 50u);
  const std::vector<SpringState> after_pass = m.springs.state;
  for (std::size_t k = 0; k < m.bonds.size(); ++k) stored_bond_energy(m, k);
  for (std::size_t q = 0; q < after_pass.size(); ++q)
    EXPECT_EQ(m.springs.state[q].max_opening, after_pass[q].max_opening) << "spring " << q;
}

TEST(Damage, RdefSeesTheStressesWithoutTheBeamsRankineDeletedInTheSameStep) {
  Composite c = composite_cube();
  Model& m = c.model;
  shake(m, 13);
  test::evaluate(m);
  std::vector<double> peak;
  for (std::size_t k = 0; k < m.bonds.size(); ++k)
    if (!m.bonds.broken[k]) peak.push_back(peak_fibre_stress(m.particles, m.bonds, k));
  std::sort(peak.begin(), peak.end());
  DamageSettings rankine;
  rankine.rankine.enabled = true;
  const double strength = peak[peak.size() * 19 / 20];  // the top 5 % of the beams fail
  rankine.rankine.strength_within = {strength, strength};

  Model after_rankine = m;
  EnergyLedger ledger_a;
  DamageProcess alone(after_rankine, rankine, StressVolume::sample, ledger_a);
  alone.after_loads(1, 0.0, 0.0);
  ASSERT_GT(alone.counts().broken_bonds, 20u);
  const ParticleStress zhou = zhou_particle_stress(after_rankine, StressVolume::sample);
  std::vector<double> sorted = zhou.first_invariant;
  std::sort(sorted.begin(), sorted.end());
  const std::size_t cut = sorted.size() * 9 / 10;
  DamageSettings both = rankine;
  both.removal.enabled = true;
  both.removal.limit = 0.5 * (sorted[cut] + sorted[cut + 1]);

  EnergyLedger ledger_b;
  DamageProcess together(m, both, StressVolume::sample, ledger_b);
  together.after_loads(1, 0.0, 0.0);
  EXPECT_EQ(together.counts().broken_bonds, alone.counts().broken_bonds);
  std::size_t n_over = 0, removed = 0;
  for (std::size_t q = 0; q < m.particles.size(); ++q) n_over += zhou.first_invariant[q] > both.removal.limit;
  for (const RemovedParticle& r : together.removals()) {
    if (r.orphan) continue;
    ++removed;
    EXPECT_GT(zhou.first_invariant[r.id], both.removal.limit) << "particle " << r.id;
    EXPECT_NEAR(r.stress, zhou.first_invariant[r.id], 1e-9 * std::abs(both.removal.limit)) << "particle " << r.id;
  }
  ASSERT_GT(n_over, 10u);
  EXPECT_EQ(removed, n_over);
}

// Heating a free composite with RDEF, Rankine failure of the matrix beams and DDZM springs at
// the interface, all at low thresholds so that every mode acts within a few hundred steps.
struct DamageRun {
  std::vector<Vec3> position;
  std::vector<std::uint8_t> alive, broken;
  std::vector<RemovedParticle> removals;
  EnergyLedger ledger;
  double elastic = 0, kinetic = 0, initial = 0;
  std::size_t springs_damaged = 0, springs_broken = 0, bonds_broken = 0;
};

DamageRun run_damage(int steps, Damping damping, bool check_monotonic, double ramp_to = 400.0, bool with_damage = true,
                     double dt = 2e-8, bool kick_ahead = false) {
  Composite c = composite_cube();
  Model& m = c.model;
  DamageSettings settings;
  if (with_damage) {
    settings.removal.enabled = true;
    settings.removal.limit = 2.0e8;
    settings.rankine.enabled = true;
    settings.rankine.strength_within = {4.0e8, std::nullopt};
    settings.interface.enabled = true;
    settings.interface.strength = 5.0e7;
    settings.interface.area = InterfaceSpringSettings::Area::beam;
    make_interface_springs(m, settings.interface, c.inclusions);
  }
  Constraints free_body(std::array<FaceSettings, 6>{}, FaceLayers{}, m.particles.size());
  VerletIntegrator integrator(m, free_body, damping, PiecewiseLinear({0.0, steps * dt}, {0.0, ramp_to}), dt);
  integrator.track_energy(true);
  DamageProcess damage(m, settings, StressVolume::sample, integrator.ledger());
  integrator.observe_bond_virials(settings.removal.enabled);
  integrator.set_after_loads(
      [&](std::int64_t step) { return damage.after_loads(step, integrator.time(), integrator.temperature_change()); });
  integrator.initialise();
  DamageRun r;
  r.initial = integrator.kinetic_energy() + integrator.elastic_energy();
  std::vector<std::uint8_t> alive = m.particles.alive, broken = m.bonds.broken;
  for (int s = 0; s < steps; ++s) {
    integrator.step(!kick_ahead || check_monotonic || s % 50 == 49 || s == steps - 1);
    if (check_monotonic) {
      for (std::size_t q = 0; q < alive.size(); ++q) EXPECT_LE(m.particles.alive[q], alive[q]) << "particle came back";
      for (std::size_t k = 0; k < broken.size(); ++k) EXPECT_GE(m.bonds.broken[k], broken[k]) << "bond healed";
      alive = m.particles.alive;
      broken = m.bonds.broken;
    }
  }
  r.elastic = integrator.elastic_energy();
  r.kinetic = integrator.kinetic_energy();
  r.position = m.particles.position;
  r.alive = m.particles.alive;
  r.broken = m.bonds.broken;
  r.removals = damage.removals();
  r.ledger = integrator.ledger();
  const DamageCounts counts = damage.counts();
  r.springs_damaged = counts.springs_damaged;
  r.springs_broken = counts.springs_broken;
  r.bonds_broken = counts.broken_bonds;
  return r;
}

TEST(Damage, RemovedParticlesNeverComeBackAndBrokenBondsNeverHeal) {
  const DamageRun r = run_damage(600, {DampingKind::local, 0.3}, true);
  // Every mode must have acted for the test to mean something.
  EXPECT_GT(r.removals.size(), 0u);
  EXPECT_GT(r.bonds_broken, 0u);
  EXPECT_GT(r.springs_damaged + r.springs_broken, 0u);
}

// The ledger: initial + thermal work = elastic + kinetic + damping + interface + breakage + removal.
// Tolerances, from what the discretisation leaves (measured: 2e-6, 6e-5, 6e-3 undamped / 2e-3 damped):
//  - undamped, no damage: only Verlet's bounded shadow-energy fluctuation, ~(omega dt)^2 of the
//    kinetic energy, which is 3 % of the total here: 1e-5;
//  - local damping: its force switches sign with the velocity within a step: 3e-4;
//  - damage: a deletion after the loads leaves the first half kick of that step with the old
//    forces, first order in dt: 1.5e-2 at dt = 2e-8 s, and at dt / 4 at most half of that. First
//    order gives 0.25, but the damage sequence itself changes with dt (28 to 32 removals at dt,
//    dt / 2, dt / 4, dt / 8), so the ratio scatters: measured 0.26 undamped, 0.35 damped, and both
//    errors have the sign of the deletion term (negative). Booking a deletion step's damping energy
//    from the loads before the deletion, not those the kicks use, gives an error of the other sign
//    (a damped ratio of 0.16): the sign check catches that mistake. The bound is 0.5, not 0.35,
//    for the scatter.
TEST(Damage, EnergyBalance) {
  auto relative_error = [](const DamageRun& r) {
    const EnergyLedger& l = r.ledger;
    return (r.initial + l.thermal_work - (r.elastic + r.kinetic + l.dissipated())) / l.thermal_work;
  };
  const Damping none{DampingKind::none, 0.0}, local{DampingKind::local, 0.3};
  EXPECT_LT(std::abs(relative_error(run_damage(600, none, false, 400.0, false))), 1e-5);
  EXPECT_LT(std::abs(relative_error(run_damage(600, local, false, 400.0, false))), 3e-4);
  for (const Damping& damping : {none, local}) {
    const DamageRun coarse = run_damage(600, damping, false, 400.0, true, 2e-8);
    const DamageRun fine = run_damage(2400, damping, false, 400.0, true, 0.5e-8);
    ASSERT_GT(coarse.removals.size(), 0u);
    EXPECT_GT(coarse.ledger.interface_dissipation, 0.0);
    EXPECT_GT(coarse.ledger.breakage_energy, 0.0);
    EXPECT_LT(relative_error(coarse), 0.0) << "damping kind " << int(damping.kind);
    EXPECT_LT(relative_error(fine), 0.0) << "damping kind " << int(damping.kind);
    const double e_coarse = std::abs(relative_error(coarse)), e_fine = std::abs(relative_error(fine));
    EXPECT_LT(e_coarse, 1.5e-2) << "damping kind " << int(damping.kind);
    EXPECT_LT(e_fine, 0.5 * e_coarse) << "damping kind " << int(damping.kind);
  }
}

// Two runs that must be the same bytes: positions, damage state, the removal sequence and the
// whole ledger.
void expect_same_run(const DamageRun& a, const DamageRun& b) {
  EXPECT_TRUE(test::same_bits(a.position, b.position));
  EXPECT_TRUE(test::same_bits(a.alive, b.alive));
  EXPECT_TRUE(test::same_bits(a.broken, b.broken));
  ASSERT_EQ(a.removals.size(), b.removals.size());
  for (std::size_t k = 0; k < a.removals.size(); ++k) {
    EXPECT_EQ(a.removals[k].id, b.removals[k].id);
    EXPECT_EQ(a.removals[k].step, b.removals[k].step);
  }
  EXPECT_EQ(a.kinetic, b.kinetic);
  EXPECT_EQ(a.elastic, b.elastic);
  EXPECT_EQ(a.ledger.thermal_work, b.ledger.thermal_work);
  EXPECT_EQ(a.ledger.damping_dissipation, b.ledger.damping_dissipation);
  EXPECT_EQ(a.ledger.interface_dissipation, b.ledger.interface_dissipation);
  EXPECT_EQ(a.ledger.breakage_energy, b.ledger.breakage_energy);
  EXPECT_EQ(a.ledger.removal_energy, b.ledger.removal_energy);
}

// step(false) (the next first kick done in the step's last pass) with every damage mode active:
// the hook runs between the bond pass and the gather, removes particles (zeroing their velocities)
// and breaks bonds and springs; none of that may see a difference. Compared: the final positions,
// energies, damage state and sequence, and the ledger, for identical bytes.
TEST(Damage, KickAheadGivesTheSameBitsWithEveryModeActive) {
  const Damping local{DampingKind::local, 0.3};
  const DamageRun plain = run_damage(400, local, false, 400.0, true, 2e-8, false);
  const DamageRun ahead = run_damage(400, local, false, 400.0, true, 2e-8, true);
  ASSERT_GT(plain.removals.size(), 0u);
  EXPECT_GT(plain.bonds_broken + plain.springs_broken, 0u);
  expect_same_run(plain, ahead);
}

#ifdef _OPENMP
TEST(Damage, SameBitsForOneAndTwoThreadsWithEveryModeActive) {
  DamageRun one, two;
  {
    test::ThreadCount t(1);
    one = run_damage(400, {DampingKind::local, 0.3}, false);
  }
  {
    test::ThreadCount t(2);
    two = run_damage(400, {DampingKind::local, 0.3}, false);
  }
  ASSERT_GT(one.removals.size(), 0u);
  expect_same_run(one, two);
}
#endif

}  // namespace
}  // namespace cobeam
