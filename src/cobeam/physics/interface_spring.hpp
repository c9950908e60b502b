#pragma once
// The DDZM interface spring (paper eq. 10, docs/theory/damage.md): a central spring that replaces a
// beam joining two phases. Its normal law is linear up to the critical opening u_c, then softens
// with an irreversible damage D driven by the largest opening reached:
//   D(u_max) = 0 for u_max <= u_c, 1 - exp(-(u_max - u_c) / u_d) beyond,
//   F_n = (1 - D) K0 u for u >= 0, K0 u in compression (no damage in compression),
// and the spring breaks past u_break (15 u_c in the paper). On monotonic opening the force is
// K0 u exp(-(u - u_c)/u_d): continuous at u_c, where it peaks at K0 u_c when u_d = u_c.
//
// Tangential part (selectable): a shear stiffness K_s on the chord's component u_s perpendicular to
// the mean of the two bond axes the particles carry (so a rigid rotation of the pair is free), with
// the damaged factor (1 - D) too; or none (the paper's normal-only spring). In "mixed" mode the
// damage is driven by the effective opening sqrt(<u>^2 + |u_s|^2) instead of the normal one.
// Forces and torques are the exact derivatives of the stored energy 0.5 (1-D) (K0 <u>^2 + K_s |u_s|^2)
// (+ 0.5 K0 u^2 in compression) at fixed D, so an undamaged spring conserves energy and every
// spring conserves linear and angular momentum.
#include <algorithm>
#include <cmath>
#include <cstdint>

#include "cobeam/core/vec.hpp"
#include "cobeam/model/interface_springs.hpp"

namespace cobeam {

/// Damage of the normal law at the largest (effective) opening reached.
inline double spring_damage(const SpringParameters& p, double max_opening) {
  if (max_opening <= p.critical_opening) return 0.0;
  return 1.0 - std::exp(-(max_opening - p.critical_opening) / p.decay_length);
}

/// Normal force (tension positive, N) on monotonic or history-dependent loading.
inline double spring_normal_force(const SpringParameters& p, double opening, double damage) {
  return opening >= 0 ? (1.0 - damage) * p.normal_stiffness * opening : p.normal_stiffness * opening;
}

/// Work per spring to break it by monotonic normal opening, with u_break -> infinity:
/// 0.5 K0 u_c^2 + K0 u_d (u_c + u_d); with u_d = u_c this is 2.5 K0 u_c^2 (docs/theory/damage.md).
inline double spring_fracture_work(const SpringParameters& p) {
  const double uc = p.critical_opening, ud = p.decay_length;
  return p.normal_stiffness * (0.5 * uc * uc + ud * (uc + ud));
}

/// Current state of a spring, world frame.
struct SpringGeometry {
  Vec3 chord;          // d = x_j - x_i, m
  Vec3 axis_i;         // bond axis carried by particle i (unit)
  Vec3 axis_j;         // bond axis carried by particle j (unit)
  double free_length;  // L_free = L0 (1 + alpha dT), m
};

struct SpringResult {
  Vec3 force_on_i;   // N; the force on j is its opposite
  Vec3 moment_on_i;  // N m
  Vec3 moment_on_j;
  double opening;        // u = L - L_free, m
  double shear_opening;  // |u_s|, m
  double energy;         // stored: 0.5 (1 - D) (K0 <u>^2 + K_s |u_s|^2) + 0.5 K0 <-u>^2, J
  double dissipated;     // energy dissipated by this update's damage growth, J (>= 0)
  bool broken;           // the opening passed u_break: the spring must be deleted
};

/// Evaluates the spring and advances its damage (irreversible). The dissipation of a damage
/// increment dD is 0.5 (K0 <u>^2 + K_s |u_s|^2) dD (the thermodynamic force of the damage),
/// integrated by the trapezoid rule between the last update's openings and this one's.
inline SpringResult interface_spring_update(const SpringGeometry& g, const SpringParameters& p, InterfaceShear shear,
                                            SpringState& state) {
  SpringResult r{};
  const double length = g.chord.norm();
  const Vec3 n = g.chord / length;
  r.opening = length - g.free_length;
  Vec3 us = Vec3::Zero();
  Vec3 e = Vec3::Zero();
  double axis_sum = 0;
  if (shear != InterfaceShear::none) {
    const Vec3 s = g.axis_i + g.axis_j;
    axis_sum = s.norm();
    e = s / axis_sum;
    us = g.chord - g.chord.dot(e) * e;
  }
  r.shear_opening = us.norm();
  const double tension = std::max(r.opening, 0.0);
  const double drive =
      shear == InterfaceShear::mixed ? std::sqrt(tension * tension + r.shear_opening * r.shear_opening) : r.opening;
  const double old_damage = state.damage;
  const double undamaged = 0.5 * (p.normal_stiffness * tension * tension + p.shear_stiffness * us.squaredNorm());
  if (drive > state.max_opening) {
    state.max_opening = drive;
    state.damage = spring_damage(p, drive);
  }
  r.broken = drive > p.break_opening;
  const double d = state.damage;
  const double fn = spring_normal_force(p, r.opening, d);
  const double ks = (1.0 - d) * p.shear_stiffness;
  r.force_on_i = fn * n + ks * us;
  r.moment_on_i = Vec3::Zero();
  r.moment_on_j = Vec3::Zero();
  if (shear != InterfaceShear::none && ks > 0) {
    // dE/dphi_i = -K_s (d.e)/|a_i + a_j| (a_i x u_s); the torques are its opposites.
    const double c = ks * g.chord.dot(e) / axis_sum;
    r.moment_on_i = c * g.axis_i.cross(us);
    r.moment_on_j = c * g.axis_j.cross(us);
  }
  const double compression = std::min(r.opening, 0.0);
  r.energy = (1.0 - d) * undamaged + 0.5 * p.normal_stiffness * compression * compression;
  r.dissipated = (d - old_damage) * 0.5 * (state.undamaged_energy + undamaged);
  state.undamaged_energy = undamaged;
  return r;
}

}  // namespace cobeam
