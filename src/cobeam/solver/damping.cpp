#include "cobeam/core/parallel.hpp"
#include "cobeam/solver/damping.hpp"

#include <cmath>

#include "cobeam/physics/bond_kernel.hpp"

namespace cobeam {
namespace {

// F_k <- F_k - beta |F_k| sign(v_k), per component. The sign is computed without a branch: the
// velocities' signs are random, and mispredicted branches made this pass cost more than a kick.
inline void local_damp(Vec3& f, const Vec3& v, double beta) {
  for (int a = 0; a < 3; ++a) {
    const double s = static_cast<double>(v[a] > 0) - static_cast<double>(v[a] < 0);
    f[a] -= beta * std::abs(f[a]) * s;
  }
}

inline void damp_particle(const Damping& damping, Particles& p, std::ptrdiff_t k) {
  const double c = damping.coefficient;
  if (damping.kind == DampingKind::local) {
    local_damp(p.force[k], p.velocity[k], c);
    local_damp(p.torque[k], p.angular_velocity[k], c);
  } else {
    p.force[k] -= (c * p.mass[k]) * p.velocity[k];
    p.torque[k] -= (c * p.inertia[k]) * p.angular_velocity[k];
  }
}

// Damps particle k and returns the energy its damping forces take out over the step's kicks.
inline double damp_particle_energy(const Damping& damping, Particles& p, std::ptrdiff_t k, double dt) {
  const Vec3 f0 = p.force[k], m0 = p.torque[k];
  damp_particle(damping, p, k);
  const Vec3 v_end = p.velocity[k] + (0.5 * dt / p.mass[k]) * p.force[k];
  const Vec3 w_end = p.angular_velocity[k] + (0.5 * dt / p.inertia[k]) * p.torque[k];
  return -dt * ((p.force[k] - f0).dot(v_end) + (p.torque[k] - m0).dot(w_end));
}

}  // namespace

double gather_damped_bond_loads(const Bonds& bonds, const Incidence& incidence, const Damping& damping,
                                Particles& p, double ledger_dt) {
  const auto n = static_cast<std::ptrdiff_t>(p.size());
  if (damping.kind == DampingKind::none || damping.coefficient == 0) {
    gather_bond_loads(bonds, incidence, p);
    return 0.0;
  }
  if (ledger_dt > 0)
    return deterministic_sum(n, [&](std::ptrdiff_t k) {
      gather_particle(bonds, incidence, static_cast<std::size_t>(k), p.force[k], p.torque[k]);
      return damp_particle_energy(damping, p, k, ledger_dt);
    });
#pragma omp parallel for schedule(static) if (n >= parallel_min_items())
  for (std::ptrdiff_t k = 0; k < n; ++k) {
    gather_particle(bonds, incidence, static_cast<std::size_t>(k), p.force[k], p.torque[k]);
    damp_particle(damping, p, k);
  }
  return 0.0;
}

}  // namespace cobeam
