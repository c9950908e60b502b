#pragma once
// Equilibrium of a periodic cell under zero mean stress along its periodic axes
// (docs/theory/periodic_cell.md). The cell stays a box and stretches along those axes; each
// stretch is an outer unknown over solve_static's equilibrium of the particles:
//   1. the cell's stiffness, d(mean stress)/d(strain), by central differences: two solves per
//      periodic axis at a small strain either side of the start state (set-up, once);
//   2. at each load, solve the particles at the current stretch, then correct the stretch by that
//      stiffness against the mean stress left, until it is below the tolerance.
// For a linear lattice one correction is exact; the beam law's geometric non-linearity takes one
// or two more. Mean stress: (1/V) sum over intact bonds of f_i (.) chord (the virial; at
// equilibrium equal to the force through each cell face times its length over V).
#include "cobeam/model/model.hpp"
#include "cobeam/solver/constraints.hpp"
#include "cobeam/solver/static_solver.hpp"

namespace cobeam {

/// The mean normal stress of the cell (Pa) from the bond loads as stored: (1/V) sum_k f_i,k (.) c_k
/// over intact bonds, c_k the chord, V the cell's current volume. Components on every axis.
Vec3 cell_mean_stress(const Model& model);

/// Moves the cell to the normal strain `strain` on its periodic axes (others must stay 0): the
/// particles follow affinely, x_a <- lo_a + (x_a - lo_a) (1 + strain_a) / (1 + old_a), and the
/// bonds' shifts take the new edge lengths.
void stretch_cell(Model& model, const Vec3& strain);

struct CellSolveResult {
  StaticResult last;           // the last equilibrium of the particles
  int solves = 0;              // particle equilibria, this load
  int newton_iterations = 0;   // over those solves
  int linear_iterations = 0;
  Vec3 strain = Vec3::Zero();       // the cell's, at the end
  Vec3 mean_stress = Vec3::Zero();  // left at the end (Pa; zero but round-off on periodic axes)
  double stress_residual = 0;       // max over periodic axes of |mean stress| / the load's stress scale
  bool converged = false;
};

class PeriodicCellSolver {
 public:
  /// Measures the cell's stiffness about the model's current state (the start of the run),
  /// leaving the model as it found it.
  PeriodicCellSolver(Model& model, const Constraints& constraints, double time, const StaticOptions& options);

  /// Equilibrium at the model's temperature field and the loads at `time`, with zero mean normal
  /// stress on the periodic axes. The cell starts from its current stretch.
  CellSolveResult solve(Model& model, const Constraints& constraints, double time) const;

  /// d sigma_a / d strain_b (Pa) over the periodic axes; unit rows and columns elsewhere.
  const Mat3& stiffness() const { return stiffness_; }
  int setup_solves() const { return setup_solves_; }

 private:
  StaticOptions options_;
  PeriodicAxes periodic_;
  Mat3 stiffness_ = Mat3::Identity();
  int setup_solves_ = 0;
};

}  // namespace cobeam
