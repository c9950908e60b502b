#include "cobeam/solver/lattice_stiffness.hpp"

#include <algorithm>
#include <tuple>

#include "cobeam/solver/beam_tangent.hpp"

namespace cobeam {

BlockSparseMatrix assemble_lattice_stiffness(const Model& m, double rotation_scale) {
  const Particles& p = m.particles;
  const Bonds& b = m.bonds;
  const Incidence& inc = m.incidence;
  const std::size_t n = p.size();
  BlockSparseMatrix a;
  a.rows = a.cols = n;
  a.row_start.assign(n + 1, 0);
  for (std::size_t k = 0; k < n; ++k) {
    std::size_t intact = 0;
    inc.for_each(k, [&](std::uint32_t bond, bool) { intact += b.broken[bond] ? 0 : 1; });
    a.row_start[k + 1] = a.row_start[k] + 1 + intact;  // the diagonal and one block per intact bond
  }
  a.column.resize(a.row_start.back());
  a.block.resize(a.row_start.back());
  const auto rows = static_cast<std::ptrdiff_t>(n);
  // Each row is built by one thread from its own bonds; a bond's tangent is evaluated once per end.
#pragma omp parallel if (rows >= parallel_min_items())
  {
    std::vector<std::tuple<std::uint32_t, std::uint32_t, std::uint8_t>> entries;  // column, bond, i end
#pragma omp for schedule(static)
    for (std::ptrdiff_t r = 0; r < rows; ++r) {
      entries.clear();
      entries.emplace_back(static_cast<std::uint32_t>(r), 0u, std::uint8_t{2});
      inc.for_each(static_cast<std::size_t>(r), [&](std::uint32_t k, bool is_i_end) {
        if (!b.broken[k]) entries.emplace_back(is_i_end ? b.j[k] : b.i[k], k, std::uint8_t{is_i_end});
      });
      std::sort(entries.begin(), entries.end());
      std::size_t slot = a.row_start[r], diagonal = 0;
      for (const auto& entry : entries) {
        a.column[slot] = std::get<0>(entry);
        a.block[slot].setZero();
        if (std::get<2>(entry) == 2) diagonal = slot;
        ++slot;
      }
      slot = a.row_start[r];
      for (const auto& [column, k, i_end] : entries) {
        if (i_end != 2) {
          const Vec3 d = bond_chord(p, b, k);
          const double length = d.norm();
          const BeamStiffness stiffness{b.axial_stiffness[k], b.bending_stiffness[k], b.torsion_stiffness[k]};
          const BeamTangent t = beam_tangent(d / length, length, stiffness, rotation_scale);
          a.block[diagonal] += i_end ? t.ii : t.jj;
          a.block[slot] = i_end ? t.ij : Mat6(t.ij.transpose());
        }
        ++slot;
      }
    }
  }
  return a;
}

void restrict_to_free(BlockSparseMatrix& a, const FreeMask& free) {
  const auto rows = static_cast<std::ptrdiff_t>(a.rows);
#pragma omp parallel for schedule(static) if (rows >= parallel_min_items())
  for (std::ptrdiff_t r = 0; r < rows; ++r) {
    const std::uint8_t row_free = free[static_cast<std::size_t>(r)];
    for (std::size_t e = a.row_start[r]; e < a.row_start[r + 1]; ++e) {
      const std::uint8_t col_free = free[a.column[e]];
      if (row_free == 0x3f && col_free == 0x3f) continue;
      Mat6& blk = a.block[e];
      for (int i = 0; i < 6; ++i)
        for (int j = 0; j < 6; ++j)
          if (!((row_free >> i) & 1u) || !((col_free >> j) & 1u)) blk(i, j) = 0;
      if (a.column[e] == static_cast<std::uint32_t>(r))
        for (int i = 0; i < 6; ++i)
          if (!((row_free >> i) & 1u)) blk(i, i) = 1;
    }
  }
}

void zero_fixed(const FreeMask& free, Vector& v) {
  const auto n = static_cast<std::ptrdiff_t>(free.size());
#pragma omp parallel for schedule(static) if (n >= parallel_min_items())
  for (std::ptrdiff_t k = 0; k < n; ++k) {
    const std::uint8_t f = free[static_cast<std::size_t>(k)];
    if (f == 0x3f) continue;
    for (int d = 0; d < 6; ++d)
      if (!((f >> d) & 1u)) v[6 * k + d] = 0;
  }
}

}  // namespace cobeam
