#pragma once
// A random array of parallel fibres in a periodic cell (phases.fibres): N infinite cylinders of one
// radius along a box axis, at a target area fraction of the cell's section, no two closer than a
// minimum gap between surfaces (to each other's nearest periodic image). Made by Monte Carlo
// shaking from a square arrangement: each sweep tries one random move per fibre, kept when it
// leaves every gap at least the minimum; the step adapts toward a third of the moves kept.
// Deterministic for a seed (packing/size_factors.hpp's generator).
#include <cstdint>
#include <string>
#include <vector>

#include "cobeam/model/box.hpp"
#include "cobeam/packing/phase_geometry.hpp"

namespace cobeam {

struct FibreArraySettings {
  int axis = 0;             // the fibres run along this box axis
  int count = 0;            // N
  double fraction = 0;      // N pi r^2 / the cell's section
  double min_gap = 0;       // m, between fibre surfaces
  std::uint64_t seed = 1;
  int sweeps = 2000;        // Monte Carlo sweeps (one trial move per fibre each)
};

struct FibreArray {
  int axis = 0;
  double radius = 0;         // m
  std::vector<Vec3> centre;  // a point on each fibre's axis, inside the box (axis coordinate: the box's middle)
  double acceptance = 0;     // of the trial moves, over all sweeps
  double smallest_gap = 0;   // m, between surfaces, at the end
};

/// UserError when the fibres do not fit the square start arrangement with the gap (fraction too
/// high for the count and gap).
FibreArray random_fibre_array(const Box& box, const FibreArraySettings& settings);

/// The cylinders of the array as inclusions of `phase`, named `name`_k, each fibre with its
/// periodic images that reach into the box (named `name`_k_image), so that a particle near a face
/// finds the fibre across it.
std::vector<Inclusion> fibre_inclusions(const FibreArray& array, const Box& box, std::uint8_t phase,
                                        const std::string& name);

}  // namespace cobeam
