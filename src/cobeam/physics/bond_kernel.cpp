#include "cobeam/core/parallel.hpp"
#include "cobeam/physics/bond_kernel.hpp"

#include "cobeam/physics/beam_bond.hpp"

namespace cobeam {
namespace {

template <bool WithEnergy>
void bond_loop(const Particles& p, Bonds& b, double temperature_change) {
  const auto n_bonds = static_cast<std::ptrdiff_t>(b.size());
#pragma omp parallel for schedule(static) if (n_bonds >= parallel_min_items())
  for (std::ptrdiff_t k = 0; k < n_bonds; ++k) {
    if (b.law[k] != beam_law) continue;  // the spring kernel writes these slots
    if (b.broken[k]) {
      b.force_on_i[k].setZero();
      b.moment_on_i[k].setZero();
      b.moment_on_j[k].setZero();
      if constexpr (WithEnergy) b.energy[k] = 0;
      continue;
    }
    const std::uint32_t i = b.i[k], j = b.j[k];
    const Quat& qi = p.orientation[i];
    const Quat& qj = p.orientation[j];
    const BeamGeometry g{p.position[j] - p.position[i],
                         qi * b.axis_i[k],
                         qi * b.tangent_i[k],
                         qj * b.axis_j[k],
                         qj * b.tangent_j[k],
                         b.rest_length[k] * (1.0 + b.cte[k] * temperature_change)};
    const BeamStiffness stiffness{b.axial_stiffness[k], b.bending_stiffness[k], b.torsion_stiffness[k]};
    const BeamStrain strain = beam_strain(g);
    const BeamLoad load = beam_load(g, stiffness, strain);
    b.force_on_i[k] = load.force_on_i;
    b.moment_on_i[k] = load.moment_on_i;
    b.moment_on_j[k] = load.moment_on_j;
    if constexpr (WithEnergy) b.energy[k] = beam_energy(stiffness, strain);
  }
}

}  // namespace

void compute_bond_loads(const Particles& particles, Bonds& bonds, const BondKernelOptions& options) {
  const std::size_t n = bonds.size();
  if (bonds.force_on_i.size() != n) {
    bonds.force_on_i.assign(n, Vec3::Zero());
    bonds.moment_on_i.assign(n, Vec3::Zero());
    bonds.moment_on_j.assign(n, Vec3::Zero());
  }
  if (options.with_energy) {
    if (bonds.energy.size() != n) bonds.energy.assign(n, 0.0);
    bond_loop<true>(particles, bonds, options.temperature_change);
  } else {
    bond_loop<false>(particles, bonds, options.temperature_change);
  }
}

void gather_bond_loads(const Bonds& bonds, const Incidence& incidence, Particles& particles) {
  const auto n = static_cast<std::ptrdiff_t>(particles.size());
#pragma omp parallel for schedule(static) if (n >= parallel_min_items())
  for (std::ptrdiff_t p = 0; p < n; ++p) {
    Vec3 f = Vec3::Zero();
    Vec3 m = Vec3::Zero();
    for (std::uint32_t e = incidence.offsets[p]; e < incidence.offsets[p + 1]; ++e) {
      const std::uint32_t k = incidence.bond[e];
      if (incidence.is_i_end[e]) {
        f += bonds.force_on_i[k];
        m += bonds.moment_on_i[k];
      } else {
        f -= bonds.force_on_i[k];
        m += bonds.moment_on_j[k];
      }
    }
    particles.force[p] = f;
    particles.torque[p] = m;
  }
}

double total_bond_energy(const Bonds& bonds) {
  double e = 0;
  for (std::size_t k = 0; k < bonds.size(); ++k)
    if (!bonds.broken[k]) e += bonds.energy[k];
  return e;
}

}  // namespace cobeam
