#pragma once
// Damping forces added after the bond forces (METHOD.md section 2). Local non-viscous (Cundall)
// damping does not change static equilibria; global viscous damping resists uniform motion, so it
// lags behind a thermal ramp (error ~ c / (omega_1^2 t_ramp)).
#include "cobeam/model/particles.hpp"

namespace cobeam {

enum class DampingKind { none, local, viscous };

struct Damping {
  DampingKind kind = DampingKind::local;
  double coefficient = 0;  // local: beta (dimensionless, 0..1); viscous: c (1/s)
};

/// Adds the damping force and torque to Particles::force/torque, from the current velocities.
/// With measure_power, returns the power the damping dissipates, sum of -F_damp.v - M_damp.w
/// (W, >= 0; deterministic for any thread count); else 0.
double apply_damping(const Damping& damping, Particles& particles, bool measure_power = false);

}  // namespace cobeam
