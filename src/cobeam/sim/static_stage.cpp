#include "cobeam/sim/static_stage.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <optional>

#include <fmt/format.h>

#include "cobeam/core/error.hpp"
#include "cobeam/core/log.hpp"
#include "cobeam/physics/bond_kernel.hpp"
#include "cobeam/sim/temperature_stage.hpp"
#include "cobeam/solver/periodic_cell_solver.hpp"
#include "cobeam/solver/static_solver.hpp"

namespace cobeam {
namespace {

// The time at which every load (the temperature field, the prescribed displacements) has reached
// its final, held value: where a static run evaluates its loads by default.
double final_load_time(const RunSettings& s, const TemperatureSource& temperature) {
  double end = temperature.settled_time();
  for (const FaceConditionPtr& f : s.faces) end = std::max(end, f->settled_time());
  return end;
}

void check_converged(const StaticResult& r, int increment, const StaticOptions& o) {
  if (r.converged) return;
  throw UserError(
      fmt::format("static solver: increment {} did not converge (residual {:.3g} > tolerance {:.3g} "
                  "after {} Newton iterations); raise static.max_newton_iterations or "
                  "static.max_linear_iterations, or check the constraints",
                  increment, std::max(r.residual, r.moment_residual), o.residual_tolerance, r.newton_iterations));
}

// Observes the equilibrium just found and shows it to every writer: a static run writes each one.
void write_state(const RunSettings& s, const Model& model, const RunBoundary& boundary, RunOutputs& outputs,
                 const TemperatureSource& temperature, std::int64_t increment, std::int64_t last, SolveOutcome& o) {
  Observation observation;
  observation.elastic = o.elastic;
  observation.heat = temperature.heat_ledger();
  observation.faces = o.faces = measure_faces(model.particles, boundary.layers);
  outputs.write(WriterState(model, boundary.constraints, increment, o.time, o.temperature_change, &observation,
                            s.stress_volume),
                last, true);
}

// A periodic cell's increment: the particles' equilibrium and the cell's stretch under zero mean
// stress, recorded as one increment (its last particle solve, and the totals).
StaticIncrement solve_cell_increment(const PeriodicCellSolver& cell, Model& model, RunBoundary& boundary, double time,
                                     double temperature_change, int increment) {
  const CellSolveResult c = cell.solve(model, boundary.constraints, time);
  if (!c.converged)
    throw UserError(fmt::format("static solver: increment {}: the periodic cell's mean stress did not vanish (left "
                                "{:.3g} of the load's stress scale after {} equilibria)",
                                increment, c.stress_residual, c.solves));
  log::info("increment {}: periodic cell strain [{:.6g} {:.6g} {:.6g}] after {} equilibria", increment, c.strain[0],
            c.strain[1], c.strain[2], c.solves);
  StaticIncrement inc{time, temperature_change, c.last};
  inc.cell_solves = c.solves;
  inc.cell_newton_iterations = c.newton_iterations;
  inc.cell_linear_iterations = c.linear_iterations;
  inc.cell_stress_residual = c.stress_residual;
  return inc;
}

}  // namespace

SolveOutcome solve_static_increments(const RunSettings& s, Model& model, RunBoundary& boundary, RunOutputs& outputs,
                                     const ProgressHook& progress) {
  const auto start = std::chrono::steady_clock::now();
  const auto temperature = make_temperature_source(s, model, boundary.layers);
  const double end = s.static_solver.load_time.value_or(final_load_time(s, *temperature));
  if (!std::isfinite(end))
    throw UserError(fmt::format("static solver: the temperature source ({}) never settles: give static.load_time, "
                                "the time (s) of the last increment",
                                temperature->describe()));
  const int increments = s.static_solver.increments;
  log::info("solver: static, {} increment{} up to the loads at t = {:g} s", increments, increments > 1 ? "s" : "", end);
  SolveOutcome o;
  o.static_run.emplace().residual_tolerance = s.static_solver.options.residual_tolerance;
  temperature->apply(0.0, model.particles);
  o.temperature_change = model.particles.temperature.mean();
  write_state(s, model, boundary, outputs, *temperature, 0, increments, o);
  std::optional<PeriodicCellSolver> cell;
  if (model.cell.any()) cell.emplace(model, boundary.constraints, 0.0, s.static_solver.options);
  for (int k = 1; k <= increments; ++k) {
    o.time = end * k / increments;
    temperature->apply(o.time, model.particles);
    o.temperature_change = model.particles.temperature.mean();
    StaticIncrement inc{o.time, o.temperature_change, {}};
    if (cell)
      inc = solve_cell_increment(*cell, model, boundary, o.time, o.temperature_change, k);
    else
      inc.solve = solve_static(model, boundary.constraints, o.time, s.static_solver.options);
    const StaticResult& r = inc.solve;
    compute_bond_loads(model.particles, model.bonds, {true});
    o.elastic = total_bond_energy(model.bonds);
    gather_bond_loads(model.bonds, model.incidence, model.particles);
    boundary.constraints.record_reactions(model.particles);
    write_state(s, model, boundary, outputs, *temperature, k, increments, o);
    log::info(
        "increment {}/{}: dT = {:g} K, {} Newton and {} CG iterations, residual {:.3g} (moments {:.3g}), "
        "{:.2f} s set-up, {:.2f} s solve",
        k, increments, o.temperature_change, r.newton_iterations, r.linear_iterations, r.residual, r.moment_residual,
        r.setup_seconds, r.solve_seconds);
    check_converged(r, k, s.static_solver.options);
    o.static_run->increments.push_back(inc);
    if (progress) progress({"static", k, increments, o.time});
  }
  o.steps = increments;
  o.cte = macro_cte(o.faces, o.temperature_change);
  if (cell) {
    // Along a periodic axis the CTE is the cell's own stretch, not its face layers'.
    for (int a = 0; a < 3; ++a)
      if (model.cell.periodic[static_cast<std::size_t>(a)] && o.temperature_change != 0)
        o.cte[a] = model.cell.strain[a] / o.temperature_change;
    o.cell = CellResult{model.cell.periodic, model.cell.strain, cell_mean_stress(model), cell->stiffness(),
                        cell->setup_solves()};
  }
  o.loop_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return o;
}

}  // namespace cobeam
