// The DDZM interface spring (docs/theory/damage.md): the law of the bonds that join two phases
// when the case debonds (damage/interface_setup.cpp turns those beams into springs). Its force
// pass is physics/spring_kernel.cpp; its damage grows in that pass.
#include "cobeam/core/error.hpp"
#include "cobeam/physics/bond_geometry.hpp"
#include "cobeam/physics/bond_law.hpp"
#include "cobeam/physics/interface_spring.hpp"
#include "cobeam/physics/spring_kernel.hpp"

namespace cobeam {

namespace {
BondPassTotals evaluate_springs(Model& m, const BondKernelOptions& options) {
  if (m.springs.empty()) return {};
  return compute_spring_loads(m.particles, m.bonds, m.springs, options);
}

double spring_bond_energy(const Model& m, std::size_t k) {
  const InterfaceSprings& s = m.springs;
  const std::size_t q = s.index_of(static_cast<std::uint32_t>(k));
  COBEAM_VERIFY(q < s.size() && s.bond[q] == k, "bond " << k << " is a spring without spring data");
  SpringState state = s.state[q];  // a copy: evaluating must not advance the damage
  return interface_spring_update(spring_geometry(m.particles, m.bonds, k), s.parameters[q], s.shear, state).energy;
}
}  // namespace

BondLawEntry interface_spring_law() { return {"interface_spring", evaluate_springs, spring_bond_energy, false}; }

}  // namespace cobeam
