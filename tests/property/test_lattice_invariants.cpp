// Invariants of the bonded lattice that hold for any (seeded, random) configuration: thread-count
// independence to the last bit, Newton's third law with moment arms, objectivity under rigid motion,
// independence of the particle numbering, and the dt^2 energy error of undamped velocity Verlet.
// Every sample is built through the production path (packing -> build_model -> kernel + gather).
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <numeric>
#include <random>
#include <utility>
#include <vector>

#ifdef _OPENMP
#include <omp.h>
#endif

#include "cobeam/core/parallel.hpp"
#include "cobeam/packing/bonding.hpp"
#include "cobeam/physics/bond_kernel.hpp"
#include "cobeam/solver/constraints.hpp"
#include "cobeam/solver/damping.hpp"
#include "cobeam/solver/timestep.hpp"
#include "cobeam/solver/verlet.hpp"
#include "support/lattice_sample.hpp"
#include "support/thread_count.hpp"

namespace cobeam {
namespace {

using test::same_bits;
#ifdef _OPENMP
using test::ThreadCount;
#endif

constexpr double kSide = 0.1;  // m

/// Random displacement (up to `strain` x R per axis) and rotation (up to `angle` rad per axis) of
/// every particle, from a fixed seed, in the particle order of the given count.
struct Deformation {
  std::vector<Vec3> displacement, rotation;
};
Deformation random_deformation(std::size_t n, double radius, double strain, double angle, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  Deformation d;
  d.displacement.resize(n);
  d.rotation.resize(n);
  for (std::size_t k = 0; k < n; ++k) {
    d.displacement[k] = strain * radius * Vec3(u(rng), u(rng), u(rng));
    d.rotation[k] = angle * Vec3(u(rng), u(rng), u(rng));
  }
  return d;
}

/// Random velocities (up to 1e-3 m/s per component) and angular velocities (up to 1e-3 m/s at the
/// surface), from a fixed seed.
void give_random_velocities(Particles& p, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (std::size_t k = 0; k < p.size(); ++k) {
    p.velocity[k] = 1e-3 * Vec3(u(rng), u(rng), u(rng));
    p.angular_velocity[k] = 1e-3 / p.radius[k] * Vec3(u(rng), u(rng), u(rng));
  }
}

/// Applies deformation entry `source[k]` to particle k (identity map when `source` is empty).
void deform(Particles& p, const Deformation& d, const std::vector<std::size_t>& source = {}) {
  for (std::size_t k = 0; k < p.size(); ++k) {
    const std::size_t s = source.empty() ? k : source[k];
    p.position[k] = p.initial_position[k] + d.displacement[s];
    p.orientation[k] = quat_from_rotation_vector(d.rotation[s]) * p.orientation[k];
  }
}

/// Per-particle scales: the sum of the magnitudes of its bonds' forces and moments (read from the
/// bond buffers after a kernel call). Round-off in a particle's resultant is relative to these,
/// not to the resultant itself, which may be a small difference of large bond loads.
struct LoadScale {
  std::vector<double> force, moment;
};
LoadScale load_scale(const Model& m) {
  LoadScale s{std::vector<double>(m.particles.size(), 0.0), std::vector<double>(m.particles.size(), 0.0)};
  for (std::size_t b = 0; b < m.bonds.size(); ++b) {
    const double f = m.bonds.force_on_i[b].norm();
    s.force[m.bonds.i[b]] += f;
    s.force[m.bonds.j[b]] += f;
    s.moment[m.bonds.i[b]] += m.bonds.moment_on_i[b].norm();
    s.moment[m.bonds.j[b]] += m.bonds.moment_on_j[b].norm();
  }
  return s;
}

// The bond kernel writes one slot per bond and the gather sums each particle's bonds in CSR order,
// so neither depends on how the loops are split between threads. Compared: the particle forces and
// torques (and the per-bond buffers) of one deformed state with 1, 2 and 3 threads. Tolerance: none,
// the bytes must be identical (memcmp); any difference means an order-dependent sum crept in.
// 3 threads gives uneven static chunks on a 2-core machine, which is still legal and deterministic.
TEST(LatticeInvariants, BondLoadsAreBitIdenticalForAnyThreadCount) {
#ifndef _OPENMP
  GTEST_SKIP() << "built without OpenMP";
#else
  Model m = test::jittered_cube(kSide, 16);
  ASSERT_GT(m.particles.size(), 2000u);
  deform(m.particles, random_deformation(m.particles.size(), m.particles.mean_radius(), 1e-3, 1e-3, 11));
  m.particles.temperature.set_uniform(3.0);
  const BondKernelOptions options{true};

  std::vector<Vec3> force, torque, bond_force, bond_moment_i, bond_moment_j;
  std::vector<double> energy;
  for (int threads : {1, 2, 3}) {
    ThreadCount tc(threads);
    ASSERT_EQ(ThreadCount::in_region(), threads);
    Model run = m;  // a fresh copy for each thread count, so nothing carries over between runs
    compute_bond_loads(run.particles, run.bonds, options);
    gather_bond_loads(run.bonds, run.incidence, run.particles);
    if (threads == 1) {
      force = run.particles.force;
      torque = run.particles.torque;
      bond_force = run.bonds.force_on_i;
      bond_moment_i = run.bonds.moment_on_i;
      bond_moment_j = run.bonds.moment_on_j;
      energy = run.bonds.energy;
      continue;
    }
    EXPECT_TRUE(same_bits(run.particles.force, force)) << threads << " threads";
    EXPECT_TRUE(same_bits(run.particles.torque, torque)) << threads << " threads";
    EXPECT_TRUE(same_bits(run.bonds.force_on_i, bond_force)) << threads << " threads";
    EXPECT_TRUE(same_bits(run.bonds.moment_on_i, bond_moment_i)) << threads << " threads";
    EXPECT_TRUE(same_bits(run.bonds.moment_on_j, bond_moment_j)) << threads << " threads";
    EXPECT_TRUE(same_bits(run.bonds.energy, energy)) << threads << " threads";
  }
#endif
}

// The whole time loop (Verlet kicks and drifts, bond kernel, gather, local damping, symmetric-face
// constraints, a temperature ramp) with random initial velocities, run for 300 steps with 1 and
// with 2 threads from the same state. Compared: positions, orientations, velocities, angular
// velocities and face reactions after the run. Tolerance: none (identical bytes); the loop has no
// reductions across particles, so any difference is a thread-count dependence.
TEST(LatticeInvariants, DynamicRunIsBitIdenticalForOneAndTwoThreads) {
#ifndef _OPENMP
  GTEST_SKIP() << "built without OpenMP";
#else
  Model initial = test::jittered_cube(kSide, 12);
  ASSERT_GT(initial.particles.size(), 800u);
  const double dt = 0.5 * estimate_critical_time_step(initial).critical;
  give_random_velocities(initial.particles, 5);
  const FaceLayers layers = find_face_layers(initial.particles, initial.box, 2 * initial.particles.mean_radius());
  std::array<FaceSettings, 6> faces;
  for (int f : {0, 2, 4}) faces[static_cast<std::size_t>(f)].kind = FaceKind::symmetric;
  const int steps = 300;

  struct Result {
    Particles particles;
    std::array<Vec3, 6> reactions;
  };
  auto run = [&](int threads) {
    ThreadCount tc(threads);
    EXPECT_EQ(ThreadCount::in_region(), threads);
    Model m = initial;
    Constraints constraints(faces, layers, m.particles.size());
    VerletIntegrator integrator(m, constraints, {DampingKind::local, 0.3}, PiecewiseLinear({0, steps * dt}, {0, 20.0}),
                                dt);
    integrator.initialise();
    for (int s = 0; s < steps; ++s) integrator.step();
    return Result{m.particles, constraints.reactions()};
  };
  const Result one = run(1);
  const Result two = run(2);
  // The run must actually have moved the particles (otherwise the comparison is empty).
  double moved = 0;
  for (std::size_t k = 0; k < one.particles.size(); ++k)
    moved = std::max(moved, (one.particles.position[k] - initial.particles.position[k]).norm());
  EXPECT_GT(moved, 1e-9);
  EXPECT_TRUE(same_bits(one.particles.position, two.particles.position));
  EXPECT_TRUE(same_bits(one.particles.orientation, two.particles.orientation));
  EXPECT_TRUE(same_bits(one.particles.velocity, two.particles.velocity));
  EXPECT_TRUE(same_bits(one.particles.angular_velocity, two.particles.angular_velocity));
  EXPECT_EQ(std::memcmp(one.reactions.data(), two.reactions.data(), sizeof(one.reactions)), 0);
#endif
}

// step(false) lets the last pass of a step do the next step's first half kick (saving a pass);
// it must give the same bits as step(true). The run: random initial velocities, symmetric faces
// x, y, z = 0, a prescribed displacement ramp on x = max (so the velocity constraints carry a
// nonzero rate), local damping with the energy ledger on, and a temperature ramp; 300 steps, of
// which every seventh and the last are observed. Compared after the run: positions, orientations,
// velocities, angular velocities, loads, face reactions and the ledger. Tolerance: none (identical
// bytes); the two kicks are the same arithmetic on the same loads, only in one pass instead of two.
// Also checked: the kinetic energy is refused while the velocities are half a step ahead.
TEST(LatticeInvariants, KickAheadGivesTheSameBits) {
  Model initial = test::jittered_cube(kSide, 10);
  const double dt = 0.5 * estimate_critical_time_step(initial).critical;
  give_random_velocities(initial.particles, 9);
  const FaceLayers layers = find_face_layers(initial.particles, initial.box, 2 * initial.particles.mean_radius());
  const int steps = 300;
  std::array<FaceSettings, 6> faces;
  for (int f : {0, 2, 4}) faces[static_cast<std::size_t>(f)].kind = FaceKind::symmetric;
  faces[1].kind = FaceKind::prescribed_displacement;
  faces[1].displacement = PiecewiseLinear({0, steps * dt}, {0, 1e-4 * kSide});

  struct Result {
    Particles particles;
    std::array<Vec3, 6> reactions;
    EnergyLedger ledger;
  };
  auto run = [&](bool kick_ahead) {
    Model m = initial;
    Constraints constraints(faces, layers, m.particles.size());
    VerletIntegrator integrator(m, constraints, {DampingKind::local, 0.3}, PiecewiseLinear({0, steps * dt}, {0, 20.0}),
                                dt);
    integrator.track_energy(true);
    integrator.initialise();
    for (int s = 1; s <= steps; ++s) {
      const bool observed = !kick_ahead || s % 7 == 0 || s == steps;
      integrator.step(observed);
      EXPECT_EQ(integrator.kicked_ahead(), !observed);
      if (s == 1 && kick_ahead) {
        EXPECT_THROW(static_cast<void>(integrator.kinetic_energy()), std::exception);
      }
    }
    return Result{m.particles, constraints.reactions(), integrator.ledger()};
  };
  const Result plain = run(false);
  const Result ahead = run(true);
  double moved = 0;
  for (std::size_t k = 0; k < plain.particles.size(); ++k)
    moved = std::max(moved, (plain.particles.position[k] - initial.particles.position[k]).norm());
  EXPECT_GT(moved, 1e-9);
  EXPECT_GT(plain.ledger.damping_dissipation, 0.0);
  EXPECT_NE(plain.ledger.thermal_work, 0.0);
  EXPECT_TRUE(same_bits(plain.particles.position, ahead.particles.position));
  EXPECT_TRUE(same_bits(plain.particles.orientation, ahead.particles.orientation));
  EXPECT_TRUE(same_bits(plain.particles.velocity, ahead.particles.velocity));
  EXPECT_TRUE(same_bits(plain.particles.angular_velocity, ahead.particles.angular_velocity));
  EXPECT_TRUE(same_bits(plain.particles.force, ahead.particles.force));
  EXPECT_TRUE(same_bits(plain.particles.torque, ahead.particles.torque));
  EXPECT_EQ(std::memcmp(plain.reactions.data(), ahead.reactions.data(), sizeof(plain.reactions)), 0);
  EXPECT_EQ(plain.ledger.damping_dissipation, ahead.ledger.damping_dissipation);
  EXPECT_EQ(plain.ledger.thermal_work, ahead.ledger.thermal_work);
}

// Newton's third law with moment arms, on a lattice deformed at random (strain and rotation ~1e-2,
// plus a temperature change). Each bond satisfies F_i + F_j = 0 exactly (the gather uses -F_i for
// j) and M_i + M_j + d x F_j = 0 to round-off (the shear force is derived from moment balance with
// the current length). Compared: sum_i F_i against 0, and sum_i (M_i + x_i x F_i) against 0 (moments
// about the origin, a box corner). Tolerance 1e-12 relative to sum_i |F_i| and to
// sum_i (|M_i| + |x_i| |F_i|): the totals are sums of ~1e4 terms of those sizes that cancel, so
// their round-off is a few eps (2.2e-16) times the scale times a slowly growing factor (random-walk
// accumulation, ~sqrt(N) at worst ~100); 1e-12 is ~5000 eps, far below any real imbalance (a wrong
// sign or a missing moment arm gives O(1) relative errors, using L0 for L in the shear force
// ~strain = 1e-2). Measured: 5e-18 and 6e-18 (the resultants are far smaller than the scale).
TEST(LatticeInvariants, TotalForceAndMomentVanish) {
  Model m = test::jittered_cube(kSide, 14);
  deform(m.particles, random_deformation(m.particles.size(), m.particles.mean_radius(), 1e-2, 1e-2, 21));
  test::evaluate(m, -7.0);
  const Particles& p = m.particles;
  Vec3 force = Vec3::Zero(), moment = Vec3::Zero();
  double force_scale = 0, moment_scale = 0;
  for (std::size_t k = 0; k < p.size(); ++k) {
    force += p.force[k];
    moment += p.torque[k] + p.position[k].cross(p.force[k]);
    force_scale += p.force[k].norm();
    moment_scale += p.torque[k].norm() + p.position[k].norm() * p.force[k].norm();
  }
  std::printf("  sum F %.3g (scale %.3g, rel %.2g); sum M %.3g (scale %.3g, rel %.2g)\n", force.norm(), force_scale,
              force.norm() / force_scale, moment.norm(), moment_scale, moment.norm() / moment_scale);
  ASSERT_GT(force_scale, 0);
  EXPECT_LT(force.norm(), 1e-12 * force_scale);
  EXPECT_LT(moment.norm(), 1e-12 * moment_scale);
}

// Objectivity: x -> Q x + c and q -> Q q applied to a randomly deformed lattice must give forces
// Q F and torques Q M (the corotational law only sees relative geometry in frames carried by the
// particles). Compared: every particle's force and torque, Q = a 2.1 rad rotation about a skew
// axis, c = (0.3, -0.2, 0.5) m. Tolerance 1e-9 relative to the particle's sum of bond load
// magnitudes: the chord d = x_j - x_i is a difference of coordinates of size |c| ~ 0.5 m, so its
// round-off (~1e-16 m) is ~1e-11 of the elongation (strain 1e-3 x R ~ 4e-6 m) that sets the axial
// force; 1e-9 keeps a 100x margin while any frame error (a missed rotation) is O(1).
// Measured: 1.7e-11 (forces), 1.3e-11 (torques).
TEST(LatticeInvariants, RigidMotionRotatesEveryForceAndTorque) {
  Model m = test::jittered_cube(kSide, 14);
  const Deformation d = random_deformation(m.particles.size(), m.particles.mean_radius(), 1e-3, 1e-3, 31);
  deform(m.particles, d);
  test::evaluate(m, 4.0);
  const LoadScale scale = load_scale(m);
  const Particles before = m.particles;

  const Quat q(Eigen::AngleAxisd(2.1, Vec3(1.0, -2.0, 0.7).normalized()));
  const Mat3 rot = q.toRotationMatrix();
  const Vec3 c(0.3, -0.2, 0.5);
  for (std::size_t k = 0; k < m.particles.size(); ++k) {
    m.particles.position[k] = rot * before.position[k] + c;
    m.particles.orientation[k] = (q * before.orientation[k]).normalized();
  }
  test::evaluate(m, 4.0);
  double worst_f = 0, worst_m = 0;
  for (std::size_t k = 0; k < m.particles.size(); ++k) {
    worst_f = std::max(worst_f, (m.particles.force[k] - rot * before.force[k]).norm() / scale.force[k]);
    worst_m = std::max(worst_m, (m.particles.torque[k] - rot * before.torque[k]).norm() / scale.moment[k]);
  }
  std::printf("  worst relative force error %.2g, torque error %.2g\n", worst_f, worst_m);
  EXPECT_LT(worst_f, 1e-9);
  EXPECT_LT(worst_m, 1e-9);
}

// Numbering independence: the same packing with its particles in a random order bonds the same
// pairs (build_model re-sorts the bonds by (i, j), so some bonds are reversed and all are reordered),
// and the same deformation then gives the same force and torque on each physical particle.
// Compared: every particle's force and torque after un-permuting. Tolerance 1e-12 relative to the
// particle's sum of bond load magnitudes: a reversed bond gives the same loads up to the order of
// a few exact operations, and the gather adds a particle's ~12 bonds in a different order, which
// changes the resultant by a few eps times the sum of magnitudes (1e-12 is ~5000 eps).
// Measured: 2.8e-16 (forces), 3e-16 (torques).
TEST(LatticeInvariants, PermutingParticlesPermutesForces) {
  Box box;
  box.hi = Vec3::Constant(kSide);
  const Packing packing = make_jittered_packing(box, 14, 0.05, 3);
  ModelBuildOptions options;
  options.gap_tolerance = 0.1 * 2.0 * packing.mean_radius();
  const std::vector<std::uint8_t> phase(packing.size(), 0);

  std::vector<std::size_t> source(packing.size());  // permuted particle k is original particle source[k]
  std::iota(source.begin(), source.end(), std::size_t{0});
  std::shuffle(source.begin(), source.end(), std::mt19937_64(41));
  Packing shuffled = packing;
  for (std::size_t k = 0; k < packing.size(); ++k) {
    shuffled.centre[k] = packing.centre[source[k]];
    shuffled.radius[k] = packing.radius[source[k]];
  }

  Model a = build_model(packing, {test::test_material()}, phase, options);
  Model b = build_model(shuffled, {test::test_material()}, phase, options);
  ASSERT_EQ(a.dropped_unbonded, 0u);  // otherwise build_model renumbers and the map above is wrong
  ASSERT_EQ(b.dropped_unbonded, 0u);
  ASSERT_EQ(a.bonds.size(), b.bonds.size());

  const Deformation d = random_deformation(packing.size(), packing.mean_radius(), 1e-2, 1e-2, 43);
  deform(a.particles, d);
  deform(b.particles, d, source);
  test::evaluate(a, 6.0);
  test::evaluate(b, 6.0);
  const LoadScale scale = load_scale(a);
  double worst_f = 0, worst_m = 0;
  for (std::size_t k = 0; k < packing.size(); ++k) {
    const std::size_t s = source[k];
    worst_f = std::max(worst_f, (b.particles.force[k] - a.particles.force[s]).norm() / scale.force[s]);
    worst_m = std::max(worst_m, (b.particles.torque[k] - a.particles.torque[s]).norm() / scale.moment[s]);
  }
  std::printf("  worst relative force difference %.2g, torque difference %.2g\n", worst_f, worst_m);
  EXPECT_LT(worst_f, 1e-12);
  EXPECT_LT(worst_m, 1e-12);
}

// Undamped, unconstrained, isothermal lattice with random initial velocities and spins (strains
// ~1e-5, so the system is linear to ~1e-5): velocity Verlet is symplectic, so the total energy
// E = kinetic + elastic does not drift but oscillates with an amplitude O(dt^2).
// Reference: for one mode of frequency w, Verlet conserves the shadow energy
//   H~ = p^2/2 + (w^2 q^2/2)(1 - (w dt)^2/4),
// so |E(t) - E(0)| <= x/(1 - x) E_mode with x = (w dt)^2/4; summed over modes this gives the bound
//   max |E(t) - E(0)| / E(0) <= x/(1 - x),  x = (w_max dt)^2/4 = f^2 for dt = f * 2/w_max.
// We assert it with w_max from the power-iteration estimate (200 iterations, explicit so a change
// of the default does not loosen the test), which converges from below (60 vs 2000 iterations
// differed by 0.2% in dt_crit here), so 10% is added to x: 0.046 for f = 0.2, 0.011 for f = 0.1.
// Measured: 0.0132 and 0.00325. The measured maximum is a sizeable part of the bound because every
// mode starts at q = 0, so all modes' errors have the same sign, and random particle velocities put
// most energy in the high modes; the maximum occurs within the first quarter period of those modes
// (step ~5), and later the error only oscillates.
// Drift: the mean |E(t) - E(0)|/E(0) over the last quarter of the run must equal the mean over the
// second quarter to within 5% of the maximum (measured: 3e-4 of it); a non-symplectic error would
// grow linearly in t instead.
// The dt^2 law: both runs cover the same physical time and are sampled at the same instants (every
// step of the f = 0.2 run, every second step of the f = 0.1 run), and the leading error term is the
// same function of the (converged) trajectory times dt^2, so the ratio of the maximum errors tends
// to 4. From the one-mode formula the next term makes it 4 (1 - x2)/(1 - 4 x2) ~ 4 (1 + 3 x2), with
// x2 the energy-weighted (w dt)^2/4 of the f = 0.1 run (~2 x 0.00325 here), i.e. ~4.08; measured
// 4.066, the same to 1e-3 for four velocity seeds. We accept 3.7 to 4.4: the O(dt^4) term can
// raise the ratio by up to 3 x 0.011 x 4 ~ 0.13, the maximum over samples can shift by a few
// percent between runs, and a first-order error (a lost half kick, a wrong rotation update) gives a
// ratio near 2 or far from 4.
TEST(LatticeInvariants, UndampedEnergyErrorIsBoundedAndScalesAsDtSquared) {
  Model initial = test::jittered_cube(kSide, 10);
  ASSERT_GT(initial.particles.size(), 400u);
  const TimeStepEstimate estimate = estimate_critical_time_step(initial, 200);
  const double r_mean = initial.particles.mean_radius();
  // Velocity amplitude giving strains ~1e-5 over one characteristic time sqrt(m/k_n).
  const double v0 = 1e-5 * 2.0 * r_mean / estimate.characteristic;
  {
    Particles& p = initial.particles;
    std::mt19937_64 rng(51);
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    Vec3 momentum = Vec3::Zero();
    double mass = 0;
    for (std::size_t k = 0; k < p.size(); ++k) {
      p.velocity[k] = v0 * Vec3(u(rng), u(rng), u(rng));
      p.angular_velocity[k] = v0 / p.radius[k] * Vec3(u(rng), u(rng), u(rng));
      momentum += p.mass[k] * p.velocity[k];
      mass += p.mass[k];
    }
    for (Vec3& v : p.velocity) v -= momentum / mass;  // no rigid drift: all energy is in the modes
  }
  const std::array<FaceSettings, 6> free_faces{};
  const int coarse_steps = 400;
  const double duration = coarse_steps * 0.2 * estimate.critical;

  struct EnergyError {
    double max = 0, mean_second_quarter = 0, mean_last_quarter = 0;
  };
  auto measure = [&](double f, int sample_every) {
    Model m = initial;
    Constraints none(free_faces, FaceLayers{}, m.particles.size());
    VerletIntegrator integrator(m, none, {DampingKind::none, 0.0}, PiecewiseLinear::constant(0.0),
                                f * estimate.critical);
    integrator.initialise();
    const double e0 = integrator.kinetic_energy() + integrator.elastic_energy();
    EnergyError err;
    const int quarter = coarse_steps / 4;
    for (int sample = 1; sample <= coarse_steps; ++sample) {
      for (int s = 0; s < sample_every; ++s) integrator.step();
      const double e = std::abs(integrator.kinetic_energy() + integrator.elastic_energy() - e0) / e0;
      err.max = std::max(err.max, e);
      if (sample > quarter && sample <= 2 * quarter) err.mean_second_quarter += e / quarter;
      if (sample > 3 * quarter) err.mean_last_quarter += e / quarter;
    }
    EXPECT_NEAR(integrator.time(), duration, 1e-9 * duration);
    return err;
  };
  const EnergyError coarse = measure(0.2, 1);
  const EnergyError fine = measure(0.1, 2);
  const double ratio = coarse.max / fine.max;
  std::printf("  N %zu, dt_crit %.4g s, %d samples over %.3g s\n", initial.particles.size(), estimate.critical,
              coarse_steps, duration);
  for (const auto& [f, e] : {std::pair{0.2, coarse}, std::pair{0.1, fine}})
    std::printf("  f = %.1f: max |dE|/E0 %.4g, mean 2nd quarter %.4g, mean last quarter %.4g\n", f, e.max,
                e.mean_second_quarter, e.mean_last_quarter);
  std::printf("  ratio of maxima %.4f\n", ratio);
  EXPECT_LT(coarse.max, 1.1 * 0.04 / (1 - 1.1 * 0.04));
  EXPECT_LT(fine.max, 1.1 * 0.01 / (1 - 1.1 * 0.01));
  for (const EnergyError& e : {coarse, fine})
    EXPECT_LT(std::abs(e.mean_last_quarter - e.mean_second_quarter), 0.05 * e.max);
  EXPECT_GT(ratio, 3.7);
  EXPECT_LT(ratio, 4.4);
}

}  // namespace
}  // namespace cobeam
