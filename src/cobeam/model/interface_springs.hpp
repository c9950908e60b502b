#pragma once
// The DDZM interface springs of a model: the subset of bonds (Bonds::law == spring_law) that join
// two phases in a debonding run, with their parameters and their irreversible damage state. The
// spring kernel writes the bonds' own slots of the per-bond buffers, like the beam kernel.
#include <algorithm>
#include <cstdint>
#include <vector>

#include "cobeam/physics/interface_spring.hpp"

namespace cobeam {

struct InterfaceSprings {
  InterfaceShear shear = InterfaceShear::degraded;
  std::vector<std::uint32_t> bond;              // index into Bonds, ascending
  std::vector<SpringParameters> parameters;
  std::vector<SpringState> state;
  std::vector<double> dissipated;               // J, cumulative per spring
  std::vector<double> step_dissipated;          // J, in the last kernel call (scratch)
  std::vector<double> step_released;            // J, stored energy of a spring that broke in the last call
  std::vector<std::uint8_t> step_broke;         // 1: broke in the last call

  std::size_t size() const { return bond.size(); }
  /// Spring index of `bond_index` (which must be a spring): `bond` is ascending.
  std::size_t index_of(std::uint32_t bond_index) const {
    return static_cast<std::size_t>(std::lower_bound(bond.begin(), bond.end(), bond_index) - bond.begin());
  }
  bool empty() const { return bond.empty(); }
};

}  // namespace cobeam
