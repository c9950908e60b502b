// The quasi-static solver (solver/static_solver) against the beam law it linearises, against fully
// relaxed explicit dynamics (constrained and free bodies, and the tensile test), against the exact
// answer of free thermal expansion; its rigid-motion handling, preconditioners and determinism.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstring>

#ifdef _OPENMP
#include <omp.h>
#endif

#include "cobeam/calibrate/tensile_test.hpp"
#include "cobeam/core/parallel.hpp"
#include "cobeam/measure/face_measure.hpp"
#include "cobeam/measure/stress_zhou.hpp"
#include "cobeam/solver/beam_tangent.hpp"
#include "cobeam/solver/static_solver.hpp"
#include "cobeam/solver/timestep.hpp"
#include "cobeam/solver/verlet.hpp"
#include "support/lattice_sample.hpp"
#include "support/thread_count.hpp"

namespace cobeam {
namespace {

// The model at a uniform dT, then solve_static.
StaticResult solve_static_at(Model& m, const Constraints& c, double temperature_change, double time,
                             const StaticOptions& o) {
  m.particles.temperature.set_uniform(temperature_change);
  return solve_static(m, c, time, o);
}

using test::same_bits;
#ifdef _OPENMP
using test::ThreadCount;
#endif

using Mat12 = Eigen::Matrix<double, 12, 12>;
using Vec12 = Eigen::Matrix<double, 12, 1>;

Mat12 full_tangent(const BeamTangent& t) {
  Mat12 k;
  k << t.ii, t.ij, t.ij.transpose(), t.jj;
  return k;
}

/// Loads of a two-particle model as (F_i, M_i / l, F_j, M_j / l).
Vec12 pair_loads(Model& m, double l) {
  test::evaluate(m);
  Vec12 f;
  for (int e = 0; e < 2; ++e) {
    f.segment<3>(6 * e) = m.particles.force[static_cast<std::size_t>(e)];
    f.segment<3>(6 * e + 3) = m.particles.torque[static_cast<std::size_t>(e)] / l;
  }
  return f;
}

/// Residual measures of the static solver, from the particles' current loads: max |F| and
/// max |M| / mean radius over the free components, over the mean bond force magnitude.
struct Residual {
  double force = 0, moment = 0;
  double max() const { return std::max(force, moment); }
};
Residual residual_of(const Model& m, const Constraints& c) {
  double bond = 0;
  for (const Vec3& f : m.bonds.force_on_i) bond += f.norm();
  bond /= static_cast<double>(m.bonds.size());
  const double radius = m.particles.mean_radius();
  Residual r;
  for (std::size_t k = 0; k < m.particles.size(); ++k) {
    Vec3 f = m.particles.force[k], t = m.particles.torque[k];
    for (int a = 0; a < 3; ++a) {
      if (c.translation_mask(k) & (1u << a)) f[a] = 0;
      if (c.rotation_mask(k) & (1u << a)) t[a] = 0;
    }
    r.force = std::max(r.force, f.norm() / bond);
    r.moment = std::max(r.moment, t.norm() / (bond * radius));
  }
  return r;
}

/// Damped explicit relaxation (local damping 0.7, the load ramped over 200 steps) until both
/// residual measures are below `tolerance`, checked every 50 steps.
std::int64_t relax_explicitly(Model& m, Constraints& c, const PiecewiseLinear& temperature, double dt,
                              double tolerance) {
  VerletIntegrator integrator(m, c, {DampingKind::local, 0.7}, temperature, dt);
  integrator.initialise();
  for (std::int64_t step = 1; step <= 200000; ++step) {
    integrator.step();
    if (step > 200 && step % 50 == 0 && residual_of(m, c).max() < tolerance) return step;
  }
  return -1;
}

double max_norm(const std::vector<Vec3>& v) {
  double m = 0;
  for (const Vec3& x : v) m = std::max(m, x.norm());
  return m;
}

std::vector<Vec3> displacements(const Particles& p) {
  std::vector<Vec3> u(p.size());
  for (std::size_t k = 0; k < p.size(); ++k) u[k] = p.position[k] - p.initial_position[k];
  return u;
}

/// Rotation vector of each particle relative to `reference` orientations.
std::vector<Vec3> rotations(const Particles& p, const std::vector<Quat>& reference) {
  std::vector<Vec3> r(p.size());
  for (std::size_t k = 0; k < p.size(); ++k) {
    const Eigen::AngleAxisd a(p.orientation[k] * reference[k].conjugate());
    r[k] = a.angle() * a.axis();
  }
  return r;
}

Vec3 mean(const std::vector<Vec3>& v) {
  Vec3 s = Vec3::Zero();
  for (const Vec3& x : v) s += x;
  return s / static_cast<double>(v.size());
}

double max_stress_difference(const ParticleStress& a, const ParticleStress& b, double* scale) {
  double diff = 0, size = 0;
  for (std::size_t k = 0; k < a.tensor.size(); ++k) {
    diff = std::max(diff, (a.tensor[k] - b.tensor[k]).norm());
    size = std::max(size, b.tensor[k].norm());
  }
  *scale = size;
  return diff;
}

std::array<FaceSettings, 6> corner_faces() {
  std::array<FaceSettings, 6> faces;
  for (int f : {0, 2, 4}) faces[static_cast<std::size_t>(f)].kind = FaceKind::symmetric;
  return faces;
}

// The tangent of solver/beam_tangent.hpp is the derivative of the beam law the kernel evaluates
// (through the production path: particles, quaternions, kernel, gather), here at a stress-free
// state turned by a large rigid rotation so that no axis is special. Central differences with a
// step of 1e-7 of the radius (or rad) have truncation error ~1e-14 and round-off ~1e-9 relative,
// so 1e-6 is a clean pass. The tangent is symmetric and the six rigid motions are its null space
// (round-off: 1e-12 of |K|).
TEST(StaticSolver, TangentIsTheDerivativeOfTheBeamLaw) {
  const double r = 1e-3;
  Model m = test::two_particle_model(r, Vec3(1.0, 0.4, -0.3));
  const Quat turn(Eigen::AngleAxisd(0.9, Vec3(0.2, -1.0, 0.5).normalized()));
  for (std::size_t k = 0; k < 2; ++k) {
    m.particles.position[k] = turn * m.particles.position[k];
    m.particles.initial_position[k] = m.particles.position[k];
    m.particles.orientation[k] = turn * m.particles.orientation[k];
  }
  const double l = r;  // the solver's rotation scale: the mean radius
  const Vec3 d = m.particles.position[1] - m.particles.position[0];
  const BeamStiffness k{m.bonds.axial_stiffness[0], m.bonds.bending_stiffness[0], m.bonds.torsion_stiffness[0]};
  const Mat12 analytic = full_tangent(beam_tangent(d.normalized(), d.norm(), k, l));

  const double h = 1e-7 * r;
  Mat12 numeric;
  for (int c = 0; c < 12; ++c) {
    Vec12 diff = Vec12::Zero();
    for (double sign : {1.0, -1.0}) {
      Model w = m;
      const auto particle = static_cast<std::size_t>(c / 6);
      const int dof = c % 6;
      if (dof < 3) {
        w.particles.position[particle][dof] += sign * h;
      } else {
        Vec3 theta = Vec3::Zero();
        theta[dof - 3] = sign * h / l;
        w.particles.orientation[particle] = quat_from_rotation_vector(theta) * w.particles.orientation[particle];
      }
      diff += sign * pair_loads(w, l);
    }
    numeric.col(c) = -diff / (2 * h);  // K = -dF/dq
  }
  EXPECT_LT((analytic - numeric).norm(), 1e-6 * analytic.norm());
  EXPECT_LT((analytic - analytic.transpose()).norm(), 1e-14 * analytic.norm());
  Eigen::Matrix<double, 12, 6> rigid = Eigen::Matrix<double, 12, 6>::Zero();
  for (int e = 0; e < 2; ++e) {
    const Vec3 x = m.particles.position[static_cast<std::size_t>(e)];
    rigid.block<3, 3>(6 * e, 0) = Mat3::Identity();
    rigid.block<3, 3>(6 * e, 3) = -cross_matrix(x);  // u = omega x x
    rigid.block<3, 3>(6 * e + 3, 3) = l * Mat3::Identity();
  }
  EXPECT_LT((analytic * rigid).norm(), 1e-12 * analytic.norm() * rigid.norm());
}

// Symmetric x/y/z_min faces, a prescribed displacement of the x_max face and a temperature rise
// together, on ~500 particles: the static solution against explicit dynamics relaxed until both
// residual measures are below 1e-9 (explicit dynamics cannot go much lower: its residual levels
// off at ~2.5e-10, the round-off of the time integration; the static solve also stops at 1e-9).
// Both are then equilibria to within that residual, and two such states differ by about the
// residual over the sample's softest stiffness: measured 1.4e-10 of the largest displacement,
// 3.5e-10 of the largest particle stress and 4e-11 of the reaction. Tolerances 1e-8 leave a
// factor ~30 for other platforms, while any real disagreement (a wrong tangent sign, a lost
// constraint, a thermal load off by a bond) is O(1). The reactions are the blocked components of
// the bond loads at the solution, so they must agree as well, and balance: x_min and x_max carry
// opposite x reactions (no other x support; measured 4e-12 relative, tolerance 1e-10).
TEST(StaticSolver, MatchesFullyRelaxedExplicitDynamics) {
  Model explicit_model = test::jittered_cube(0.02, 10);
  ASSERT_GT(explicit_model.particles.size(), 400u);
  const Particles& p0 = explicit_model.particles;
  const FaceLayers layers = find_face_layers(p0, explicit_model.box, 2 * p0.mean_radius());
  const double dt = 0.5 * estimate_critical_time_step(explicit_model).critical;
  const double ramp = 200 * dt, u = 1e-4 * measure_faces(p0, layers).gauge_length.x(), dT = 10;
  std::array<FaceSettings, 6> faces = corner_faces();
  faces[1].kind = FaceKind::prescribed_displacement;
  faces[1].displacement = PiecewiseLinear({0, ramp}, {0, u});
  const PiecewiseLinear temperature({0, ramp}, {0, dT});
  Model static_model = explicit_model;

  Constraints explicit_constraints(faces, layers, p0.size());
  ASSERT_GT(relax_explicitly(explicit_model, explicit_constraints, temperature, dt, 1e-9), 0);
  const ParticleStress explicit_stress = zhou_particle_stress(explicit_model);

  Constraints static_constraints(faces, layers, p0.size());
  StaticOptions o;
  o.residual_tolerance = 1e-9;
  const StaticResult s = solve_static_at(static_model, static_constraints, dT, ramp, o);
  ASSERT_TRUE(s.converged) << "residual " << s.residual;
  EXPECT_LE(s.newton_iterations, 4);
  EXPECT_EQ(s.rigid_modes, 0);
  static_constraints.record_reactions(static_model.particles);
  const ParticleStress static_stress = zhou_particle_stress(static_model);

  const std::vector<Vec3> ue = displacements(explicit_model.particles), us = displacements(static_model.particles);
  double du = 0;
  for (std::size_t k = 0; k < ue.size(); ++k) du = std::max(du, (ue[k] - us[k]).norm());
  EXPECT_LT(du, 1e-8 * max_norm(us));
  double stress_scale = 0;
  const double stress_difference = max_stress_difference(static_stress, explicit_stress, &stress_scale);
  EXPECT_LT(stress_difference, 1e-8 * stress_scale);
  const Vec3 re = explicit_constraints.reactions()[1], rs = static_constraints.reactions()[1];
  EXPECT_LT(rs.x(), 0);  // the support holds the sample back: the thermal strain 2.25e-4 exceeds 1e-4
  EXPECT_NEAR(rs.x(), re.x(), 1e-8 * std::abs(re.x()));
  EXPECT_NEAR(static_constraints.reactions()[0].x(), -rs.x(), 1e-10 * std::abs(rs.x()));
  // Velocities are zero and the particles' loads are the bond loads at the solution.
  EXPECT_EQ(max_norm(static_model.particles.velocity), 0.0);
  EXPECT_LT(residual_of(static_model, static_constraints).max(), o.residual_tolerance);
}

// A homogeneous free body heated by dT: the exact equilibrium is the homothety
// x -> x + alpha dT (x - c) with unchanged orientations (docs/theory/thermal_expansion.md), c fixed by the
// solver's gauge (zero mean translation) at the centroid. Only round-off separates the solver's
// answer from it: measured 1e-11 of the largest displacement and 5e-11 of alpha dT in rotation,
// tolerance 1e-9. The CTE measured from the face layers is then alpha (measured 5e-13 relative)
// and the bond forces vanish (5e-12 of the misfit force k_n L0 alpha dT).
TEST(StaticSolver, FreeThermalExpansionIsTheExactHomothety) {
  Model m = test::jittered_cube(0.02, 10);
  const Particles& p = m.particles;
  const std::vector<Quat> q0 = p.orientation;
  const FaceLayers layers = find_face_layers(p, m.box, 2 * p.mean_radius());
  Constraints free_faces(std::array<FaceSettings, 6>{}, layers, p.size());
  const double dT = 10, alpha = m.materials[0].cte;
  const double misfit = m.bonds.axial_stiffness[0] * m.bonds.rest_length[0] * alpha * dT;
  StaticOptions o;
  o.residual_tolerance = 1e-8;
  const StaticResult s = solve_static_at(m, free_faces, dT, 0.0, o);
  ASSERT_TRUE(s.converged) << "residual " << s.residual;
  EXPECT_EQ(s.rigid_modes, 6);

  const Vec3 c = mean(p.initial_position);
  double error = 0, size = 0;
  for (std::size_t k = 0; k < p.size(); ++k) {
    const Vec3 exact = alpha * dT * (p.initial_position[k] - c);
    error = std::max(error, (p.position[k] - p.initial_position[k] - exact).norm());
    size = std::max(size, exact.norm());
  }
  EXPECT_LT(error, 1e-9 * size);
  EXPECT_LT(max_norm(rotations(p, q0)), 1e-9 * alpha * dT);
  const Vec3 cte = macro_cte(measure_faces(p, layers), dT);
  for (int a = 0; a < 3; ++a) EXPECT_NEAR(cte[a], alpha, 1e-9 * alpha) << "axis " << a;
  EXPECT_LT(max_norm(m.bonds.force_on_i), 1e-8 * misfit);
}

// A free body under a self-equilibrated load that bends and twists it: the bonds of the x < L/2
// half expand three times as much as the rest. The six rigid motions are the null space; the
// solver keeps its iterates orthogonal to them and fixes the gauge "mean translation and mean
// rotation zero". Checked: (1) the gauge holds (the translation to round-off, measured 4e-15 of
// the largest displacement, tolerance 1e-13; the rotation to the second-order error of composing
// rotation increments, measured 6e-10 of the largest rotation, tolerance 1e-8), and (2) the rigid
// modes did not pollute the deformation: explicit dynamics, relaxed to 1e-9, drifts (here by
// 6e-6 rad), but once that rigid motion is undone its positions agree with the static ones to
// 6e-10 of the largest displacement, and the particles' mean and von Mises stresses (invariant
// under the drift) to 3e-11 of the largest von Mises stress; tolerances 1e-8.
TEST(StaticSolver, FreeBodyHasNoRigidDriftAndMatchesExplicitDynamics) {
  Model explicit_model = test::jittered_cube(0.02, 10);
  for (std::size_t k = 0; k < explicit_model.bonds.size(); ++k) {
    const Particles& p = explicit_model.particles;
    if (p.position[explicit_model.bonds.i[k]].x() < 0.01 && p.position[explicit_model.bonds.j[k]].x() < 0.01)
      explicit_model.bonds.cte[k] *= 3;
  }
  const FaceLayers layers = find_face_layers(explicit_model.particles, explicit_model.box, 0);
  const std::vector<Quat> q0 = explicit_model.particles.orientation;
  const double dt = 0.5 * estimate_critical_time_step(explicit_model).critical, ramp = 200 * dt, dT = 10;
  Model static_model = explicit_model;

  Constraints none(std::array<FaceSettings, 6>{}, layers, explicit_model.particles.size());
  ASSERT_GT(relax_explicitly(explicit_model, none, PiecewiseLinear({0, ramp}, {0, dT}), dt, 1e-9), 0);
  const ParticleStress explicit_stress = zhou_particle_stress(explicit_model);
  StaticOptions o;
  o.residual_tolerance = 1e-9;
  const StaticResult s = solve_static_at(static_model, none, dT, 0.0, o);
  ASSERT_TRUE(s.converged) << "residual " << s.residual;
  EXPECT_EQ(s.rigid_modes, 6);

  const std::vector<Vec3> us = displacements(static_model.particles), rs = rotations(static_model.particles, q0);
  EXPECT_LT(mean(us).norm(), 1e-13 * max_norm(us));
  EXPECT_LT(mean(rs).norm(), 1e-8 * max_norm(rs));

  // The explicit answer moved by the rigid motion that makes its mean translation and mean
  // rotation zero (its drift is tiny, but its square would show at this accuracy). Particle
  // stresses are compared through their invariants, which a rigid rotation leaves alone.
  const Particles& pe = explicit_model.particles;
  const Mat3 undo = quat_from_rotation_vector(-mean(rotations(pe, q0))).toRotationMatrix();
  const Vec3 ce = mean(pe.position), c0 = mean(pe.initial_position);
  double du = 0;
  for (std::size_t k = 0; k < pe.size(); ++k) {
    const Vec3 aligned = c0 + undo * (pe.position[k] - ce);
    du = std::max(du, (aligned - static_model.particles.position[k]).norm());
  }
  EXPECT_LT(du, 1e-8 * max_norm(us));
  const ParticleStress static_stress = zhou_particle_stress(static_model);
  double dmean = 0, dmises = 0, scale = 0;
  for (std::size_t k = 0; k < pe.size(); ++k) {
    dmean = std::max(dmean, std::abs(static_stress.mean[k] - explicit_stress.mean[k]));
    dmises = std::max(dmises, std::abs(static_stress.von_mises[k] - explicit_stress.von_mises[k]));
    scale = std::max(scale, static_stress.von_mises[k]);
  }
  EXPECT_LT(dmean, 1e-8 * scale);
  EXPECT_LT(dmises, 1e-8 * scale);
}

// The calibration's tensile test with solver = static against the explicit default, both to the
// tensile test's residual criterion 1e-5 (each stops somewhere below it). On this 250-particle
// sample E differs by at most 2e-7 relative and nu by 1e-7 over the three axes. The tolerances,
// 1e-5 relative on E and 1e-5 on nu, are what a residual of 1e-5 of the mean bond force can move
// them, and far below the calibration's own tolerance (0.005 on nu).
TEST(StaticSolver, TensileTestGivesTheExplicitModuli) {
  Box box;
  box.hi = Vec3::Constant(0.02);
  const Packing packing = make_jittered_packing(box, 8, 0.05, 9);
  ModelBuildOptions build;
  build.gap_tolerance = 0.1 * 2 * packing.mean_radius();
  const Model m = build_model(packing, {test::test_material()}, std::vector<std::uint8_t>(packing.size(), 0), build);
  TensileOptions explicit_options, static_options;
  static_options.solver = SolverKind::static_equilibrium;
  for (int axis = 0; axis < 3; ++axis) {
    const TensileResult e = tensile_test(m, axis, explicit_options);
    const TensileResult s = tensile_test(m, axis, static_options);
    ASSERT_TRUE(e.converged && s.converged) << "axis " << axis;
    EXPECT_LT(s.residual, static_options.residual_tolerance);
    EXPECT_EQ(s.steps, 0);
    EXPECT_GT(s.linear_iterations, 0);
    EXPECT_NEAR(s.youngs_modulus, e.youngs_modulus, 1e-5 * e.youngs_modulus) << "axis " << axis;
    EXPECT_NEAR(s.poisson_ratio, e.poisson_ratio, 1e-5) << "axis " << axis;
  }
}

// A pair of particles bonded to each other and to nothing else (a packing defect) is a body of its
// own; here it sits in the prescribed x_max layer of a tensile test, so the constraints block some
// of its rigid motions and leave the others free. The solver must find those (its own null space)
// or the conjugate gradients break down. With them, the pair simply follows the face, carries no
// load, and the rest of the sample and its reactions are those of the same test without the pair
// (measured: positions 3e-12 of the largest displacement apart, reactions 6e-13; tolerance 1e-9,
// both solves being converged to a residual of 1e-10).
TEST(StaticSolver, FloatingClusterIsABodyOfItsOwn) {
  Box box;
  box.hi = Vec3::Constant(0.02);
  Packing packing = make_jittered_packing(box, 8, 0.05, 9);
  ModelBuildOptions build;
  build.gap_tolerance = 0.1 * 2 * packing.mean_radius();
  const std::vector<Material> materials{test::test_material()};
  const Model alone = build_model(packing, materials, std::vector<std::uint8_t>(packing.size(), 0), build);
  const double r = packing.mean_radius();
  for (double dy : {-r, r}) {  // outside the box, in the x_max layer
    packing.centre.push_back(Vec3(box.hi.x() + 3 * r, 0.01 + dy, 0.01));
    packing.radius.push_back(r);
  }
  const Model with_pair = build_model(packing, materials, std::vector<std::uint8_t>(packing.size(), 0), build);
  ASSERT_EQ(with_pair.particles.size(), alone.particles.size() + 2);
  ASSERT_EQ(with_pair.bonds.size(), alone.bonds.size() + 1);

  std::array<FaceSettings, 6> faces = corner_faces();
  faces[1].kind = FaceKind::prescribed_displacement;
  faces[1].displacement = PiecewiseLinear::constant(2e-6);
  StaticOptions o;
  o.residual_tolerance = 1e-10;
  std::vector<Model> models{alone, with_pair};
  std::vector<Constraints> constraints;
  std::vector<StaticResult> results;
  for (Model& m : models) {
    const FaceLayers layers = find_face_layers(m.particles, m.box, 2 * r);
    constraints.emplace_back(faces, layers, m.particles.size());
    results.push_back(solve_static_at(m, constraints.back(), 0.0, 0.0, o));
    ASSERT_TRUE(results.back().converged) << "residual " << results.back().residual;
    constraints.back().record_reactions(m.particles);
  }
  EXPECT_EQ(results[0].bodies, 1u);
  EXPECT_EQ(results[0].rigid_modes, 0);
  EXPECT_EQ(results[1].bodies, 2u);
  // Both particles have x blocked; the pair lies along y: y and z translations, the rotation about
  // x and the one about y (which moves them along z only) stay free.
  EXPECT_EQ(results[1].rigid_modes, 4);
  const Particles &a = models[0].particles, &b = models[1].particles;
  double du = 0, size = 0;
  for (std::size_t k = 0; k < a.size(); ++k) {
    du = std::max(du, (a.position[k] - b.position[k]).norm());
    size = std::max(size, (a.position[k] - a.initial_position[k]).norm());
  }
  EXPECT_LT(du, 1e-9 * size);
  for (std::size_t k = a.size(); k < b.size(); ++k)
    EXPECT_NEAR(b.position[k].x() - b.initial_position[k].x(), 2e-6, 1e-12) << "pair particle " << k;
  const double reaction = constraints[0].reactions()[1].x();
  EXPECT_NEAR(constraints[1].reactions()[1].x(), reaction, 1e-9 * std::abs(reaction));
}

// Block-Jacobi and multigrid preconditioning solve the same equations (here heating with three
// symmetric faces and a fixed y_max face): their answers agree to the residual tolerance 1e-10
// (measured 2e-12 of the largest displacement apart, tolerance 1e-8), while multigrid needs
// several times fewer iterations even on this small sample (27 against 197).
TEST(StaticSolver, PreconditionersAgree) {
  Model a = test::jittered_cube(0.02, 10);
  const FaceLayers layers = find_face_layers(a.particles, a.box, 2 * a.particles.mean_radius());
  std::array<FaceSettings, 6> faces = corner_faces();
  faces[3].kind = FaceKind::fixed;
  faces[3].displacement = PiecewiseLinear::constant(0.0);
  const Constraints c(faces, layers, a.particles.size());
  Model b = a;
  StaticOptions o;
  o.residual_tolerance = 1e-10;
  const StaticResult mg = solve_static_at(a, c, 10.0, 0.0, o);
  o.preconditioner = StaticPreconditioner::block_jacobi;
  const StaticResult bj = solve_static_at(b, c, 10.0, 0.0, o);
  ASSERT_TRUE(mg.converged && bj.converged);
  EXPECT_LT(3 * mg.linear_iterations, bj.linear_iterations);
  const std::vector<Vec3> ua = displacements(a.particles), ub = displacements(b.particles);
  double d = 0;
  for (std::size_t k = 0; k < ua.size(); ++k) d = std::max(d, (ua[k] - ub[k]).norm());
  EXPECT_LT(d, 1e-8 * max_norm(ua));
}

// Every loop of the solver writes disjoint slots or reduces fixed chunks in a fixed order, so the
// answer is the same bits for 1 and 2 threads (memcmp, no tolerance), for a constrained tensile
// load with heating and for a free body (which adds the rigid-motion projections).
TEST(StaticSolver, BitIdenticalForOneAndTwoThreads) {
#ifndef _OPENMP
  GTEST_SKIP() << "built without OpenMP";
#else
  const Model m = test::jittered_cube(0.02, 6);
  const FaceLayers layers = find_face_layers(m.particles, m.box, 2 * m.particles.mean_radius());
  StaticOptions o;
  o.multigrid.coarsest_nodes = 10;  // three levels even on this small sample
  std::array<FaceSettings, 6> tension = corner_faces();
  tension[1].kind = FaceKind::prescribed_displacement;
  tension[1].displacement = PiecewiseLinear::constant(2e-6);
  for (const auto& faces : {tension, std::array<FaceSettings, 6>{}}) {
    const Constraints c(faces, layers, m.particles.size());
    std::vector<Model> runs;
    for (int threads : {1, 2}) {
      ThreadCount tc(threads);
      runs.push_back(m);
      const StaticResult s = solve_static_at(runs.back(), c, 10.0, 0.0, o);
      ASSERT_TRUE(s.converged);
    }
    const Particles &a = runs[0].particles, &b = runs[1].particles;
    EXPECT_TRUE(same_bits(a.position, b.position));
    EXPECT_TRUE(same_bits(a.orientation, b.orientation));
    EXPECT_TRUE(same_bits(a.force, b.force));
    EXPECT_TRUE(same_bits(a.torque, b.torque));
  }
#endif
}

}  // namespace
}  // namespace cobeam
