#pragma once
// A box that repeats along some of its axes (packing.periodic). A bond that crosses such a face
// joins i to the image of j one cell length away: its chord is x_j - x_i + shift, with
// shift = image (.) L, the bond's image in cell lengths times the cell's current edge lengths. The
// cell keeps its shape (a box: no shear) and may stretch along its periodic axes; the static
// solver finds the stretch under zero mean stress there (solver/periodic_cell_solver.hpp).
#include <array>
#include <cstddef>
#include <cstdint>

#include "cobeam/core/vec.hpp"
#include "cobeam/model/bonds.hpp"
#include "cobeam/model/box.hpp"
#include "cobeam/model/particles.hpp"

namespace cobeam {

using PeriodicAxes = std::array<bool, 3>;

inline bool any_periodic(const PeriodicAxes& axes) { return axes[0] || axes[1] || axes[2]; }

struct PeriodicCell {
  PeriodicAxes periodic{};        // axes along which the box repeats
  Vec3 strain = Vec3::Zero();     // normal strain of the cell: its edge a is L0_a (1 + strain_a)
  bool any() const { return any_periodic(periodic); }
};

/// The cell's edge lengths now (the box's, stretched by the cell strain).
inline Vec3 cell_length(const Box& box, const PeriodicCell& cell) {
  return box.size().cwiseProduct(Vec3::Ones() + cell.strain);
}

/// Bond k's chord, from i to (the image of) j: what every reader of a bond's geometry takes.
inline Vec3 bond_chord(const Particles& p, const Bonds& b, std::size_t k) {
  const Vec3 chord = p.position[b.j[k]] - p.position[b.i[k]];
  return b.shift.empty() ? chord : Vec3(chord + b.shift[k]);
}

/// Bonds::shift from the images and the cell's edge lengths `length`.
inline void update_bond_shifts(Bonds& b, const Vec3& length) {
  if (b.image.empty()) return;
  b.shift.resize(b.size());
  for (std::size_t k = 0; k < b.size(); ++k)
    b.shift[k] = Vec3(b.image[k][0], b.image[k][1], b.image[k][2]).cwiseProduct(length);
}

inline bool crosses_cell(const Bonds& b, std::size_t k) {
  return !b.image.empty() && (b.image[k][0] | b.image[k][1] | b.image[k][2]) != 0;
}

}  // namespace cobeam
