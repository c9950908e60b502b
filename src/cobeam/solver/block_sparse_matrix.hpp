#pragma once
// Sparse matrices of 6x6 blocks (block compressed rows): one block row per particle or coarse node,
// whose six unknowns are a translation and a (scaled) rotation. Products and transposes are
// deterministic for any thread count: every output row is computed by one thread, in an order
// fixed by the data.
#include <cstdint>
#include <vector>

#include "cobeam/solver/large_page_allocator.hpp"
#include "cobeam/solver/vector_ops.hpp"

namespace cobeam {

using Mat6f = Eigen::Matrix<float, 6, 6>;

template <class Block>
struct BlockSparse {
  std::size_t rows = 0, cols = 0;      // in blocks
  std::vector<std::size_t> row_start;  // rows + 1
  std::vector<std::uint32_t> column;   // within a row in an order fixed by the data (not always sorted)
  std::vector<Block, LargePageAllocator<Block>> block;

  std::size_t blocks() const { return block.size(); }
  std::size_t bytes() const {
    return row_start.size() * sizeof(std::size_t) + column.size() * sizeof(std::uint32_t) +
           block.size() * sizeof(Block);
  }
};
using BlockSparseMatrix = BlockSparse<Mat6>;
/// Single-precision blocks (half the memory and traffic), products still summed in double: the
/// multigrid's prolongators.
using SinglePrecisionBlocks = BlockSparse<Mat6f>;

/// The pattern of A^T over A's own blocks (12 bytes an entry): how the Galerkin product walks P^T
/// without a second copy of P.
struct TransposedPattern {
  std::size_t rows = 0, cols = 0;      // of A^T
  std::vector<std::size_t> row_start;  // rows + 1
  std::vector<std::uint32_t> column;   // sorted within each row
  std::vector<std::size_t> source;     // index of the entry's block in A (used transposed)

  std::size_t bytes() const {
    return row_start.size() * sizeof(std::size_t) + column.size() * sizeof(std::uint32_t) +
           source.size() * sizeof(std::size_t);
  }
};

/// y = A x (x has 6 cols entries, y gets 6 rows entries).
void multiply(const BlockSparseMatrix& a, const Vector& x, Vector& y);
void multiply(const SinglePrecisionBlocks& a, const Vector& x, Vector& y);
/// r = b - A x
void residual(const BlockSparseMatrix& a, const Vector& x, const Vector& b, Vector& r);
TransposedPattern transpose_pattern(const SinglePrecisionBlocks& a);
/// y = A^T x streaming A's rows in order: a fixed number of row slices (set by the row count
/// alone), each summed into its own partial vector, the partials then added in slice order, so
/// the bits do not depend on the thread count. `partials` is scratch kept between calls.
void multiply_transposed(const SinglePrecisionBlocks& a, const Vector& x, Vector& y, std::vector<Vector>& partials);
/// z_i = D_i x_i per block row.
void multiply_blocks(const std::vector<Mat6>& d, const Vector& x, Vector& z);

}  // namespace cobeam
