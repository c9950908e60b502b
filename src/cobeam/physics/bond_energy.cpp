#include "cobeam/physics/bond_energy.hpp"

#include "cobeam/core/error.hpp"
#include "cobeam/physics/bond_geometry.hpp"

namespace cobeam {

double bond_energy(const Particles& p, const Bonds& b, const InterfaceSprings& s, std::size_t k) {
  if (b.broken[k]) return 0.0;
  if (b.law[k] == spring_law) {
    const std::size_t q = s.index_of(static_cast<std::uint32_t>(k));
    COBEAM_VERIFY(q < s.size() && s.bond[q] == k, "bond " << k << " is a spring without spring data");
    SpringState state = s.state[q];  // a copy: evaluating must not advance the damage
    return interface_spring_update(spring_geometry(p, b, k), s.parameters[q], s.shear, state).energy;
  }
  return beam_energy(beam_stiffness_of(b, k), beam_strain(beam_geometry(p, b, k)));
}

}  // namespace cobeam
