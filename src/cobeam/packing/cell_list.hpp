#pragma once
// Uniform-grid cell list over points in a box, for neighbour queries at set-up (bonding, packing
// checks). Not used in the time loop: bonds are explicit there.
#include <cstdint>
#include <vector>

#include "cobeam/core/vec.hpp"
#include "cobeam/model/box.hpp"

namespace cobeam {

/// Cells per axis of a grid over a box with these edge lengths: cells at least `min_width` wide,
/// at most 1024 per axis, and at most about max(16 points, 4096) in all, so that a sparse set of
/// points (a large box, tiny spheres) gets wider cells rather than a grid far larger than itself.
/// `min_per_axis` (periodic grids: 3) is kept where the box has room for it.
Eigen::Vector3i grid_dims(const Vec3& length, double min_width, std::size_t points, int min_per_axis = 1);

class CellList {
 public:
  /// `reach` is the largest query distance that for_each_near must cover.
  CellList(const std::vector<Vec3>& points, const Box& box, double reach);

  /// Calls f(index) for every point in the 27 cells around x (a superset of those within reach).
  template <typename F>
  void for_each_near(const Vec3& x, F&& f) const {
    const Eigen::Vector3i c = cell_of(x);
    for (int dx = -1; dx <= 1; ++dx)
      for (int dy = -1; dy <= 1; ++dy)
        for (int dz = -1; dz <= 1; ++dz) {
          const Eigen::Vector3i q = c + Eigen::Vector3i(dx, dy, dz);
          if ((q.array() < 0).any() || (q.array() >= dims_.array()).any()) continue;
          const std::size_t id = linear(q);
          for (std::uint32_t e = start_[id]; e < start_[id + 1]; ++e) f(static_cast<std::size_t>(index_[e]));
        }
  }

 private:
  Eigen::Vector3i cell_of(const Vec3& x) const;
  std::size_t linear(const Eigen::Vector3i& q) const {
    return (static_cast<std::size_t>(q.z()) * static_cast<std::size_t>(dims_.y()) + static_cast<std::size_t>(q.y())) *
               static_cast<std::size_t>(dims_.x()) +
           static_cast<std::size_t>(q.x());
  }
  Vec3 lo_;
  double cell_size_;
  Eigen::Vector3i dims_;
  std::vector<std::uint32_t> start_, index_;
};

}  // namespace cobeam
