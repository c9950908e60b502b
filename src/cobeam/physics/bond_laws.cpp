#include "cobeam/physics/bond_law.hpp"

#include <array>

namespace cobeam {

// One line per law, each defined in its own file; a law's place is its index (Bonds::law).
BondLawEntry beam_bond_law();
BondLawEntry interface_spring_law();

std::span<const BondLawEntry> bond_laws() {
  static const std::array table = {beam_bond_law(), interface_spring_law()};
  static_assert(beam_law == 0 && spring_law == 1, "BondLaw (model/bonds.hpp) names the table's indices");
  return table;
}

BondPassTotals evaluate_bond_laws(Model& model, const BondKernelOptions& options) {
  BondPassTotals sum;
  for (const BondLawEntry& law : bond_laws()) {
    const BondPassTotals t = law.evaluate(model, options);
    sum.dissipated += t.dissipated;
    sum.released += t.released;
    sum.newly_broken += t.newly_broken;
  }
  return sum;
}

double stored_bond_energy(const Model& model, std::size_t k) {
  if (model.bonds.broken[k]) return 0.0;
  return bond_laws()[model.bonds.law[k]].energy(model, k);
}

std::string_view law_without_static_tangent(const Model& model) {
  const auto laws = bond_laws();
  std::array<bool, 256> present{};
  for (const std::uint8_t law : model.bonds.law) present[law] = true;
  for (std::size_t l = 0; l < laws.size(); ++l)
    if (present[l] && !laws[l].has_static_tangent) return laws[l].name;
  return {};
}

}  // namespace cobeam
