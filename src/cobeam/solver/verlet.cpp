#include "cobeam/solver/verlet.hpp"
#include "cobeam/core/parallel.hpp"

#include "cobeam/core/error.hpp"
#include "cobeam/physics/bond_kernel.hpp"
#include "cobeam/physics/bond_law.hpp"
#include "cobeam/physics/thermal_work.hpp"
#include "cobeam/thermal/uniform_history.hpp"

namespace cobeam {

VerletIntegrator::VerletIntegrator(Model& model, Constraints& constraints, Damping damping,
                                   std::shared_ptr<TemperatureSource> temperature, double dt)
    : model_(model), constraints_(constraints), damping_(damping), temperature_(std::move(temperature)), dt_(dt) {
  COBEAM_VERIFY(dt > 0, "dt " << dt);
  COBEAM_VERIFY(temperature_ != nullptr, "no temperature source");
}

VerletIntegrator::VerletIntegrator(Model& model, Constraints& constraints, Damping damping,
                                   PiecewiseLinear temperature_change, double dt)
    : VerletIntegrator(model, constraints, damping, std::make_shared<UniformHistory>(std::move(temperature_change)),
                       dt) {}

void VerletIntegrator::evaluate_bonds(const BondKernelOptions& options) {
  const BondPassTotals t = evaluate_bond_laws(model_, options);
  ledger_.interface_dissipation += t.dissipated;
  ledger_.breakage_energy += t.released;
}

void VerletIntegrator::evaluate_loads(bool with_energy) {
  temperature_->apply(time_, model_.particles);
  const bool thermal = track_energy_ && !(model_.particles.temperature == last_temperature_);
  BondKernelOptions options{with_energy};
  if (thermal || observe_virials_) {
    options.observe = true;
    options.previous_temperature = &last_temperature_;
    options.dt = dt_;
  }
  evaluate_bonds(options);
  // The bonds' shares from the kernels' pass: the same sum as thermal_work() (its test), without a
  // second pass over the bonds and their particles.
  if (thermal) ledger_.thermal_work += observed_thermal_work(model_.bonds);
  last_temperature_ = model_.particles.temperature;
}

namespace {
// v += h F/m, w += h M/J for particle k, Times times over (each sum rounded on its own, as in
// separate kicks): every kick of the step, given h/m and h/J. The increments are computed once, in
// locals: through the particle arrays the compiler would reload and divide again after each store.
template <int Times = 1>
inline void kick_particle(Particles& p, std::size_t k, double h_over_mass, double h_over_inertia) {
  const Vec3 dv = h_over_mass * p.force[k];
  const Vec3 dw = h_over_inertia * p.torque[k];
  Vec3 v = p.velocity[k], w = p.angular_velocity[k];
  for (int n = 0; n < Times; ++n) {
    v += dv;
    w += dw;
  }
  p.velocity[k] = v;
  p.angular_velocity[k] = w;
}
}  // namespace

void VerletIntegrator::kick() {
  Particles& p = model_.particles;
  const double half = 0.5 * dt_;
  const auto n = static_cast<std::ptrdiff_t>(p.size());
#pragma omp parallel for schedule(static) if (n >= parallel_min_items())
  for (std::ptrdiff_t k = 0; k < n; ++k)
    kick_particle(p, static_cast<std::size_t>(k), half / p.mass[k], half / p.inertia[k]);
}

template <int Kicks>
void VerletIntegrator::finish_loads(bool accumulate) {
  Particles& p = model_.particles;
  constraints_.record_reactions(p);  // the undamped bond loads
  // Damping, constraints and kick in a second pass rather than in the gather's: there they slowed
  // the gather more than this pass costs (2 M silica: 37 + 13 ms against 58 ms in one loop; the
  // gather's scattered loads then have fewer particles in flight). The blocked components are
  // zeroed after the damping, so the ledger's formula sees the damped loads of a free particle.
  const Damping damping = damping_;
  const Constraints& constraints = constraints_;
  const double half = 0.5 * dt_;
  const bool book = accumulate && track_energy_ && damping.active();
  auto finish = [&](std::size_t k) {
    // The kick's factors, shared with the damping's books (which had divided again: 2 M debonding
    // step, 2026-12-14).
    const double h_over_mass = half / p.mass[k], h_over_inertia = half / p.inertia[k];
    double taken = 0;
    if (book)
      taken = damp_particle_energy(damping, p, k, dt_, h_over_mass, h_over_inertia);
    else if (damping.active())
      damp_particle(damping, p, k);
    constraints.zero_blocked(k, p.force[k], p.torque[k]);
    // Kicks = 2: the next step's first half kick too, from the same loads (step(false)).
    if constexpr (Kicks > 0) kick_particle<Kicks>(p, k, h_over_mass, h_over_inertia);
    return taken;
  };
  const auto n = static_cast<std::ptrdiff_t>(p.size());
  if (book) {
    ledger_.damping_dissipation +=
        deterministic_sum(n, [&](std::ptrdiff_t k) { return finish(static_cast<std::size_t>(k)); });
  } else {
#pragma omp parallel for schedule(static) if (n >= parallel_min_items())
    for (std::ptrdiff_t k = 0; k < n; ++k) finish(static_cast<std::size_t>(k));
  }
  if constexpr (Kicks > 0) constraints_.enforce_velocities(p, time_);
  kicked_ahead_ = Kicks == 2;
}

void VerletIntegrator::initialise() {
  constraints_.enforce_positions(model_.particles, time_);
  constraints_.enforce_velocities(model_.particles, time_);
  temperature_->apply(time_, model_.particles);
  last_temperature_ = model_.particles.temperature;
  evaluate_loads(false);
  gather_bond_loads(model_.bonds, model_.incidence, model_.particles, observe_virials_);
  finish_loads<0>(false);
}

void VerletIntegrator::step(bool observed_after) {
  Particles& p = model_.particles;
  // The constrained velocity components are enforced before the first kick, not after it: the
  // loads' blocked components are zero, so the kick leaves them as enforced (the same bits). After
  // a kick ahead the last pass has done both, at this same time.
  if (!kicked_ahead_) {
    constraints_.enforce_velocities(p, time_);
    kick();
  }
  // The drift is its own loop: joined to the kick's it ran slower (2 M silica: 32 ms against
  // 25 ms for both loops), as did every fused particle loop measured (bench/step_passes).
  const auto n = static_cast<std::ptrdiff_t>(p.size());
  const double dt = dt_;
#pragma omp parallel for schedule(static) if (n >= parallel_min_items())
  for (std::ptrdiff_t k = 0; k < n; ++k) {
    p.position[k] += dt * p.velocity[k];
    p.orientation[k] = turned(p.orientation[k], dt * p.angular_velocity[k]);
  }
  ++steps_;
  time_ = static_cast<double>(steps_) * dt_;  // no accumulated round-off in t
  constraints_.enforce_positions(p, time_);
  evaluate_loads(false);
  gather_bond_loads(model_.bonds, model_.incidence, p, observe_virials_);
  // The hook sees the loads before the damping and the kick use them: after a change the bond
  // pass and the gather are repeated, so the damping sees the loads the kick uses.
  if (after_loads_ && after_loads_(steps_)) {
    evaluate_bonds({});
    gather_bond_loads(model_.bonds, model_.incidence, p);
  }
  if (observed_after)
    finish_loads<1>(true);
  else
    finish_loads<2>(true);
}

void VerletIntegrator::save(ArchiveWriter& out) const {
  COBEAM_VERIFY(!kicked_ahead_, "a checkpoint after a step(false)");
  out.put(steps_);
  out.put(time_);
  out.put(ledger_);
  save_field(last_temperature_, out);
  temperature_->save(out);
}

void VerletIntegrator::restore(ArchiveReader& in) {
  steps_ = in.get<std::int64_t>("integrator step");
  time_ = in.get<double>("integrator time");
  if (time_ != static_cast<double>(steps_) * dt_)
    in.fail("integrator time", "the checkpoint's time is not its step count times this run's time step");
  ledger_ = in.get<EnergyLedger>("energy ledger");
  restore_field(last_temperature_, in, model_.particles.size());
  temperature_->restore(in);
  kicked_ahead_ = false;
}

double VerletIntegrator::elastic_energy() {
  // At the state of the last evaluation the springs change nothing; the books are kept anyway.
  evaluate_bonds({true});
  return total_bond_energy(model_.bonds);
}

double VerletIntegrator::kinetic_energy() const {
  COBEAM_VERIFY(!kicked_ahead_, "kinetic energy asked for after step(false): the velocities are half a step ahead");
  const Particles& p = model_.particles;
  double e = 0;
  for (std::size_t k = 0; k < p.size(); ++k)
    e += 0.5 * (p.mass[k] * p.velocity[k].squaredNorm() + p.inertia[k] * p.angular_velocity[k].squaredNorm());
  return e;
}

}  // namespace cobeam
