#include "cobeam/solver/periodic_cell_solver.hpp"

#include <Eigen/LU>
#include <algorithm>
#include <cmath>

#include <fmt/format.h>

#include "cobeam/core/error.hpp"
#include "cobeam/core/log.hpp"
#include "cobeam/core/parallel.hpp"

namespace cobeam {
namespace {

// The strain of the stiffness probes: small enough that the beam law is linear to ~1e-5 there,
// large enough that the solver's tolerance (1e-6 of the bond forces) leaves ~1e-6 of the slope.
constexpr double kProbeStrain = 1e-5;
constexpr int kMaxCellIterations = 10;

void equilibrium(Model& m, const Constraints& c, double time, const StaticOptions& o, CellSolveResult& r) {
  r.last = solve_static(m, c, time, o);
  ++r.solves;
  r.newton_iterations += r.last.newton_iterations;
  r.linear_iterations += r.last.linear_iterations;
  if (!r.last.converged)
    throw UserError(fmt::format("static solver: the periodic cell's particles did not reach equilibrium (residual "
                                "{:.3g} > tolerance {:.3g}); raise static.max_newton_iterations or "
                                "static.max_linear_iterations",
                                std::max(r.last.residual, r.last.moment_residual), o.residual_tolerance));
}

}  // namespace

Vec3 cell_mean_stress(const Model& m) {
  const Bonds& b = m.bonds;
  Vec3 sum;
  for (int a = 0; a < 3; ++a)
    sum[a] = deterministic_sum(static_cast<std::ptrdiff_t>(b.size()), [&](std::ptrdiff_t e) {
      const auto k = static_cast<std::size_t>(e);
      return b.broken[k] ? 0.0 : b.force_on_i[k][a] * bond_chord(m.particles, b, k)[a];
    });
  return sum / cell_length(m.box, m.cell).prod();
}

void stretch_cell(Model& m, const Vec3& strain) {
  for (int a = 0; a < 3; ++a)
    COBEAM_VERIFY(m.cell.periodic[static_cast<std::size_t>(a)] || strain[a] == 0,
                  "a cell strain on the non-periodic axis " << a);
  const Vec3 ratio = (Vec3::Ones() + strain).cwiseQuotient(Vec3::Ones() + m.cell.strain);
  Particles& p = m.particles;
  for (std::size_t k = 0; k < p.size(); ++k)
    p.position[k] = m.box.lo + (p.position[k] - m.box.lo).cwiseProduct(ratio);
  m.cell.strain = strain;
  update_bond_shifts(m.bonds, cell_length(m.box, m.cell));
}

PeriodicCellSolver::PeriodicCellSolver(Model& m, const Constraints& c, double time, const StaticOptions& o)
    : options_(o), periodic_(m.cell.periodic) {
  COBEAM_VERIFY(m.cell.any(), "a periodic cell solver for a box that repeats along no axis");
  const std::vector<Vec3> position = m.particles.position;
  const std::vector<Quat> orientation = m.particles.orientation;
  const Vec3 start = m.cell.strain;
  auto restore = [&]() {
    m.particles.position = position, m.particles.orientation = orientation;
    m.cell.strain = start;
    update_bond_shifts(m.bonds, cell_length(m.box, m.cell));
  };
  // Central differences: second order in the probe strain, and no solve of the start state itself
  // (at rest its loads are round-off, which no relative residual can judge).
  CellSolveResult probe;
  auto stress_at = [&](const Vec3& strain) {
    restore();
    stretch_cell(m, strain);
    equilibrium(m, c, time, o, probe);
    return cell_mean_stress(m);
  };
  for (int b = 0; b < 3; ++b) {
    if (!periodic_[static_cast<std::size_t>(b)]) continue;
    const Vec3 probe_strain = kProbeStrain * Vec3::Unit(b);
    const Vec3 slope = (stress_at(start + probe_strain) - stress_at(start - probe_strain)) / (2.0 * kProbeStrain);
    for (int a = 0; a < 3; ++a)
      if (periodic_[static_cast<std::size_t>(a)]) stiffness_(a, b) = slope[a];
  }
  restore();
  setup_solves_ = probe.solves;
  log::info("periodic cell: stiffness d(sigma)/d(strain) (GPa) [{:.4g} {:.4g} {:.4g}; {:.4g} {:.4g} {:.4g}; {:.4g} "
            "{:.4g} {:.4g}] from {} equilibria",
            stiffness_(0, 0) / 1e9, stiffness_(0, 1) / 1e9, stiffness_(0, 2) / 1e9, stiffness_(1, 0) / 1e9,
            stiffness_(1, 1) / 1e9, stiffness_(1, 2) / 1e9, stiffness_(2, 0) / 1e9, stiffness_(2, 1) / 1e9,
            stiffness_(2, 2) / 1e9, setup_solves_);
}

CellSolveResult PeriodicCellSolver::solve(Model& m, const Constraints& c, double time) const {
  CellSolveResult r;
  const Mat3 compliance = stiffness_.inverse();
  auto on_periodic = [&](Vec3 v) {
    for (int a = 0; a < 3; ++a)
      if (!periodic_[static_cast<std::size_t>(a)]) v[a] = 0;
    return v;
  };
  equilibrium(m, c, time, options_, r);
  Vec3 stress = on_periodic(cell_mean_stress(m));
  // The corrections start near rest: judge them by the held cell's bond forces, as the first solve.
  StaticOptions near_rest = options_;
  near_rest.minimum_force_scale = std::max(options_.minimum_force_scale, 0.01 * mean_bond_force(m.bonds));
  // The load's stress scale: what the cell would carry held at its start stretch.
  const double scale = stress.cwiseAbs().maxCoeff();
  for (int it = 0;; ++it) {
    r.stress_residual = scale > 0 ? stress.cwiseAbs().maxCoeff() / scale : 0.0;
    log::debug("periodic cell: strain [{:.9g} {:.9g} {:.9g}], mean stress [{:.4g} {:.4g} {:.4g}] Pa", m.cell.strain[0],
               m.cell.strain[1], m.cell.strain[2], stress[0], stress[1], stress[2]);
    if (r.stress_residual <= options_.residual_tolerance) {
      r.converged = true;
      break;
    }
    if (it == kMaxCellIterations) break;
    stretch_cell(m, m.cell.strain - on_periodic(compliance * stress));
    equilibrium(m, c, time, near_rest, r);
    stress = on_periodic(cell_mean_stress(m));
  }
  r.strain = m.cell.strain;
  r.mean_stress = cell_mean_stress(m);
  return r;
}

}  // namespace cobeam
