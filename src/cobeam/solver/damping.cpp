#include "cobeam/core/parallel.hpp"
#include "cobeam/solver/damping.hpp"

#include <cmath>

namespace cobeam {
namespace {

// F_k <- F_k - beta |F_k| sign(v_k), per component; returns the power the damping takes out.
inline double local_damp(Vec3& f, const Vec3& v, double beta) {
  double power = 0;
  for (int a = 0; a < 3; ++a) {
    const double s = v[a] > 0 ? 1.0 : (v[a] < 0 ? -1.0 : 0.0);
    const double df = beta * std::abs(f[a]) * s;
    f[a] -= df;
    power += df * v[a];
  }
  return power;
}

// Damping of particle k; returns the power it dissipates (>= 0).
inline double damp_particle(const Damping& damping, Particles& p, std::ptrdiff_t k) {
  const double c = damping.coefficient;
  if (damping.kind == DampingKind::local)
    return local_damp(p.force[k], p.velocity[k], c) + local_damp(p.torque[k], p.angular_velocity[k], c);
  p.force[k] -= (c * p.mass[k]) * p.velocity[k];
  p.torque[k] -= (c * p.inertia[k]) * p.angular_velocity[k];
  return c * (p.mass[k] * p.velocity[k].squaredNorm() + p.inertia[k] * p.angular_velocity[k].squaredNorm());
}

}  // namespace

double apply_damping(const Damping& damping, Particles& p, bool measure_power) {
  if (damping.kind == DampingKind::none || damping.coefficient == 0) return 0.0;
  const auto n = static_cast<std::ptrdiff_t>(p.size());
  if (measure_power) return deterministic_sum(n, [&](std::ptrdiff_t k) { return damp_particle(damping, p, k); });
#pragma omp parallel for schedule(static) if (n >= parallel_min_items())
  for (std::ptrdiff_t k = 0; k < n; ++k) damp_particle(damping, p, k);
  return 0.0;
}

}  // namespace cobeam
