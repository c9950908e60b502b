#include "cobeam/model/bonds.hpp"

#include "cobeam/core/error.hpp"

namespace cobeam {

Incidence Incidence::build(const Bonds& bonds, std::size_t n_particles) {
  Incidence inc;
  inc.i_begin.assign(n_particles + 1, 0);
  inc.j_offsets.assign(n_particles + 1, 0);
  for (std::size_t b = 0; b < bonds.size(); ++b) {
    COBEAM_VERIFY(bonds.i[b] < n_particles && bonds.j[b] < n_particles, "bond " << b << " out of range");
    COBEAM_VERIFY(b == 0 || bonds.i[b - 1] <= bonds.i[b], "bonds are not sorted by i at bond " << b);
    ++inc.i_begin[bonds.i[b] + 1];
    ++inc.j_offsets[bonds.j[b] + 1];
  }
  for (std::size_t p = 0; p < n_particles; ++p) {
    inc.i_begin[p + 1] += inc.i_begin[p];
    inc.j_offsets[p + 1] += inc.j_offsets[p];
  }
  inc.j_bond.resize(inc.j_offsets.back());
  std::vector<std::uint32_t> cursor(inc.j_offsets.begin(), inc.j_offsets.end() - 1);
  // Visiting bonds in index order leaves each particle's entries sorted by bond index.
  for (std::size_t b = 0; b < bonds.size(); ++b) inc.j_bond[cursor[bonds.j[b]]++] = static_cast<std::uint32_t>(b);
  return inc;
}

}  // namespace cobeam
