#pragma once
// The close pairs of a packing: every i < j whose gap is at most a tolerance, to j itself or, on
// a periodic axis (Packing::periodic), to its image one cell length away. The search sees those
// images as ghosts: copies of the centres that lie within reach of the box across a periodic face.
#include <array>
#include <cstdint>
#include <vector>

#include "cobeam/packing/cell_list.hpp"
#include "cobeam/packing/packing.hpp"

namespace cobeam {

using ImageOffset = std::array<std::int8_t, 3>;  // in cell lengths per axis: -1, 0 or 1

struct SearchPoints {
  Box box;  // the packing's, widened by the reach on a periodic cell
  std::vector<Vec3> x;
  std::vector<std::uint32_t> index;  // the packing's particle each point stands for
  std::vector<ImageOffset> image;
};

/// The centres, and on periodic axes their ghosts within `reach` of the box. UserError when a
/// periodic edge is not longer than twice the reach (a pair would meet more than once).
SearchPoints search_points(const Packing& packing, double reach);

/// Calls f(i, j, gap, chord, image) for every pair i < j with gap <= max_gap, chord = c_j + shift
/// - c_i; for each i in increasing order, its partners in the cell list's order.
template <typename F>
void for_each_close_pair(const Packing& p, double max_gap, F&& f) {
  const double reach = 2.0 * p.max_radius() + max_gap;
  const SearchPoints points = search_points(p, reach);
  const CellList cells(points.x, points.box, reach);
  for (std::size_t i = 0; i < p.size(); ++i)
    cells.for_each_near(p.centre[i], [&](std::size_t e) {
      const std::uint32_t j = points.index[e];
      if (j <= i) return;
      const Vec3 chord = points.x[e] - p.centre[i];
      const double distance = chord.norm();
      if (distance == 0) throw_coincident_centres(p, i, j);
      const double gap = distance - p.radius[i] - p.radius[j];
      if (gap <= max_gap) f(i, static_cast<std::size_t>(j), gap, chord, points.image[e]);
    });
}

}  // namespace cobeam
