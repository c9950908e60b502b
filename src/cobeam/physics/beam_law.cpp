// The cohesive Euler-Bernoulli beam (docs/theory/beam_law.md): the law every bond of a packing
// starts with. Its force pass is the vectorised kernel of physics/bond_kernel.cpp.
#include "cobeam/physics/beam_bond.hpp"
#include "cobeam/physics/bond_geometry.hpp"
#include "cobeam/physics/bond_law.hpp"

namespace cobeam {

namespace {
BondPassTotals evaluate_beams(Model& m, const BondKernelOptions& options) {
  compute_bond_loads(m.particles, m.bonds, options);
  return {};  // beams break only by a damage criterion, after the pass
}

double beam_bond_energy(const Model& m, std::size_t k) {
  return beam_energy(beam_stiffness_of(m.bonds, k), beam_strain(beam_geometry(m.particles, m.bonds, k)));
}
}  // namespace

BondLawEntry beam_bond_law() { return {"beam", evaluate_beams, beam_bond_energy, true}; }

}  // namespace cobeam
