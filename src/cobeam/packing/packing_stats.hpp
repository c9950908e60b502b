#pragma once
// Statistics of a packing for reports (`cobeam pack`, `cobeam info`) and coordination control:
// the gap tolerance that gives a target mean coordination, bulk and surface-layer coordination and
// packing fraction, radius statistics, the largest overlap, and the contact-fabric anisotropy.
#include <array>
#include <vector>

#include "cobeam/packing/packing.hpp"

namespace cobeam {

/// The smallest gap tolerance h (m) such that bonding every pair with gap <= h gives a mean
/// coordination 2 N_b / N >= `coordination`. Throws UserError when even a tolerance of
/// `max_gap` (m) cannot reach it.
double gap_tolerance_for_coordination(const Packing& packing, double coordination, double max_gap);

struct PackingStats {
  std::size_t particles = 0;
  double packing_fraction = 0;
  // Of the box shrunk by `surface_depth` on every side: the volume of the spheres whose centres lie
  // in it over its volume, an estimate that is unbiased but noisy in a small region. NaN when the
  // region holds fewer than min_bulk_particles centres (a small or sparse packing).
  double bulk_packing_fraction = 0;
  std::size_t bulk_particles = 0;
  static constexpr std::size_t min_bulk_particles = 100;
  double surface_depth = 0;             // m: two mean diameters
  double radius_mean = 0, radius_min = 0, radius_max = 0, radius_std = 0;
  double coordination = 0, bulk_coordination = 0, surface_coordination = 0;  // at the gap tolerance
  std::vector<std::size_t> coordination_histogram;  // count of particles with k bonds, k = 0..
  double largest_overlap = 0;           // max (R_i + R_j - d_ij) / (R_i + R_j), 0 if none
  std::array<double, 3> fabric_eigenvalues{};  // of <n (x) n> over bonded pairs, ascending (sum 1)
};

PackingStats packing_stats(const Packing& packing, double gap_tolerance);

}  // namespace cobeam
