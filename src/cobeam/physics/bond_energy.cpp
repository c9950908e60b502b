#include "cobeam/physics/bond_energy.hpp"

#include "cobeam/core/error.hpp"
#include "cobeam/physics/beam_bond.hpp"

namespace cobeam {

double bond_energy(const Particles& p, const Bonds& b, const InterfaceSprings& s, std::size_t k,
                   double temperature_change) {
  if (b.broken[k]) return 0.0;
  const std::uint32_t i = b.i[k], j = b.j[k];
  const Quat& qi = p.orientation[i];
  const Quat& qj = p.orientation[j];
  const double free_length = b.rest_length[k] * (1.0 + b.cte[k] * temperature_change);
  if (b.law[k] == spring_law) {
    const std::size_t q = s.index_of(static_cast<std::uint32_t>(k));
    COBEAM_VERIFY(q < s.size() && s.bond[q] == k, "bond " << k << " is a spring without spring data");
    SpringState state = s.state[q];  // a copy: evaluating must not advance the damage
    const SpringGeometry g{p.position[j] - p.position[i], qi * b.axis_i[k], qj * b.axis_j[k], free_length};
    return interface_spring_update(g, s.parameters[q], s.shear, state).energy;
  }
  const BeamGeometry g{p.position[j] - p.position[i], qi * b.axis_i[k], qi * b.tangent_i[k], qj * b.axis_j[k],
                       qj * b.tangent_j[k], free_length};
  const BeamStiffness stiffness{b.axial_stiffness[k], b.bending_stiffness[k], b.torsion_stiffness[k]};
  return beam_energy(stiffness, beam_strain(g));
}

}  // namespace cobeam
