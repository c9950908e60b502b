// Incidence: every bond end is visited exactly once, from the right particle, as the right end,
// and each particle's bonds come in increasing bond index (the gather's summation order). Checked
// against a direct scan of the bond list on a small hand-made set with isolated particles, a
// particle that is only ever a j end and one that is only an i end. Bonds not sorted by i must be
// refused, since the i-end ranges would then be wrong.
#include <gtest/gtest.h>

#include <utility>
#include <vector>

#include "cobeam/core/error.hpp"
#include "cobeam/model/bonds.hpp"

namespace cobeam {
namespace {

Bonds bonds_of(const std::vector<std::pair<std::uint32_t, std::uint32_t>>& pairs) {
  Bonds b;
  for (const auto& [i, j] : pairs) {
    b.i.push_back(i);
    b.j.push_back(j);
  }
  return b;
}

TEST(Incidence, VisitsEveryBondEndOnceInBondOrder) {
  // Particle 0: i end only; 3: j end only; 5 and 6: no bonds; 2: both ends.
  const Bonds b = bonds_of({{0, 1}, {0, 3}, {0, 4}, {1, 2}, {1, 3}, {2, 3}, {2, 4}, {4, 7}});
  const std::size_t n = 8;
  const Incidence inc = Incidence::build(b, n);
  for (std::size_t p = 0; p < n; ++p) {
    std::vector<std::pair<std::uint32_t, bool>> expected, visited;
    for (std::uint32_t k = 0; k < b.size(); ++k) {
      if (b.i[k] == p) expected.emplace_back(k, true);
      if (b.j[k] == p) expected.emplace_back(k, false);
    }
    inc.for_each(p, [&](std::uint32_t k, bool is_i_end) { visited.emplace_back(k, is_i_end); });
    EXPECT_EQ(visited, expected) << "particle " << p;
    EXPECT_EQ(inc.degree(p), expected.size()) << "particle " << p;
  }
}

TEST(Incidence, RefusesBondsNotSortedByI) {
  const Bonds b = bonds_of({{1, 2}, {0, 3}});
  EXPECT_THROW(Incidence::build(b, 4), InternalError);
}

}  // namespace
}  // namespace cobeam
