#include "cobeam/core/parallel.hpp"
#include "cobeam/solver/verlet.hpp"

#include "cobeam/core/error.hpp"
#include "cobeam/physics/bond_kernel.hpp"
#include "cobeam/physics/spring_kernel.hpp"
#include "cobeam/physics/thermal_work.hpp"

namespace cobeam {

VerletIntegrator::VerletIntegrator(Model& model, Constraints& constraints, Damping damping,
                                   PiecewiseLinear temperature_change, double dt)
    : model_(model), constraints_(constraints), damping_(damping), temperature_(std::move(temperature_change)), dt_(dt) {
  COBEAM_VERIFY(dt > 0, "dt " << dt);
}

void VerletIntegrator::evaluate_bonds(double temperature, bool with_energy) {
  compute_bond_loads(model_.particles, model_.bonds, {temperature, with_energy});
  if (model_.springs.empty()) return;
  const SpringPassTotals t =
      compute_spring_loads(model_.particles, model_.bonds, model_.springs, temperature, with_energy);
  ledger_.interface_dissipation += t.dissipated;
  ledger_.breakage_energy += t.released;
}

void VerletIntegrator::compute_loads(bool with_energy, bool accumulate) {
  Particles& p = model_.particles;
  const double temperature = temperature_.value(time_);
  evaluate_bonds(temperature, with_energy);
  if (track_energy_ && temperature != last_temperature_)
    ledger_.thermal_work += thermal_work(p, model_.bonds, temperature, last_temperature_, dt_);
  last_temperature_ = temperature;
  // The reactions take the undamped bond loads, so they are gathered from the bond buffers; the
  // particles get their loads gathered and damped in one pass.
  constraints_.record_reactions(model_.bonds, model_.incidence);
  ledger_.damping_dissipation += gather_damped_bond_loads(model_.bonds, model_.incidence, damping_, p,
                                                          track_energy_ && accumulate ? dt_ : 0.0);
  constraints_.zero_blocked_loads(p);
}

void VerletIntegrator::initialise() {
  constraints_.enforce_positions(model_.particles, time_);
  constraints_.enforce_velocities(model_.particles, time_);
  last_temperature_ = temperature_.value(time_);
  compute_loads(false, false);
}

void VerletIntegrator::kick() {
  Particles& p = model_.particles;
  const double half = 0.5 * dt_;
  const auto n = static_cast<std::ptrdiff_t>(p.size());
#pragma omp parallel for schedule(static) if (n >= parallel_min_items())
  for (std::ptrdiff_t k = 0; k < n; ++k) {
    p.velocity[k] += (half / p.mass[k]) * p.force[k];
    p.angular_velocity[k] += (half / p.inertia[k]) * p.torque[k];
  }
  constraints_.enforce_velocities(p, time_);
}

void VerletIntegrator::step() {
  Particles& p = model_.particles;
  kick();
  const auto n = static_cast<std::ptrdiff_t>(p.size());
  const double dt = dt_;
#pragma omp parallel for schedule(static) if (n >= parallel_min_items())
  for (std::ptrdiff_t k = 0; k < n; ++k) {
    p.position[k] += dt * p.velocity[k];
    p.orientation[k] = (quat_from_rotation_vector(dt * p.angular_velocity[k]) * p.orientation[k]).normalized();
  }
  ++steps_;
  time_ = static_cast<double>(steps_) * dt_;  // no accumulated round-off in t
  constraints_.enforce_positions(p, time_);
  compute_loads(false, true);
  if (after_loads_ && after_loads_(steps_)) compute_loads(false, false);
  kick();
}

double VerletIntegrator::elastic_energy() {
  // At the state of the last evaluation the springs change nothing; the books are kept anyway.
  evaluate_bonds(temperature_.value(time_), true);
  return total_bond_energy(model_.bonds);
}

double VerletIntegrator::kinetic_energy() const {
  const Particles& p = model_.particles;
  double e = 0;
  for (std::size_t k = 0; k < p.size(); ++k)
    e += 0.5 * (p.mass[k] * p.velocity[k].squaredNorm() + p.inertia[k] * p.angular_velocity[k].squaredNorm());
  return e;
}

}  // namespace cobeam
