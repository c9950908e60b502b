#pragma once
// The linearised stiffness of the bonded lattice (the bond tangents of solver/beam_tangent.hpp
// summed over the intact bonds), applied bond by bond instead of assembled. Each particle keeps
// one entry per intact bond: the other end, the chord direction pointing to it at the
// linearisation state, and five coefficients (36 B; an assembled matrix holds a 288 B block per
// bond end and a diagonal block per particle). It is already restricted to the free unknowns:
// rows and columns of the others act as the identity.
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
  /// The tangent at the model's current positions. `free` must outlive it; the particles may move
  /// afterwards (the tangent stays that of this state).
  LatticeTangent(const Model& model, const FreeMask& free, double rotation_scale);

  std::size_t rows() const override { return free_.size(); }
  void multiply(const Vector& x, Vector& y) const override;
  /// y = K x with every unknown free (the load of a prescribed displacement field x).
  void multiply_unrestricted(const Vector& x, Vector& y) const;
  void residual(const Vector& x, const Vector& b, Vector& r) const override;
  void row_blocks(std::size_t r, RowBlocks& out) const override;
  Mat6 diagonal_block(std::size_t r) const override;
  std::size_t blocks() const override { return rows() + other_.size(); }
  std::size_t bytes() const override;  // the entries, and the scratch copy of an input once made

  /// Over the rows [lo, hi): y = K input (b null) or b - K input, where `input` has the fixed
  /// unknowns zeroed; with `identity_rows` given, the fixed unknowns' rows are the identity on
  /// it. The loop that the CPU-specific builds of multiply and residual share.
  void product_rows(std::ptrdiff_t lo, std::ptrdiff_t hi, const Vector& input, const Vector* identity_rows,
                    const Vector* b, Vector& y) const;

 private:
  /// Per entry, with s = 1 / l, k_b = 2EI/L0 and L the chord length: axial = k_n, shear =
  /// 6 k_b / L^2, coupling = 3 k_b s / L, carry = k_b s^2, torsion = S_n s^2 (single precision: the
  /// tangent only steers the Newton steps, which already leave out the geometric stiffness, a
  /// relative 1e-4, and every step is judged by the true residual).
  struct Entry {
    Vec3 n;
    double axial, shear, coupling, carry, torsion;
  };
  Entry entry(std::size_t e) const;
  const Vector& masked(const Vector& x) const;

  const FreeMask& free_;
  bool all_free_ = true;
  std::vector<std::uint32_t> start_;  // rows + 1: a particle's entries, its j-end bonds then its i-end ones
  std::vector<std::uint32_t> other_;
  std::vector<float> nx_, ny_, nz_, axial_, shear_, coupling_, carry_, torsion_;
  mutable Vector masked_;  // the input with the fixed unknowns zeroed (scratch of multiply and residual)
};

}  // namespace cobeam
