#pragma once
// Bonds (cohesive beams) as a structure of arrays, sorted by (i, j) with i < j, plus the per-bond
// output buffers the kernel writes (one writer per bond, so no atomics) and the CSR incidence the
// gather reads. Parameters that depend on both radii are stored per bond.
#include <array>
#include <cstdint>
#include <vector>

#include "cobeam/core/vec.hpp"

namespace cobeam {

// Bonds::law: the index of a bond's law in physics/bond_laws.cpp's table, named here for the
// code that sets or tests it.
enum BondLaw : std::uint8_t { beam_law = 0, spring_law = 1 };

struct Bonds {
  std::vector<std::uint32_t> i, j;  // particle ids, i < j
  std::vector<double> rest_length;  // L0, m: centre distance at creation (stress-free)
  std::vector<double> cte;          // alpha_b, 1/K
  // The part of alpha_b that end i's half of the beam carries (the rest, alpha_b - cte_end_i, is
  // end j's): with the two ends at different dT, the free length is
  // L0 (1 + cte_end_i dT_i + (alpha_b - cte_end_i) dT_j) (physics/bond_geometry.hpp).
  std::vector<double> cte_end_i;          // 1/K
  std::vector<double> axial_stiffness;    // k_n = E A / L0, N/m
  std::vector<double> bending_stiffness;  // 2 E I / L0, N m (the "4EI/L, 2EI/L" moments are 2x and 1x it)
  std::vector<double> torsion_stiffness;  // S_n = G J / L0 = 2 G I / L0, N m
  std::vector<double> section_radius;     // a = r_mu (R_i + R_j)/2, m
  // Bond direction at creation, n0 = (x_j - x_i)/L0. Bonds are made with every orientation at the
  // identity, so n0 is the bond axis in both particles' body frames too; the reference tangent
  // follows from it (reference_tangent in physics/beam_bond.hpp; readers: physics/bond_geometry.hpp).
  std::vector<Vec3> axis;
  std::vector<std::uint8_t> broken;  // 1 = no longer acts
  // Which law the bond follows (physics/bond_law.hpp): the beam, or the DDZM interface spring
  // (model/interface_springs.hpp). Each law's force pass writes its own bonds' slots below.
  std::vector<std::uint8_t> law;  // BondLaw
  // Periodic cells only (model/periodic_cell.hpp; empty otherwise): the image of j that the bond
  // reaches, in cell lengths per axis (-1, 0 or 1), and the chord's shift it gives at the cell's
  // current size, image (.) L, m. A bond's chord is x_j - x_i + shift (bond_chord).
  std::vector<std::array<std::int8_t, 3>> image;
  std::vector<Vec3> shift;

  // Per-bond output buffers, written by the bond kernel each step.
  std::vector<Vec3> force_on_i;   // N; the force on j is its opposite
  std::vector<Vec3> moment_on_i;  // N m
  std::vector<Vec3> moment_on_j;  // N m
  std::vector<double> energy;     // J, filled only when the kernel is asked for energies
  // Filled only when the kernels are asked to observe the bonds (physics/bond_observation.hpp).
  std::vector<double> virial;        // N m, d . f_i
  std::vector<double> thermal_work;  // J, the bond's share of the last temperature step's work

  std::size_t size() const { return i.size(); }
  void reserve(std::size_t n) {
    i.reserve(n), j.reserve(n), rest_length.reserve(n), cte.reserve(n), cte_end_i.reserve(n),
        axial_stiffness.reserve(n);
    bending_stiffness.reserve(n), torsion_stiffness.reserve(n), section_radius.reserve(n), axis.reserve(n);
    broken.reserve(n), law.reserve(n);
  }
};

/// Particle -> incident bonds. Bonds are sorted by i, so the bonds whose i end is particle p are
/// the contiguous range i_begin[p] .. i_begin[p + 1]; the bonds whose j end it is are listed in
/// compressed sparse row form. A j-end bond of p has i < p, so it precedes every i-end bond of p:
/// "j ends, then i ends", each in increasing index, is the bond order. That fixes the summation
/// order of the gather (thread-count independent) and lets it run without a branch per entry.
struct Incidence {
  std::vector<std::uint32_t> i_begin;    // size n_particles + 1
  std::vector<std::uint32_t> j_offsets;  // size n_particles + 1
  std::vector<std::uint32_t> j_bond;     // bond index, sorted per particle

  /// Throws if the bonds are not sorted by i.
  static Incidence build(const Bonds& bonds, std::size_t n_particles);

  std::size_t degree(std::size_t p) const { return (i_begin[p + 1] - i_begin[p]) + (j_offsets[p + 1] - j_offsets[p]); }
  /// visit(bond, is_i_end) for the bonds of particle p, in bond order.
  template <class Visit>
  void for_each(std::size_t p, Visit&& visit) const {
    for (std::uint32_t e = j_offsets[p]; e < j_offsets[p + 1]; ++e) visit(j_bond[e], false);
    for (std::uint32_t k = i_begin[p]; k < i_begin[p + 1]; ++k) visit(k, true);
  }
};

}  // namespace cobeam
