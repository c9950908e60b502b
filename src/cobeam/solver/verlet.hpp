#pragma once
// Explicit velocity Verlet (kick-drift-kick) for translations and rotations (docs/theory/time_integration.md):
// v += dt/2 F/m, w += dt/2 M/J; x += dt v, q = exp(dt w) q; loads; v += dt/2 F/m, w += dt/2 M/J.
// Inertia is isotropic, so there is no gyroscopic term and the rotation update is exact for a
// torque-free particle. The integrator owns no physics: it calls the bond kernel, the damping and
// the constraints in that order. A step makes five passes over memory: kick, drift, bond pass,
// gather, and damping with the second kick (bench/step_passes times them, and the fused variants);
// four when the caller does not look at the state between two steps (step(false)), since the
// next step's first kick then joins the last pass.
#include <cstdint>
#include <functional>
#include <memory>

#include "cobeam/core/binary_archive.hpp"
#include "cobeam/core/piecewise_linear.hpp"
#include "cobeam/model/model.hpp"
#include "cobeam/physics/bond_kernel.hpp"
#include "cobeam/solver/constraints.hpp"
#include "cobeam/solver/damping.hpp"
#include "cobeam/solver/energy_ledger.hpp"
#include "cobeam/thermal/temperature_source.hpp"

namespace cobeam {

class VerletIntegrator {
 public:
  /// `temperature` sets the particles' field before every force evaluation.
  VerletIntegrator(Model& model, Constraints& constraints, Damping damping,
                   std::shared_ptr<TemperatureSource> temperature, double dt);
  /// The same with a uniform history dT(t) (thermal/uniform_history.hpp).
  VerletIntegrator(Model& model, Constraints& constraints, Damping damping, PiecewiseLinear temperature_change,
                   double dt);

  /// Called after the bond pass and the gather of every step, before the damping and the kick use
  /// the loads (so it may read the per-bond buffers, Particles::force/torque and, when observed,
  /// Particles::virial). It may delete bonds or remove particles (damage); returning true makes
  /// the integrator repeat the bond pass and the gather.
  using AfterLoads = std::function<bool(std::int64_t step)>;
  void set_after_loads(AfterLoads hook) { after_loads_ = std::move(hook); }
  /// Accumulate the energy ledger (thermal work and damping dissipation every step; the thermal
  /// work makes the bond pass read the velocities too when the temperature changes). Spring
  /// dissipation and breakage are always kept.
  void track_energy(bool on) { track_energy_ = on; }
  /// Have each step's force evaluation, the one the hook sees, fill Bonds::virial and
  /// Particles::virial (for particle stresses, damage/particle_removal.hpp); off by default.
  void observe_bond_virials(bool on) { observe_virials_ = on; }
  EnergyLedger& ledger() { return ledger_; }
  const EnergyLedger& ledger() const { return ledger_; }

  /// Loads at the current state; call once before the first step.
  void initialise();
  /// One step. observed_after = false promises that nothing looks at the particles (velocities,
  /// loads, positions) before the next step(): this step's last pass then also does the next
  /// step's first half kick, from the same loads, which saves a pass over the particles and gives
  /// the same bits. The velocities are left half a step ahead until a step(true).
  void step(bool observed_after = true);
  bool kicked_ahead() const { return kicked_ahead_; }
  /// The integrator's own state for a checkpoint: time, steps, ledger and the field of the last
  /// force evaluation. Only after a step(true) (or initialise), when nothing is kicked ahead.
  void save(ArchiveWriter& out) const;
  /// Takes a saved state back, in place of initialise(); the particles' state is restored apart.
  void restore(ArchiveReader& in);
  /// Recomputes bond loads with energies at the current state (for output; does not advance).
  double elastic_energy();
  double kinetic_energy() const;

  double time() const { return time_; }
  double dt() const { return dt_; }
  std::int64_t steps_done() const { return steps_; }
  /// The particles' mean dT at the last force evaluation (a uniform field: its value).
  double temperature_change() const { return model_.particles.temperature.mean(); }

 private:
  // The beam and spring passes into the per-bond buffers; spring dissipation and breakage to the ledger.
  void evaluate_bonds(const BondKernelOptions& options);
  // evaluate_bonds at the current time, and the thermal work since the last evaluation.
  void evaluate_loads(bool with_energy);
  // After the gather: the reactions, then per particle: damping, blocked components zeroed and Kicks
  // half kicks (1: the step's second; 2: and the next step's first), then the velocity
  // constraints. accumulate: add this evaluation's damping power x dt to the ledger (once per step).
  template <int Kicks>
  void finish_loads(bool accumulate);
  void kick();  // v += dt/2 F/m, w += dt/2 M/J

  Model& model_;
  Constraints& constraints_;
  Damping damping_;
  std::shared_ptr<TemperatureSource> temperature_;

 public:
  const TemperatureSource& temperature_source() const { return *temperature_; }

 private:
  double dt_;
  double time_ = 0;
  std::int64_t steps_ = 0;
  AfterLoads after_loads_;
  bool track_energy_ = false;
  bool observe_virials_ = false;
  EnergyLedger ledger_;
  TemperatureField last_temperature_;  // the field of the last force evaluation
  bool kicked_ahead_ = false;          // the next step's first half kick is done (step(false))
};

}  // namespace cobeam
