#include "cobeam/sim/explicit_stage.hpp"

#include <chrono>
#include <cmath>
#include <memory>
#include <optional>

#include <fmt/format.h>

#include "cobeam/core/error.hpp"
#include "cobeam/core/log.hpp"
#include "cobeam/core/progress.hpp"
#include "cobeam/damage/damage_process.hpp"
#include "cobeam/sim/damage_outputs.hpp"
#include "cobeam/sim/temperature_stage.hpp"
#include "cobeam/solver/timestep.hpp"
#include "cobeam/solver/verlet.hpp"

namespace cobeam {
namespace {

using Clock = std::chrono::steady_clock;

double seconds_since(Clock::time_point t0) { return std::chrono::duration<double>(Clock::now() - t0).count(); }

// dt from the critical estimate (or the case's, refused above the estimate unless allowed), and
// the number of steps (--max-steps may truncate it).
ExplicitRun choose_time_step(const RunSettings& s, Model& model) {
  ExplicitRun e;
  e.estimate = estimate_critical_time_step(model, s.power_iterations);
  e.dt = s.dt.value_or(s.safety_factor * e.estimate.critical);
  if (s.dt && *s.dt > e.estimate.critical && !s.allow_unstable_dt)
    throw UserError(
        fmt::format("dynamics.dt = {:g} s exceeds the critical time step estimate {:g} s "
                    "(2 / omega_max by power iteration); use a smaller dt, dt = \"auto\", "
                    "or set dynamics.allow_unstable_dt = true to accept the risk",
                    *s.dt, e.estimate.critical));
  e.planned_steps = s.steps > 0 ? s.steps : static_cast<std::int64_t>(std::ceil(s.duration / e.dt - 1e-9));
  e.truncated = s.max_steps > 0 && s.max_steps < e.planned_steps;
  return e;
}

// Logs the damage counts when they changed since the last row.
void log_damage_change(const DamageCounts& c, DamageCounts& logged, std::int64_t step, double temperature) {
  if (c.removed_particles != logged.removed_particles || c.broken_bonds != logged.broken_bonds ||
      c.springs_damaged != logged.springs_damaged || c.springs_broken != logged.springs_broken)
    log::info(
        "damage at step {}, dT = {:.5g} K: {} particles removed ({} orphans, mass fraction {:.3g}), "
        "{} bonds broken, interface springs {} damaged / {} broken of {}",
        step, temperature, c.removed_particles, c.orphan_particles, c.removed_mass_fraction, c.broken_bonds,
        c.springs_damaged, c.springs_broken, c.springs_total);
  logged = c;
}

EnergyResult energy_result(double initial, const EnergyLedger& ledger, double elastic, double kinetic) {
  EnergyResult e{initial, elastic, kinetic, ledger, 0, 0};
  e.balance_error = initial + ledger.thermal_work - (elastic + kinetic + ledger.dissipated());
  const double scale = std::max(std::abs(initial + ledger.thermal_work), 1e-300);
  e.balance_error_relative = e.balance_error / scale;
  log::info(
      "energy: thermal work {:.6g} J = elastic {:.6g} + kinetic {:.6g} + damping {:.6g} + interface {:.6g} + "
      "breakage {:.6g} + removal {:.6g} J; balance error {:.3g} J ({:.3g} relative)",
      ledger.thermal_work, elastic, kinetic, ledger.damping_dissipation, ledger.interface_dissipation,
      ledger.breakage_energy, ledger.removal_energy, e.balance_error, e.balance_error_relative);
  return e;
}

// The time loop over a ready integrator: the state observed every output.series_every steps and
// at the last, each writer shown the states it is due at, the time spent in each.
class ExplicitLoop {
 public:
  ExplicitLoop(const RunSettings& s, Model& m, RunBoundary& b, RunOutputs& out, VerletIntegrator& integrator,
               DamageProcess* damage)
      : s_(s), model_(m), boundary_(b), outputs_(out), integrator_(integrator), damage_(damage) {}

  void run(std::int64_t steps, SolveOutcome& o, ExplicitRun& e) {
    initial_energy_ = integrator_.kinetic_energy() + integrator_.elastic_energy();
    observe_and_write(0, steps, o, e);
    Progress progress(steps, s_.progress);
    for (std::int64_t step = 1; step <= steps; ++step) {
      const bool shown = observation_due(s_.output, step, steps) || outputs_.any_due(step, steps);
      // Between two unobserved steps the integrator may run the next first kick early (same bits).
      timed(e.step_seconds, [&] { integrator_.step(shown); });
      if (shown) observe_and_write(step, steps, o, e);
      progress.update(step, integrator_.time());
    }
    for (const auto& [name, seconds] : outputs_.seconds()) (name == "series" ? e.series_seconds : e.frame_seconds) += seconds;
  }
  double initial_energy() const { return initial_energy_; }

