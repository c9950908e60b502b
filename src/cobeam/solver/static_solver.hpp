#pragma once
// The quasi-static solver: the thermo-elastic equilibrium of the bonded lattice under the face
// constraints, found directly instead of by damped explicit dynamics (docs/theory/static_solver.md).
// Newton iterations on the true residual of the beam law (physics/bond_kernel), each solving the
// linearised stiffness (solver/lattice_tangent, applied bond by bond) by conjugate gradients
// preconditioned with smoothed-aggregation multigrid (solver/smoothed_aggregation). Free rigid
// motions are projected out and fixed by a gauge (solver/rigid_modes). Results are bit-identical
// for any thread count.
#include <cstdint>
#include <vector>

#include "cobeam/model/model.hpp"
#include "cobeam/solver/constraints.hpp"
#include "cobeam/solver/smoothed_aggregation.hpp"

namespace cobeam {

/// How a test or run reaches equilibrium (case spellings "explicit" and "static").
enum class SolverKind { explicit_dynamics, static_equilibrium };

enum class StaticPreconditioner { block_jacobi, multigrid };

struct StaticOptions {
  // Converged when max_i |F_i| over free translations (the tensile test's measure) and
  // max_i |M_i| / (mean radius) over free rotations are both below this fraction of the mean
  // bond force magnitude (floored at 1 % of its value in the unrelaxed start state, for loads the
  // deformation relieves completely, such as free thermal expansion). The default is ten times
  // tighter than the explicit tensile test's; round-off stops the measure at ~1e-8 in a heated,
  // nearly stress-free 30k sample (higher for more, smaller particles), see below.
  double residual_tolerance = 1e-6;
  int max_newton_iterations = 10;
  int max_linear_iterations = 5000;  // per linear solve
  // Each linear solve stops when the same measure, evaluated on its own residual, has fallen by
  // the factor the Newton step can use: 0.1 x tolerance / current measure, but no further than
  // 0.1 x the contraction of the previous Newton step (for the first step
  // `first_linear_reduction`, since the non-linearity alone leaves ~10 x strain ~ 1e-3 of the
  // load after it).
  double first_linear_reduction = 1e-5;
  // A floor (N) under the mean bond force that the residual is measured against: a solve that
  // starts near rest (a periodic cell's corrections) is judged by the load's own scale, not by
  // the round-off of a state already almost relaxed.
  double minimum_force_scale = 0;
  StaticPreconditioner preconditioner = StaticPreconditioner::multigrid;
  MultigridOptions multigrid;
};

struct StaticResult {
  bool converged = false;
  int newton_iterations = 0;             // linear solves done
  int linear_iterations = 0;             // conjugate-gradient iterations, all solves
  double residual = 0;                   // final max |F| over free translations / bond force scale
  double moment_residual = 0;            // final max |M| over free rotations / (bond force scale x mean radius)
  double linear_residual = 0;            // relative 2-norm residual reached by the last linear solve
  std::vector<double> residual_history;  // max of the two measures: start state, then after each Newton step
  std::vector<int> linear_history;       // conjugate-gradient iterations of each Newton step
  int rigid_modes = 0;                   // free rigid motions, all bodies (6 for one free body)
  std::size_t bodies = 0;                // connected components of the bond graph
  double setup_seconds = 0;              // assembly and preconditioner
  double solve_seconds = 0;              // Newton loop
  std::size_t matrix_bytes = 0;
  std::size_t preconditioner_bytes = 0;
  MultigridStats multigrid;
};

/// The mean |f_i| over the intact bonds, from the bond loads as stored (0 without one): the force
/// scale the residual is measured against.
double mean_bond_force(const Bonds& bonds);

/// Moves `model` to equilibrium at its particles' temperature field (Particles::temperature) with
/// the constraints' prescribed displacements evaluated at `time`. On return the particles hold the
/// equilibrium positions and orientations with zero velocities, and force/torque hold the bond
/// loads there (as after compute_bond_loads + gather_bond_loads, blocked components included), so
/// Constraints::record_reactions, measure_faces and zhou_particle_stress can be called as after
/// an explicit run. Starts from the model's current state (normally the stress-free reference).
/// Without constraints the increment's mean translation and mean rotation are zero.
StaticResult solve_static(Model& model, const Constraints& constraints, double time, const StaticOptions& options = {});

}  // namespace cobeam
