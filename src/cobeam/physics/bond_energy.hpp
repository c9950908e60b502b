#pragma once
// Stored energy of one bond (beam or interface spring) at the current state, without changing any
// state: what a bond takes with it when a criterion deletes it.
#include <cstddef>

#include "cobeam/model/bonds.hpp"
#include "cobeam/model/interface_springs.hpp"
#include "cobeam/model/particles.hpp"

namespace cobeam {

/// At the particles' temperature field.
double bond_energy(const Particles& particles, const Bonds& bonds, const InterfaceSprings& springs, std::size_t bond);

}  // namespace cobeam
