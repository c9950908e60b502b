#pragma once
// Space-filling-curve order of points: sorting particles along a Morton (Z-order) curve puts
// neighbours in space near each other in memory, so the bond kernel's reads of its two particles
// hit the cache. A Lubachevsky-Stillinger packing comes out in random order; in that order a bond
// kernel pass over a 30k-sphere sample runs several times slower than over a lattice.
#include <cstddef>
#include <vector>

#include "cobeam/core/vec.hpp"
#include "cobeam/model/box.hpp"

namespace cobeam {

/// Morton key of x in box: 21 bits per axis, interleaved (x in the lowest bit).
std::uint64_t morton_key(const Vec3& x, const Box& box);

/// Indices of `points` sorted by Morton key (ties by index): deterministic.
std::vector<std::size_t> morton_order(const std::vector<Vec3>& points, const std::vector<std::size_t>& subset,
                                      const Box& box);

}  // namespace cobeam
