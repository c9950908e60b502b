#pragma once
// The Model aggregates the plain data of a simulation; it has no behaviour of its own.
#include <vector>

#include "cobeam/model/bonds.hpp"
#include "cobeam/model/box.hpp"
#include "cobeam/model/interface_springs.hpp"
#include "cobeam/model/material.hpp"
#include "cobeam/model/particles.hpp"
#include "cobeam/model/periodic_cell.hpp"

namespace cobeam {

struct Model {
  Box box;                          // the reference box (a periodic cell's unstretched size)
  PeriodicCell cell;                // the axes along which the box repeats, and its stretch
  Particles particles;
  Bonds bonds;
  Incidence incidence;
  InterfaceSprings springs;         // empty unless the run debonds with DDZM springs
  std::vector<Material> materials;  // indexed by Particles::phase
  double packing_fraction = 0;      // of the packing: sum of particle volumes / box volume
  std::size_t dropped_unbonded = 0; // packing particles left out because no bond reached them
};

}  // namespace cobeam
