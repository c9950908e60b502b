#include "cobeam/sim/explicit_stage.hpp"

#include <chrono>
#include <cmath>
#include <memory>
#include <optional>

#include <fmt/format.h>
#include <fmt/ranges.h>

#include "cobeam/core/binary_archive.hpp"
#include "cobeam/core/error.hpp"
#include "cobeam/core/interrupt.hpp"
#include "cobeam/core/log.hpp"
#include "cobeam/core/progress.hpp"
#include "cobeam/damage/damage_process.hpp"
#include "cobeam/sim/checkpoint.hpp"
#include "cobeam/sim/damage_outputs.hpp"
#include "cobeam/sim/temperature_stage.hpp"
#include "cobeam/solver/timestep.hpp"
#include "cobeam/solver/verlet.hpp"

namespace cobeam {
namespace {

using Clock = std::chrono::steady_clock;

double seconds_since(Clock::time_point t0) { return std::chrono::duration<double>(Clock::now() - t0).count(); }

// The largest step count a run may plan: at a million steps a second, more than ten days.
constexpr double kMaxSteps = 1e12;

}  // namespace

ExplicitRun plan_explicit_run(const RunSettings& s, Model& model) {
  ExplicitRun e;
  e.estimate = estimate_critical_time_step(model, s.power_iterations);
  e.dt = s.dt.value_or(s.safety_factor * e.estimate.critical);
  if (s.dt && *s.dt > e.estimate.critical && !s.allow_unstable_dt)
    throw UserError(
        fmt::format("dynamics.dt = {:g} s exceeds the critical time step estimate {:g} s "
                    "(2 / omega_max by power iteration); use a smaller dt, dt = \"auto\", "
                    "or set dynamics.allow_unstable_dt = true to accept the risk",
                    *s.dt, e.estimate.critical));
  const double steps = s.steps > 0 ? static_cast<double>(s.steps) : std::ceil(s.duration / e.dt - 1e-9);
  if (!(steps <= kMaxSteps))
    throw UserError(fmt::format("dynamics.duration = {:g} s is {:.3g} time steps of {:.4g} s, more than the {:g} a "
                                "run may plan: shorten it, or check the time step's inputs (density, stiffness)",
                                s.duration, steps, e.dt, kMaxSteps));
  e.planned_steps = static_cast<std::int64_t>(steps);
  e.truncated = s.max_steps > 0 && s.max_steps < e.planned_steps;
  return e;
}

namespace {

// Logs the damage counts when they changed since the last row, naming only what the case enables
// (a removal criterion's particles, Rankine's beams, the springs) and what has happened.
void log_damage_change(const DamageSettings& d, const DamageCounts& c, DamageCounts& logged, std::int64_t step,
                       double temperature) {
  if (c.removed_particles == logged.removed_particles && c.broken_bonds == logged.broken_bonds &&
      c.springs_damaged == logged.springs_damaged && c.springs_broken == logged.springs_broken)
    return;
  std::vector<std::string> parts;
  if (d.removal.enabled || c.removed_particles > 0)
    parts.push_back(fmt::format("{} particles removed ({} orphans, mass fraction {:.3g})", c.removed_particles,
                                c.orphan_particles, c.removed_mass_fraction));
  if (d.rankine.enabled) parts.push_back(fmt::format("{} beams broken", c.broken_bonds));
  if (c.springs_total > 0)
    parts.push_back(fmt::format("interface springs {} damaged / {} broken of {}", c.springs_damaged, c.springs_broken,
                                c.springs_total));
  log::info("damage at step {}, dT = {:.5g} K: {}", step, temperature, fmt::join(parts, ", "));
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
// at the last, each writer shown the states it is due at, checkpoints when due, the time spent in
// each.
class ExplicitLoop {
 public:
  ExplicitLoop(const RunSettings& s, Model& m, RunBoundary& b, RunOutputs& out, VerletIntegrator& integrator,
               DamageProcess* damage, Checkpointer* checkpoints, const ProgressHook& hook)
      : s_(s), model_(m), boundary_(b), outputs_(out), integrator_(integrator), damage_(damage),
        checkpoints_(checkpoints), hook_(hook) {}

  // The start: the energy the balance counts from, and the state at step 0.
  void start(SolveOutcome& o, ExplicitRun& e) {
    initial_energy_ = integrator_.kinetic_energy() + integrator_.elastic_energy();
    observe_and_write(0, o.steps, o, e);
  }

  // From the step after the integrator's to the last; throws RunInterrupted after the checkpoint a
  // signal or --stop-at-step asked for.
  void run(SolveOutcome& o, ExplicitRun& e) {
    const std::int64_t steps = o.steps;
    std::optional<InterruptGuard> guard;
    if (checkpoints_) guard.emplace();
    Progress progress(steps, s_.progress);
    progress.start_at(integrator_.steps_done());
    for (std::int64_t step = integrator_.steps_done() + 1; step <= steps; ++step) {
      const bool checkpoint = checkpoints_ && checkpoints_->due(step, steps);
      const bool shown = checkpoint || observation_due(s_.output, step, steps) || outputs_.any_due(step, steps);
      // Between two unobserved steps the integrator may run the next first kick early (same bits).
      timed(e.step_seconds, [&] { integrator_.step(shown); });
      if (shown) observe_and_write(step, steps, o, e);
      if (checkpoint) write_checkpoint(step, o, e);
      progress.update(step, integrator_.time());
      if (hook_) hook_({"explicit", step, steps, integrator_.time()});
    }
    for (const auto& [name, seconds] : outputs_.seconds())
      (name == "series" ? e.series_seconds : e.frame_seconds) += seconds;
  }

  // Everything a checkpoint holds, in this order: the model's state, the integrator's, the damage
  // process's, the loop's own (the last observation, the timings so far) and the writers'.
  std::string save(const SolveOutcome& o, const ExplicitRun& e) const {
    ArchiveWriter out;
    save_model_state(model_, out);
    integrator_.save(out);
    out.put<std::uint8_t>(damage_ != nullptr);
    if (damage_) damage_->save(out);
    out.put(initial_energy_), out.put(logged_);
    out.put(o.time), out.put(o.temperature_change), out.put(o.kinetic), out.put(o.elastic);
    out.put(o.faces), out.put(o.cte);
    out.put(e.step_seconds), out.put(e.series_seconds), out.put(e.frame_seconds);
    outputs_.save(out);
    return out.bytes();
  }
  void restore(ArchiveReader& in, SolveOutcome& o, ExplicitRun& e) {
    restore_model_state(model_, in);
    integrator_.restore(in);
    if ((in.get<std::uint8_t>("damage") != 0) != (damage_ != nullptr))
      in.fail("damage", "the checkpoint's run and this one differ in damage");
    if (damage_) damage_->restore(in);
    initial_energy_ = in.get<double>("initial energy"), logged_ = in.get<DamageCounts>("damage counts");
    o.time = in.get<double>("time"), o.temperature_change = in.get<double>("temperature");
    o.kinetic = in.get<double>("kinetic energy"), o.elastic = in.get<double>("elastic energy");
    o.faces = in.get<FaceMeasures>("face measures"), o.cte = in.get<Vec3>("CTE");
    e.step_seconds = in.get<double>("timing"), e.series_seconds = in.get<double>("timing");
    e.frame_seconds = in.get<double>("timing");
    outputs_.restore(in);
    if (in.remaining() != 0) in.fail("state", "bytes left over after the state");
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

  void write_checkpoint(std::int64_t step, const SolveOutcome& o, const ExplicitRun& e) {
    checkpoints_->write(step, integrator_.time(), save(o, e));
    if (checkpoints_->stop_after(step))
      throw RunInterrupted(fmt::format("stopped after step {} of {} ({}); the checkpoint holds this state",
                                       step, o.steps,
                                       interrupt_signal() != 0 ? fmt::format("signal {}", interrupt_signal())
                                                               : std::string("--stop-at-step")));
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
    observation.heat = integrator_.temperature_source().heat_ledger();
    observation.faces = o.faces = measure_faces(model_.particles, boundary_.layers);
    o.cte = macro_cte(o.faces, o.temperature_change);
    if (damage_) log_damage_change(s_.damage, *observation.damage, logged_, step, o.temperature_change);
    return observation;
  }

  const RunSettings& s_;
  Model& model_;
  RunBoundary& boundary_;
  RunOutputs& outputs_;
  VerletIntegrator& integrator_;
  DamageProcess* damage_;
  Checkpointer* checkpoints_;
  const ProgressHook& hook_;
  double initial_energy_ = 0;
  DamageCounts logged_{};
};

// The loop's integrator, with the damage hook when the case has damage.
struct Integration {
  Integration(const RunSettings& s, Model& model, RunBoundary& boundary, RunOutputs& outputs, SolveOutcome& o)
      : integrator(model, boundary.constraints, s.damping,
                   make_temperature_source(s, o.explicit_run->dt, o.steps, model, boundary.layers), o.explicit_run->dt) {
    integrator.track_energy(outputs.energy_ledger);
    if (!outputs.damage) return;
    damage = std::make_unique<DamageProcess>(model, s.damage, s.stress_volume, integrator.ledger());
    integrator.observe_bond_virials(s.damage.removal.enabled);  // RDEF's particle stresses
    integrator.set_after_loads([this](std::int64_t step) {
      return damage->after_loads(step, integrator.time(), integrator.temperature_change());
    });
  }
  VerletIntegrator integrator;
  std::unique_ptr<DamageProcess> damage;
};

}  // namespace

SolveOutcome solve_explicit(const RunSettings& s, Model& model, RunBoundary& boundary, RunOutputs& outputs,
                            const ExplicitRun& plan, const ExplicitContext& context) {
  const auto start = Clock::now();
  SolveOutcome o;
  ExplicitRun& e = o.explicit_run.emplace(plan);
  o.steps = e.truncated ? s.max_steps : e.planned_steps;
  if (e.truncated)
    log::warn("--max-steps {}: stopping after {} of the {} planned steps", s.max_steps, o.steps, e.planned_steps);
  log::info("time step: {:.4g} s (critical estimate {:.4g} s, sqrt(m/k_n) {:.4g} s); {} steps, {:.4g} s simulated",
            e.dt, e.estimate.critical, e.estimate.characteristic, o.steps, static_cast<double>(o.steps) * e.dt);

  Integration run(s, model, boundary, outputs, o);
  std::optional<Checkpointer> checkpoints;
  if (context.case_hash) checkpoints.emplace(s, context.out, *context.case_hash, model_hash(model));
  ExplicitLoop loop(s, model, boundary, outputs, run.integrator, run.damage.get(), checkpoints ? &*checkpoints : nullptr,
                    context.progress);
  if (context.resume) {
    const io::CheckpointContents c = checkpoints->read();
    ArchiveReader in(c.payload(), (checkpoint_folder(context.out) / "state.bin").string());
    loop.restore(in, o, e);
    log::info("resuming after step {} of {} (t = {:.6g} s)", c.header.step, o.steps, c.header.time);
  } else {
    run.integrator.initialise();
    loop.start(o, e);
  }
  loop.run(o, e);
  o.loop_seconds = seconds_since(start);
  const double in_loop = e.step_seconds + e.series_seconds + e.frame_seconds;
  log::info("loop: {:.2f} s in steps, {:.2f} s in series rows, {:.2f} s in VTU frames ({:.1f} % output)",
            e.step_seconds, e.series_seconds, e.frame_seconds,
            in_loop > 0 ? 100.0 * (e.series_seconds + e.frame_seconds) / in_loop : 0.0);
  if (outputs.energy_ledger) o.energy = energy_result(loop.initial_energy(), run.integrator.ledger(), o.elastic, o.kinetic);
  if (run.damage) o.damage = finish_damage(*run.damage, model, s, context.out);
  return o;
}

}  // namespace cobeam
