#include "cobeam/damage/phase_connectivity.hpp"

#include <map>
#include <numeric>
#include <vector>

namespace cobeam {
namespace {

std::uint32_t find_root(std::vector<std::uint32_t>& parent, std::uint32_t x) {
  while (parent[x] != x) {
    parent[x] = parent[parent[x]];  // path halving
    x = parent[x];
  }
  return x;
}

}  // namespace

bool phases_separated(const Model& m) {
  const Particles& p = m.particles;
  const Bonds& b = m.bonds;
  std::vector<std::uint32_t> parent(p.size());
  std::iota(parent.begin(), parent.end(), 0u);
  for (std::size_t k = 0; k < b.size(); ++k) {
    if (b.broken[k]) continue;
    const std::uint32_t ri = find_root(parent, b.i[k]), rj = find_root(parent, b.j[k]);
    if (ri != rj) parent[std::max(ri, rj)] = std::min(ri, rj);
  }
  // Per phase: particles per component; the main body is the component with the most.
  std::map<std::uint8_t, std::map<std::uint32_t, std::size_t>> counts;
  for (std::uint32_t q = 0; q < p.size(); ++q)
    if (p.alive[q]) ++counts[p.phase[q]][find_root(parent, q)];
  auto main_body = [](const std::map<std::uint32_t, std::size_t>& c) {
    std::uint32_t best = 0;
    std::size_t most = 0;
    for (const auto& [root, n] : c)
      if (n > most) best = root, most = n;
    return best;
  };
  if (!counts.contains(0)) return false;
  const std::uint32_t matrix = main_body(counts[0]);
  bool any_inclusion = false;
  for (const auto& [phase, c] : counts) {
    if (phase == 0) continue;
    any_inclusion = true;
    if (main_body(c) == matrix) return false;
  }
  return any_inclusion;
}

}  // namespace cobeam
