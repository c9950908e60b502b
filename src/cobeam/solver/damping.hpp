#pragma once
// Damping forces added to the bond forces of a particle (docs/theory/time_integration.md). Local non-viscous
// (Cundall) damping does not change static equilibria; global viscous damping resists uniform
// motion, so it lags behind a thermal ramp (error ~ c / (omega_1^2 t_ramp)). Per particle, so that
// the integrator applies them in the same pass as the second kick (solver/verlet.cpp).
#include <cmath>

#include "cobeam/model/particles.hpp"

namespace cobeam {

enum class DampingKind { none, local, viscous };

struct Damping {
  DampingKind kind = DampingKind::local;
  double coefficient = 0;  // local: beta (dimensionless, 0..1); viscous: c (1/s)

  bool active() const { return kind != DampingKind::none && coefficient != 0; }
};

namespace detail {
// F_k <- F_k - beta |F_k| sign(v_k), per component. The sign is computed without a branch: the
// velocities' signs are random, and mispredicted branches made this pass cost more than a kick.
inline void local_damp(Vec3& f, const Vec3& v, double beta) {
  for (int a = 0; a < 3; ++a) {
    const double s = static_cast<double>(static_cast<int>(v[a] > 0) - static_cast<int>(v[a] < 0));
    f[a] -= beta * std::abs(f[a]) * s;
  }
}
}  // namespace detail

/// Adds the damping force and torque of particle k, from its current velocities, to
/// Particles::force[k] and torque[k]. Call only when damping.active().
inline void damp_particle(const Damping& damping, Particles& p, std::size_t k) {
  const double c = damping.coefficient;
  if (damping.kind == DampingKind::local) {
    detail::local_damp(p.force[k], p.velocity[k], c);
    detail::local_damp(p.torque[k], p.angular_velocity[k], c);
  } else {
    p.force[k] -= (c * p.mass[k]) * p.velocity[k];
    p.torque[k] -= (c * p.inertia[k]) * p.angular_velocity[k];
  }
}

/// damp_particle, returning the energy (J) the damping forces take out over the two half kicks of
/// velocity Verlet that use them: -dt F_damp.(v + dt F / (2 m)) (and the same for rotations), v
/// being the mid-step velocity at the force evaluation and F the damped total force; exact for
/// those kicks when no constraint acts on the particle. half_dt_over_mass = (dt/2) / m and
/// half_dt_over_inertia = (dt/2) / J are the kick's own factors, passed in so that the pass that
/// also kicks divides once.
[[gnu::always_inline]] inline double damp_particle_energy(const Damping& damping, Particles& p, std::size_t k,
                                                          double dt, double half_dt_over_mass,
                                                          double half_dt_over_inertia) {
  const Vec3 f0 = p.force[k], m0 = p.torque[k];
  damp_particle(damping, p, k);
  const Vec3 v_end = p.velocity[k] + half_dt_over_mass * p.force[k];
  const Vec3 w_end = p.angular_velocity[k] + half_dt_over_inertia * p.torque[k];
  return -dt * ((p.force[k] - f0).dot(v_end) + (p.torque[k] - m0).dot(w_end));
}

}  // namespace cobeam
