#include "cobeam/packing/cell_list.hpp"

#include <algorithm>
#include <cmath>

#include "cobeam/core/error.hpp"

namespace cobeam {

Eigen::Vector3i grid_dims(const Vec3& length, double min_width, std::size_t points, int min_per_axis) {
  COBEAM_VERIFY(min_width > 0 && std::isfinite(min_width), "cell width " << min_width);
  Eigen::Vector3d cells;
  for (int a = 0; a < 3; ++a) cells[a] = std::clamp(std::floor(length[a] / min_width), 1.0, 1024.0);
  const double cap = std::max(16.0 * static_cast<double>(points), 4096.0);
  const double total = cells.prod();
  if (total > cap) {
    const double shrink = std::cbrt(total / cap);
    for (int a = 0; a < 3; ++a)
      cells[a] = std::max(std::min(cells[a], static_cast<double>(min_per_axis)), std::floor(cells[a] / shrink));
  }
  return cells.cast<int>();
}

CellList::CellList(const std::vector<Vec3>& points, const Box& box, double reach) : lo_(box.lo), cell_size_(reach) {
  COBEAM_VERIFY(reach > 0, "reach " << reach);
  const Vec3 size = box.size();
  // Cells are at least `reach` wide (grid_dims); one width for all axes, the widest of theirs. The
  // last cell of an axis absorbs the remainder, which keeps every point within reach of x in the
  // 27 cells around x's cell.
  const Eigen::Vector3i cells = grid_dims(size, reach, points.size());
  cell_size_ = reach;
  for (int a = 0; a < 3; ++a) cell_size_ = std::max(cell_size_, size[a] / cells[a]);
  for (int a = 0; a < 3; ++a) dims_[a] = std::max(1, static_cast<int>(std::floor(size[a] / cell_size_)));
  const std::size_t n_cells = static_cast<std::size_t>(dims_.prod());
  start_.assign(n_cells + 1, 0);
  std::vector<std::size_t> cell(points.size());
  for (std::size_t k = 0; k < points.size(); ++k) {
    cell[k] = linear(cell_of(points[k]));
    ++start_[cell[k] + 1];
  }
  for (std::size_t c = 0; c < n_cells; ++c) start_[c + 1] += start_[c];
  index_.resize(points.size());
  std::vector<std::uint32_t> cursor(start_.begin(), start_.end() - 1);
  for (std::size_t k = 0; k < points.size(); ++k) index_[cursor[cell[k]]++] = static_cast<std::uint32_t>(k);
}

Eigen::Vector3i CellList::cell_of(const Vec3& x) const {
  Eigen::Vector3i c;
  for (int a = 0; a < 3; ++a) {
    c[a] = std::clamp(static_cast<int>(std::floor((x[a] - lo_[a]) / cell_size_)), 0, dims_[a] - 1);
  }
  return c;
}

}  // namespace cobeam
