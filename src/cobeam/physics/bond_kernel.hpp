#pragma once
// The bond pass of a force evaluation: every bond reads its two particles and writes its own slots
// of the per-bond buffers (Bonds::force_on_i, moment_on_i, moment_on_j). No bond writes anything
// shared, so the loop is parallel without atomics. The particle pass (gather) is below.
#include "cobeam/model/bonds.hpp"
#include "cobeam/model/particles.hpp"

namespace cobeam {

/// The free lengths follow the particles' temperature field (Particles::temperature; paper eq. 7,
/// each half of a beam at its own end's dT: physics/bond_geometry.hpp).
struct BondKernelOptions {
  bool with_energy = false;  // also fill Bonds::energy
  // Also fill Bonds::virial and Bonds::thermal_work (physics/bond_observation.hpp): the latter for
  // the step from the field `previous_temperature` (null: no step) to the particles' own, with the
  // particles' current velocities and time step dt (0: no kick term).
  bool observe = false;
  const TemperatureField* previous_temperature = nullptr;
  double dt = 0;  // s
};

/// What a force pass did beyond the loads: the energy that damage took out of the bonds (none for
/// beams, which break only by a damage criterion after the pass).
struct BondPassTotals {
  double dissipated = 0;  // J, by damage growth in this pass
  double released = 0;    // J, stored energy of the bonds that broke in this pass
  std::size_t newly_broken = 0;
};

/// Evaluates every intact bond at the particles' current state.
void compute_bond_loads(const Particles& particles, Bonds& bonds, const BondKernelOptions& options);

/// Bond force and moment on particle p: its incident bonds' buffers summed in bond order (j ends,
/// then i ends; model/bonds.hpp). Every gather goes through this, so the same particle gets the
/// same bits from each. Two loops instead of one with a test per entry: which end a particle is
/// of a bond is random, and the mispredicted branch cost more than the sums.
/// WithVirial: also sums Bonds::virial into *virial (the j-end entries' reads are the gather's
/// dearest, so the sum costs least here, not in a pass of its own).
template <bool WithVirial = false>
inline void gather_particle(const Bonds& bonds, const Incidence& incidence, std::size_t p, Vec3& force, Vec3& moment,
                            double* virial = nullptr) {
  // On doubles, not Vec3: the same sums in the same order (the same bits), in 0.85-0.89 of the
  // time of Eigen's 3-vector updates (2 M silica, runs of 15 and 21 interleaved rounds,
  // 2026-12-14). Sums in locals: written through the references, the loop would store every
  // partial sum, since the compiler cannot rule out that they alias the buffers.
  const double* f_i = bonds.force_on_i.data()->data();
  const double* m_i = bonds.moment_on_i.data()->data();
  const double* m_j = bonds.moment_on_j.data()->data();
  const double* w = WithVirial ? bonds.virial.data() : nullptr;
  double fx = 0, fy = 0, fz = 0, mx = 0, my = 0, mz = 0, ws = 0;
  for (std::uint32_t e = incidence.j_offsets[p]; e < incidence.j_offsets[p + 1]; ++e) {
    const std::size_t b = incidence.j_bond[e], k = 3 * b;
    fx -= f_i[k], fy -= f_i[k + 1], fz -= f_i[k + 2];
    mx += m_j[k], my += m_j[k + 1], mz += m_j[k + 2];
    if constexpr (WithVirial) ws += w[b];
  }
  for (std::size_t b = incidence.i_begin[p]; b < incidence.i_begin[p + 1]; ++b) {
    const std::size_t k = 3 * b;
    fx += f_i[k], fy += f_i[k + 1], fz += f_i[k + 2];
    mx += m_i[k], my += m_i[k + 1], mz += m_i[k + 2];
    if constexpr (WithVirial) ws += w[b];
  }
  force = {fx, fy, fz};
  moment = {mx, my, mz};
  if constexpr (WithVirial) *virial = ws;
}

/// Sums the per-bond buffers into Particles::force and Particles::torque (overwriting them), in
/// the incidence order, so the result is the same bits for any thread count. with_virial: also
/// Bonds::virial into Particles::virial (after a kernel pass that observed the bonds).
void gather_bond_loads(const Bonds& bonds, const Incidence& incidence, Particles& particles, bool with_virial = false);

/// Sum of Bonds::energy over intact bonds (serial, fixed order). Call after a kernel with energy.
double total_bond_energy(const Bonds& bonds);

}  // namespace cobeam
