#include "cobeam/packing/locality_order.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>

namespace cobeam {
namespace {

// Spreads the low 21 bits of v so that bit k lands at bit 3k.
std::uint64_t spread_bits(std::uint64_t v) {
  v &= 0x1fffff;
  v = (v | v << 32) & 0x1f00000000ffffULL;
  v = (v | v << 16) & 0x1f0000ff0000ffULL;
  v = (v | v << 8) & 0x100f00f00f00f00fULL;
  v = (v | v << 4) & 0x10c30c30c30c30c3ULL;
  v = (v | v << 2) & 0x1249249249249249ULL;
  return v;
}

}  // namespace

std::uint64_t morton_key(const Vec3& x, const Box& box) {
  const double cells = static_cast<double>((1u << 21) - 1);
  std::uint64_t key = 0;
  for (int a = 0; a < 3; ++a) {
    const double extent = box.hi[a] - box.lo[a];
    const double t = extent > 0 ? std::clamp((x[a] - box.lo[a]) / extent, 0.0, 1.0) : 0.0;
    key |= spread_bits(static_cast<std::uint64_t>(t * cells)) << a;
  }
  return key;
}

std::vector<std::size_t> morton_order(const std::vector<Vec3>& points, const std::vector<std::size_t>& subset,
                                      const Box& box) {
  std::vector<std::pair<std::uint64_t, std::size_t>> keyed;
  keyed.reserve(subset.size());
  for (std::size_t k : subset) keyed.emplace_back(morton_key(points[k], box), k);
  std::sort(keyed.begin(), keyed.end());
  std::vector<std::size_t> out;
  out.reserve(keyed.size());
  for (const auto& [key, k] : keyed) out.push_back(k);
  return out;
}

}  // namespace cobeam
