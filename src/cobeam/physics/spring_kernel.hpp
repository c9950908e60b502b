#pragma once
// The spring pass of a force evaluation: every DDZM interface spring evaluates its law at the
// particles' current state, advances its damage and writes its bond's slots of the per-bond
// buffers (no shared writes: parallel without atomics). A spring whose opening passes u_break is
// marked broken in Bonds::broken and stops acting. Calling it twice at the same state changes
// nothing the second time (damage only grows with the largest opening).
#include <cstddef>

#include "cobeam/model/bonds.hpp"
#include "cobeam/model/interface_springs.hpp"
#include "cobeam/model/particles.hpp"
#include "cobeam/physics/bond_kernel.hpp"

namespace cobeam {

/// The options as for the bond kernel (temperature, energies, observations), for the spring bonds.
BondPassTotals compute_spring_loads(const Particles& particles, Bonds& bonds, InterfaceSprings& springs,
                                      const BondKernelOptions& options);

struct SpringCounts {
  std::size_t total = 0, damaged = 0, broken = 0;  // damaged: D > 0 and not broken
};
SpringCounts count_springs(const Bonds& bonds, const InterfaceSprings& springs);

}  // namespace cobeam
