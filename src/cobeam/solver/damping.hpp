#pragma once
// Damping forces added after the bond forces (METHOD.md section 2). Local non-viscous (Cundall)
// damping does not change static equilibria; global viscous damping resists uniform motion, so it
// lags behind a thermal ramp (error ~ c / (omega_1^2 t_ramp)).
#include "cobeam/model/bonds.hpp"
#include "cobeam/model/particles.hpp"

namespace cobeam {

enum class DampingKind { none, local, viscous };

struct Damping {
  DampingKind kind = DampingKind::local;
  double coefficient = 0;  // local: beta (dimensionless, 0..1); viscous: c (1/s)
};

/// The bond loads gathered into Particles::force/torque (gather_bond_loads), with the damping force
/// and torque from the current velocities added, in one pass: the loads are written once and not
/// read back. With ledger_dt > 0, returns the energy (J) the damping forces take out over the two
/// half kicks of velocity Verlet that use them: -dt F_damp.(v + dt F / (2 m)) (and the same for
/// rotations), v being the mid-step velocity at the force evaluation and F the damped total force;
/// exact for those kicks when no constraint acts on the particle. Deterministic for any thread count.
double gather_damped_bond_loads(const Bonds& bonds, const Incidence& incidence, const Damping& damping,
                                Particles& particles, double ledger_dt = 0);

}  // namespace cobeam
