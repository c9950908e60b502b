#pragma once
// What the RDEF check and the energy ledger read from each bond, filled by the bond and spring
// kernels in the pass that computes the bond's loads (BondKernelOptions::observe), so that
// neither needs a pass of its own over the bonds and their particles:
//  - virial d_b . f_b (d_b = x_j - x_i, f_b the action on i): the particle stress trace sums it
//    (damage/particle_removal.hpp);
//  - the bond's share of the work of a temperature step (physics/thermal_work.hpp), which needs
//    the particles' velocities at the evaluation.
// On the 2 M debonding step the two separate passes took 38 % of the step (perf, 2026-12-14).
#include "cobeam/model/bonds.hpp"
#include "cobeam/model/particles.hpp"
#include "cobeam/physics/beam_bond.hpp"  // COBEAM_INLINE
#include "cobeam/physics/bond_geometry.hpp"
#include "cobeam/physics/thermal_work.hpp"

namespace cobeam {

struct BondObservation {
  double virial;        // N m
  double thermal_work;  // J
};

/// For a chord x_j - x_i (c), the bond's force on i (f), v_j - v_i (w), its free-length growth
/// over the temperature step L0 alpha (dT_new - dT_old), its axial stiffness and the step dt.
/// On plain doubles: with 3-vector arguments (lanes::V3) GCC 12 kept the kernel lane's structs in
/// memory and left the lane loop unvectorised.
COBEAM_INLINE BondObservation observe_bond(double cx, double cy, double cz, double fx, double fy, double fz, double wx,
                                           double wy, double wz, double growth, double axial_stiffness, double dt) {
  const double inv_length = 1.0 / std::sqrt(cx * cx + cy * cy + cz * cz);
  const double nx = inv_length * cx, ny = inv_length * cy, nz = inv_length * cz;
  return {cx * fx + cy * fy + cz * fz,
          bond_thermal_work(fx * nx + fy * ny + fz * nz, growth, axial_stiffness, wx * nx + wy * ny + wz * nz, dt)};
}

/// Sizes Bonds::virial and thermal_work for a kernel pass that observes (each kernel fills only
/// its own bonds' slots, so both kernels call this).
inline void size_observations(Bonds& b) {
  if (b.virial.size() == b.size()) return;
  b.virial.assign(b.size(), 0.0);
  b.thermal_work.assign(b.size(), 0.0);
}

/// The growth of bond k's free length over the observed temperature step (0 without a previous field).
inline double observed_growth(const Particles& p, const Bonds& b, std::size_t k, const TemperatureField* previous) {
  return previous ? free_length_growth(b, k, p.temperature, *previous) : 0.0;
}

/// Fills Bonds::virial[k] and thermal_work[k] from force_on_i[k] as stored (zero for a broken
/// bond), for the free-length growth `growth` (observed_growth). For the bonds a kernel does not
/// take through its lanes.
inline void observe_stored_bond(const Particles& p, Bonds& b, std::size_t k, double growth, double dt) {
  if (b.broken[k]) {
    b.virial[k] = 0;
    b.thermal_work[k] = 0;
    return;
  }
  const std::size_t i = b.i[k], j = b.j[k];
  const Vec3 c = bond_chord(p, b, k), f = b.force_on_i[k], w = p.velocity[j] - p.velocity[i];
  const BondObservation o =
      observe_bond(c.x(), c.y(), c.z(), f.x(), f.y(), f.z(), w.x(), w.y(), w.z(), growth, b.axial_stiffness[k], dt);
  b.virial[k] = o.virial;
  b.thermal_work[k] = o.thermal_work;
}

}  // namespace cobeam
