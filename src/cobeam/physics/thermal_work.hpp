#pragma once
// Work done on the system by a change of the temperature field between two force evaluations
// of velocity Verlet. The free length of bond b grows by dL_b (L0_b alpha_b (dT_new - dT_old) for
// a uniform field; physics/bond_geometry.hpp):
//  - at the fixed new positions its stored energy grows by -(T_b + k_b dL_b / 2) dL_b, T_b being
//    its tension at the new free length (exact for a linear axial law);
//  - the changed force, k_b dL_b along the bond, also acts in the half kick that ends the step,
//    which adds (dt/2) k_b dL_b (v_j - v_i).n with the mid-step velocities the particles have when
//    the loads are evaluated. Without this term the ledger errs at first order in dt (tested).
// Springs use their undamaged K0 for k_b (their share of the work is small).
// The integrator takes the bonds' shares from the kernels' pass (physics/bond_observation.hpp);
// thermal_work() below is the same sum in a pass of its own, the reference the tests compare with.
#include "cobeam/model/bonds.hpp"
#include "cobeam/model/particles.hpp"
#include "cobeam/model/temperature_field.hpp"

namespace cobeam {

/// One bond's share: tension T_b (N), growth dL_b (m), k_b (N/m), (v_j - v_i).n (m/s), dt (s).
inline double bond_thermal_work(double tension, double growth, double axial_stiffness, double stretch_rate, double dt) {
  return -(tension + 0.5 * axial_stiffness * growth) * growth + 0.5 * dt * axial_stiffness * growth * stretch_rate;
}

/// Call after the bond (and spring) kernels have filled the buffers at the particles' field, with
/// the velocities of that moment; `before` is the field of the previous evaluation; dt = 0 leaves
/// out the kick term. Deterministic for any thread count.
double thermal_work(const Particles& particles, const Bonds& bonds, const TemperatureField& before, double dt);

/// Sum of Bonds::thermal_work, in bond order, after kernels that observed the bonds
/// (BondKernelOptions::observe). Deterministic for any thread count.
double observed_thermal_work(const Bonds& bonds);

}  // namespace cobeam
