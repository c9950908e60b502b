#pragma once
// A bond law: how a bond carries load between its two particles. Every bond follows one law,
// Bonds::law, its index in bond_laws() (physics/bond_laws.cpp). A law's force pass writes the
// per-bond buffers of its own bonds only, so the passes of all laws together fill every slot once,
// in parallel without atomics; the gather (physics/bond_kernel.hpp) does not know the laws.
#include <cstddef>
#include <span>
#include <string_view>

#include "cobeam/model/model.hpp"
#include "cobeam/physics/bond_kernel.hpp"

namespace cobeam {

struct BondLawEntry {
  std::string_view name;  // in docs and messages
  // Writes the buffers of this law's bonds at the model's state; a law whose bonds carry state
  // (damage) advances it. Options as for the beam kernel (physics/bond_kernel.hpp).
  BondPassTotals (*evaluate)(Model& model, const BondKernelOptions& options);
  // Stored energy of one intact bond of this law, at the current state, changing nothing.
  double (*energy)(const Model& model, std::size_t bond);
  // Whether the static solver's tangent (solver/beam_tangent.hpp) is this law's derivative: a
  // static run refuses a model with bonds of a law without one.
  bool has_static_tangent;
};

/// Every law, in the order of their indices (Bonds::law; the BondLaw names in model/bonds.hpp).
std::span<const BondLawEntry> bond_laws();

/// Every law's force pass, in table order: each bond's slots from its own law.
BondPassTotals evaluate_bond_laws(Model& model, const BondKernelOptions& options);

/// Stored energy of bond k (0 for a broken bond) by its own law, changing nothing: what a bond
/// takes with it when a criterion deletes it.
double stored_bond_energy(const Model& model, std::size_t bond);

/// The name of the first law in the model without a static tangent; empty when every bond has one.
std::string_view law_without_static_tangent(const Model& model);

}  // namespace cobeam
