#pragma once
// The DDZM interface springs of a model: the subset of bonds (Bonds::law == spring_law) that join
// two phases in a debonding run, with their parameters and their irreversible damage state. The
// spring kernel writes the bonds' own slots of the per-bond buffers, like the beam kernel.
#include <algorithm>
#include <cstdint>
#include <vector>

namespace cobeam {

enum class InterfaceShear : std::uint8_t { degraded, mixed, none };

// The parameters of one spring (the law itself: physics/interface_spring.hpp).
struct SpringParameters {
  double normal_stiffness;  // K0, N/m
  double shear_stiffness;   // K_s (undamaged), N/m; 0 with InterfaceShear::none
  double critical_opening;  // u_c, m
  double decay_length;      // u_d, m
  double break_opening;     // u_break, m (15 u_c in the paper)
};

// Its irreversible state.
struct SpringState {
  double max_opening = 0;       // largest opening reached (normal, or effective in mixed mode), m
  double damage = 0;            // D in [0, 1)
  double undamaged_energy = 0;  // 0.5 (K0 <u>^2 + K_s |u_s|^2) at the last update, J
};

struct InterfaceSprings {
  InterfaceShear shear = InterfaceShear::degraded;
  std::vector<std::uint32_t> bond;  // index into Bonds, ascending
  std::vector<SpringParameters> parameters;
  std::vector<SpringState> state;
  std::vector<double> dissipated;        // J, cumulative per spring
  std::vector<double> step_dissipated;   // J, in the last kernel call (scratch)
  std::vector<double> step_released;     // J, stored energy of a spring that broke in the last call
  std::vector<std::uint8_t> step_broke;  // 1: broke in the last call

  std::size_t size() const { return bond.size(); }
  /// Spring index of `bond_index` (which must be a spring): `bond` is ascending.
  std::size_t index_of(std::uint32_t bond_index) const {
    return static_cast<std::size_t>(std::lower_bound(bond.begin(), bond.end(), bond_index) - bond.begin());
  }
  bool empty() const { return bond.empty(); }
};

}  // namespace cobeam