 private:
  template <class Work>
  static void timed(double& total, Work&& work) {
    const auto t0 = Clock::now();
    work();
    total += seconds_since(t0);
  }

  void observe_and_write(std::int64_t step, std::int64_t last, SolveOutcome& o, ExplicitRun& e) {
    std::optional<Observation> observation;
    if (observation_due(s_.output, step, last)) timed(e.series_seconds, [&] { observation = observe(step, o); });
    const WriterState state(model_, boundary_.constraints, step, integrator_.time(), integrator_.temperature_change(),
                            observation ? &*observation : nullptr, s_.stress_volume);
    outputs_.write(state, last);
  }

  // The measurements of the current state (the integrator's loads are those of this state).
  Observation observe(std::int64_t step, SolveOutcome& o) {
    o.time = integrator_.time();
    o.temperature_change = integrator_.temperature_change();
    o.kinetic = integrator_.kinetic_energy();
    o.elastic = integrator_.elastic_energy();
    Observation observation;
    observation.kinetic = o.kinetic, observation.elastic = o.elastic;
    if (outputs_.energy_ledger) observation.ledger = &integrator_.ledger(), observation.initial_energy = initial_energy_;
    if (damage_) observation.damage = damage_->counts();
    observation.faces = o.faces = measure_faces(model_.particles, boundary_.layers);
    o.cte = macro_cte(o.faces, o.temperature_change);
    if (damage_) log_damage_change(*observation.damage, logged_, step, o.temperature_change);
    return observation;
  }

  const RunSettings& s_;
  Model& model_;
  RunBoundary& boundary_;
  RunOutputs& outputs_;
  VerletIntegrator& integrator_;
  DamageProcess* damage_;
  double initial_energy_ = 0;
  DamageCounts logged_{};
};

}  // namespace

SolveOutcome solve_explicit(const RunSettings& s, Model& model, RunBoundary& boundary, RunOutputs& outputs,
                            const std::filesystem::path& out) {
  const auto start = Clock::now();
  SolveOutcome o;
  ExplicitRun& e = o.explicit_run.emplace(choose_time_step(s, model));
  o.steps = e.truncated ? s.max_steps : e.planned_steps;
  if (e.truncated)
    log::warn("--max-steps {}: stopping after {} of the {} planned steps", s.max_steps, o.steps, e.planned_steps);
  log::info("time step: {:.4g} s (critical estimate {:.4g} s, sqrt(m/k_n) {:.4g} s); {} steps, {:.4g} s simulated",
            e.dt, e.estimate.critical, e.estimate.characteristic, o.steps, static_cast<double>(o.steps) * e.dt);

  VerletIntegrator integrator(model, boundary.constraints, s.damping, make_temperature_source(s, e.dt, o.steps), e.dt);
  integrator.track_energy(outputs.energy_ledger);
  std::unique_ptr<DamageProcess> damage;
  if (outputs.damage) {
    damage = std::make_unique<DamageProcess>(model, s.damage, s.stress_volume, integrator.ledger());
    integrator.observe_bond_virials(s.damage.removal.enabled);  // RDEF's particle stresses
    integrator.set_after_loads([&](std::int64_t step) {
      return damage->after_loads(step, integrator.time(), integrator.temperature_change());
    });
  }
  integrator.initialise();
  ExplicitLoop loop(s, model, boundary, outputs, integrator, damage.get());
  loop.run(o.steps, o, e);
  o.loop_seconds = seconds_since(start);
  const double in_loop = e.step_seconds + e.series_seconds + e.frame_seconds;
  log::info("loop: {:.2f} s in steps, {:.2f} s in series rows, {:.2f} s in VTU frames ({:.1f} % output)",
            e.step_seconds, e.series_seconds, e.frame_seconds,
            in_loop > 0 ? 100.0 * (e.series_seconds + e.frame_seconds) / in_loop : 0.0);
  if (outputs.energy_ledger) o.energy = energy_result(loop.initial_energy(), integrator.ledger(), o.elastic, o.kinetic);
  if (damage) o.damage = finish_damage(*damage, model, s, out);
  return o;
}

}  // namespace cobeam
