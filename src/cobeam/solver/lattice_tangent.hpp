#pragma once
// The linearised stiffness of the bonded lattice (the bond tangents of solver/beam_tangent.hpp
// summed over the intact bonds), applied bond by bond instead of assembled. Per bond it keeps the
// chord direction at the linearisation state and five coefficients (64 B against the 576 B of
// the two off-diagonal blocks an assembled matrix stores, and no diagonal blocks), and it is
// already restricted to the free unknowns: rows and columns of the others act as the identity.
// Unknowns per particle: translation u, then rotation times the length scale l; loads F, M / l.
#include <cstdint>
#include <vector>

#include "cobeam/model/model.hpp"
#include "cobeam/solver/block_operator.hpp"

namespace cobeam {

/// Unknowns the solver moves, per particle: bit a (0..2) = translation along axis a, bit 3 + a =
/// rotation about axis a.
using FreeMask = std::vector<std::uint8_t>;
inline constexpr std::uint8_t kAllFree = 0x3f;
inline bool is_free(const FreeMask& mask, std::size_t particle, int dof) { return (mask[particle] >> dof) & 1u; }

/// Zeroes the entries of a 6-per-particle vector that are not free.
void zero_fixed(const FreeMask& free, Vector& v);

class LatticeTangent final : public BlockOperator {
 public:
  /// The tangent at the model's current positions. `model` and `free` must outlive it; the
  /// particles may move afterwards (the tangent stays that of this state).
  LatticeTangent(const Model& model, const FreeMask& free, double rotation_scale);

  std::size_t rows() const override { return free_.size(); }
  void multiply(const Vector& x, Vector& y) const override;
  /// y = K x with every unknown free (the load of a prescribed displacement field x).
  void multiply_unrestricted(const Vector& x, Vector& y) const;
  void residual(const Vector& x, const Vector& b, Vector& r) const override;
  void row_blocks(std::size_t r, RowBlocks& out) const override;
  Mat6 diagonal_block(std::size_t r) const override;
  std::size_t blocks() const override { return rows() + 2 * intact_; }
  std::size_t bytes() const override { return coefficients_.size() * sizeof(Coefficients); }

  /// y = A x (b null) or b - A x over the rows [lo, hi): the loop that the CPU-specific builds of
  /// multiply and residual share (lattice_tangent.cpp).
  template <bool restricted>
  void product_rows(std::ptrdiff_t lo, std::ptrdiff_t hi, const Vector& x, const Vector* b, Vector& y) const;

  /// Per bond, with s = 1 / l, k_b = 2EI/L0 and L the chord length (solver/beam_tangent.hpp):
  /// axial = k_n, shear = 6 k_b / L^2, coupling = 3 k_b s / L, carry = k_b s^2, torsion = S_n s^2.
  /// Single precision: the tangent only steers the Newton steps (it already leaves out the
  /// geometric stiffness, a relative 1e-4), and every step is judged by the true residual, so its
  /// 6e-8 rounding changes the answer by round-off while halving the operator's memory traffic.
  struct Coefficients {
    float n[3];
    float axial, shear, coupling, carry, torsion;
  };

 private:
  template <bool restricted>
  Vec6 row_product(std::size_t r, const Vector& x) const;

  template <class Visit>
  void for_each_intact(std::size_t r, Visit&& visit) const;
  template <bool restricted>
  void add_bond_row(std::uint32_t bond, double sign, const Vector& x, const Vec3& ur, const Vec3& tr, Vec3& f,
                    Vec3& m) const;

  const Bonds& bonds_;
  const Incidence& incidence_;
  const FreeMask& free_;
  std::vector<Coefficients> coefficients_;  // per bond (zero for a broken one, which is skipped)
  std::size_t intact_ = 0;
};

}  // namespace cobeam
