#pragma once
// Virtual tensile test on a box sample (docs/theory/calibration.md, Leclerc's procedure): symmetric faces on
// x=0, y=0, z=0, an imposed normal displacement on the loaded axis' max face (strain ~1e-4, ramped),
// the other two max faces free. Explicit dynamics with local damping relaxes the sample until the
// residual criterion holds, or the static solver finds the equilibrium directly; then
// E = sigma / eps_axial and nu = -(eps_lat1 + eps_lat2) / (2 eps_axial).
#include <cstdint>

#include "cobeam/model/model.hpp"
#include "cobeam/solver/damping.hpp"
#include "cobeam/solver/static_solver.hpp"

namespace cobeam {

struct TensileOptions {
  SolverKind solver = SolverKind::explicit_dynamics;
  StaticOptions static_solver;       // static only; its residual_tolerance is replaced by the one below
  double strain = 1e-4;              // imposed axial strain (of the gauge length)
  double safety_factor = 0.5;        // dt = safety_factor x critical estimate
  Damping damping{DampingKind::local, 0.7};
  double ramp_transits = 5;          // ramp time, in estimated wave transits of the loaded length
  // Converged when max_i |F_i| over unconstrained DOFs (bond + damping loads) is below this
  // fraction of the mean bond force magnitude (static: and the same for the moments, see
  // StaticOptions::residual_tolerance). Explicit only: the dynamics settings above and below.
  double residual_tolerance = 1e-5;
  std::int64_t max_steps = 200000;
  std::int64_t check_every = 50;
};

struct TensileResult {
  int axis = 0;
  double youngs_modulus = 0;   // Pa
  double poisson_ratio = 0;
  double stress = 0;           // Pa: reaction of the loaded face / cross-section of the box
  Vec3 strain = Vec3::Zero();  // gauge strains of the three axes
  double residual = 0;         // final value of the residual measure above
  double kinetic_to_elastic = 0;
  std::int64_t steps = 0;            // explicit time steps (0 for static)
  int newton_iterations = 0;         // static only
  int linear_iterations = 0;         // static only: conjugate-gradient iterations
  bool converged = false;
};

/// Runs the test on a copy of `model` (which must be unloaded: at rest, unstrained).
TensileResult tensile_test(const Model& model, int axis, const TensileOptions& options = {});

}  // namespace cobeam
