#pragma once
// A symmetric operator on vectors of six unknowns per node, seen row by row: what the static
// solver's conjugate gradients and each multigrid level need from a stiffness, whether it is
// applied bond by bond from the lattice (solver/lattice_tangent) or stored as blocks (a coarse
// level). Every implementation computes each output row in one thread, in an order fixed by the
// data, so no result depends on the thread count.
#include <cstdint>
#include <functional>
#include <utility>
#include <vector>

#include "cobeam/solver/block_sparse_matrix.hpp"

namespace cobeam {

/// One row's blocks: (column, block) in the operator's own order for that row.
using RowBlocks = std::vector<std::pair<std::uint32_t, Mat6>>;

class BlockOperator {
 public:
  virtual ~BlockOperator() = default;
  virtual std::size_t rows() const = 0;
  /// y = A x
  virtual void multiply(const Vector& x, Vector& y) const = 0;
  /// r = b - A x
  virtual void residual(const Vector& x, const Vector& b, Vector& r) const = 0;
  /// Fills `out` with row r's nonzero blocks (cleared first).
  virtual void row_blocks(std::size_t r, RowBlocks& out) const = 0;
  virtual Mat6 diagonal_block(std::size_t r) const = 0;
  virtual std::size_t blocks() const = 0;  // nonzero blocks (as if assembled)
  virtual std::size_t bytes() const = 0;   // held by the operator
};

/// A stored block matrix as an operator (the coarse levels).
class StoredBlocks final : public BlockOperator {
 public:
  explicit StoredBlocks(BlockSparseMatrix a) : a_(std::move(a)) {}
  std::size_t rows() const override { return a_.rows; }
  void multiply(const Vector& x, Vector& y) const override { cobeam::multiply(a_, x, y); }
  void residual(const Vector& x, const Vector& b, Vector& r) const override { cobeam::residual(a_, x, b, r); }
  void row_blocks(std::size_t r, RowBlocks& out) const override {
    out.clear();
    for (std::size_t e = a_.row_start[r]; e < a_.row_start[r + 1]; ++e) out.emplace_back(a_.column[e], a_.block[e]);
  }
  Mat6 diagonal_block(std::size_t r) const override {
    for (std::size_t e = a_.row_start[r]; e < a_.row_start[r + 1]; ++e)
      if (a_.column[e] == r) return a_.block[e];
    return Mat6::Zero();
  }
  std::size_t blocks() const override { return a_.blocks(); }
  std::size_t bytes() const override { return a_.bytes(); }

 private:
  BlockSparseMatrix a_;
};

/// The inverses of the diagonal blocks (block Jacobi); the pseudo-inverse of a singular block
/// (eigenvalues below 1e-12 of the largest diagonal entry of all blocks count as zero).
std::vector<Mat6> inverse_diagonal_blocks(const BlockOperator& a);

/// Changes row r of a product (its columns, its blocks) before it is stored.
using RowFinish =
    std::function<void(std::size_t r, const std::vector<std::uint32_t>& columns, std::vector<Mat6>& blocks)>;

/// C = A B (columns of a row in the order they are first met), each row passed through `finish`
/// in double precision and then stored rounded to single precision.
SinglePrecisionBlocks multiply_rounded(const BlockOperator& a, const BlockSparseMatrix& b, const RowFinish& finish);

/// The Galerkin product P^T A P, with A P formed a few coarse rows at a time and never whole.
BlockSparseMatrix galerkin_product(const SinglePrecisionBlocks& p, const TransposedPattern& p_transposed,
                                   const BlockOperator& a);

}  // namespace cobeam
