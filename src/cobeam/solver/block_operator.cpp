#include "cobeam/solver/block_operator.hpp"

#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>

#include "cobeam/core/error.hpp"
#include "cobeam/physics/beam_bond.hpp"
#include "cobeam/solver/cpu_versions.hpp"

namespace cobeam {

std::vector<Mat6> inverse_diagonal_blocks(const BlockOperator& a) {
  const auto n = static_cast<std::ptrdiff_t>(a.rows());
  std::vector<Mat6> inv(a.rows());
#pragma omp parallel for schedule(static) if (n >= parallel_min_items())
  for (std::ptrdiff_t r = 0; r < n; ++r)
    inv[static_cast<std::size_t>(r)] = a.diagonal_block(static_cast<std::size_t>(r));
  double largest = 0;
  for (const Mat6& d : inv) largest = std::max(largest, d.diagonal().maxCoeff());
  const double zero = 1e-12 * largest;
#pragma omp parallel for schedule(static) if (n >= parallel_min_items())
  for (std::ptrdiff_t r = 0; r < n; ++r) {
    Mat6& d = inv[static_cast<std::size_t>(r)];
    const Eigen::LLT<Mat6> llt(d);
    if (llt.info() == Eigen::Success && llt.matrixLLT().diagonal().minCoeff() > std::sqrt(zero)) {
      d = llt.solve(Mat6::Identity());
      continue;
    }
    // A singular block (an empty row, or a coarse node whose aggregate holds only a floating
    // cluster): the pseudo-inverse, so that the smoother leaves its null directions alone.
    const Eigen::SelfAdjointEigenSolver<Mat6> eig(0.5 * (d + d.transpose()));
    Vec6 inverse_values = Vec6::Zero();
    for (int k = 0; k < 6; ++k)
      if (eig.eigenvalues()[k] > zero) inverse_values[k] = 1.0 / eig.eigenvalues()[k];
    d = eig.eigenvectors() * inverse_values.asDiagonal() * eig.eigenvectors().transpose();
  }
  return inv;
}

namespace {

constexpr std::uint32_t kUnseen = ~0u;

// Accumulates the blocks of one sparse row over columns < `cols`, in the order the columns are
// first met (a marker per column instead of a hash map; one per thread).
class RowAccumulator {
 public:
  explicit RowAccumulator(std::size_t cols) : slot_(cols, kUnseen) {}
  COBEAM_INLINE void add(std::uint32_t column, const Mat6& block) {
    if (slot_[column] == kUnseen) {
      slot_[column] = static_cast<std::uint32_t>(columns_.size());
      columns_.push_back(column);
      blocks_.push_back(block);
    } else {
      blocks_[slot_[column]] += block;
    }
  }
  /// Records the column alone (a pattern: blocks() stays empty until clear()).
  void mark(std::uint32_t column) {
    if (slot_[column] != kUnseen) return;
    slot_[column] = static_cast<std::uint32_t>(columns_.size());
    columns_.push_back(column);
  }
  const std::vector<std::uint32_t>& columns() const { return columns_; }
  const std::vector<Mat6>& blocks() const { return blocks_; }
  std::vector<Mat6>& blocks() { return blocks_; }
  void clear() {
    for (std::uint32_t c : columns_) slot_[c] = kUnseen;
    columns_.clear();
    blocks_.clear();
  }

 private:
  std::vector<std::uint32_t> slot_;
  std::vector<std::uint32_t> columns_;
  std::vector<Mat6> blocks_;
};

// Row r of A B into `acc`, from A's row blocks (`buffer` is scratch).
template <class Block>
COBEAM_INLINE void product_row_for(const BlockOperator& a, const BlockSparse<Block>& b, std::size_t r,
                                   RowBlocks& buffer, RowAccumulator& acc) {
  a.row_blocks(r, buffer);
  for (const auto& [k, left] : buffer)
    for (std::size_t f = b.row_start[k]; f < b.row_start[k + 1]; ++f)
      acc.add(b.column[f], left * b.block[f].template cast<double>());
}

// acc += left * block[f] for f in [lo, hi), into the columns column[f].
COBEAM_INLINE void add_products_for(const Mat6& left, const std::vector<std::uint32_t>& column,
                                    const std::vector<Mat6>& block, std::size_t lo, std::size_t hi,
                                    RowAccumulator& acc) {
  for (std::size_t f = lo; f < hi; ++f) acc.add(column[f], left * block[f]);
}

COBEAM_CPU_VERSIONS(product_row,
                    (const BlockOperator& a, const BlockSparseMatrix& b, std::size_t r, RowBlocks& buffer,
                     RowAccumulator& acc),
                    product_row_for(a, b, r, buffer, acc))
COBEAM_CPU_VERSIONS(product_row,
                    (const BlockOperator& a, const SinglePrecisionBlocks& b, std::size_t r, RowBlocks& buffer,
                     RowAccumulator& acc),
                    product_row_for(a, b, r, buffer, acc))
COBEAM_CPU_VERSIONS(add_products,
                    (const Mat6& left, const std::vector<std::uint32_t>& column, const std::vector<Mat6>& block,
                     std::size_t lo, std::size_t hi, RowAccumulator& acc),
                    add_products_for(left, column, block, lo, hi, acc))

// Stores rows given one at a time (any order) as a BlockSparseMatrix.
struct RowsByRow {
  std::vector<std::vector<std::uint32_t>> columns;
  std::vector<std::vector<Mat6>> blocks;
  explicit RowsByRow(std::size_t rows) : columns(rows), blocks(rows) {}
  void take(std::size_t r, const RowAccumulator& acc) {
    columns[r] = acc.columns();
    blocks[r] = acc.blocks();
  }
  BlockSparseMatrix matrix(std::size_t cols) {
    BlockSparseMatrix c;
    c.rows = columns.size();
    c.cols = cols;
    c.row_start.assign(c.rows + 1, 0);
    for (std::size_t r = 0; r < c.rows; ++r) c.row_start[r + 1] = c.row_start[r] + columns[r].size();
    c.column.resize(c.row_start.back());
    c.block.resize(c.row_start.back());
    for (std::size_t r = 0; r < c.rows; ++r) {
      std::copy(columns[r].begin(), columns[r].end(), c.column.begin() + static_cast<std::ptrdiff_t>(c.row_start[r]));
      std::copy(blocks[r].begin(), blocks[r].end(), c.block.begin() + static_cast<std::ptrdiff_t>(c.row_start[r]));
      std::vector<std::uint32_t>().swap(columns[r]);
      std::vector<Mat6>().swap(blocks[r]);
    }
    return c;
  }
};

}  // namespace

// Two passes over the rows, so that the product is held once: the first counts each row's
// columns from the two patterns alone, the second forms the blocks into place.
SinglePrecisionBlocks multiply_rounded(const BlockOperator& a, const BlockSparseMatrix& b, const RowFinish& finish) {
  COBEAM_VERIFY(a.rows() == b.rows, a.rows() << " vs " << b.rows);
  SinglePrecisionBlocks c;
  c.rows = a.rows();
  c.cols = b.cols;
  c.row_start.assign(c.rows + 1, 0);
  const auto n = static_cast<std::ptrdiff_t>(c.rows);
  for (int pass = 0; pass < 2; ++pass) {
#pragma omp parallel if (n >= parallel_min_items())
    {
      RowBlocks buffer;
      RowAccumulator acc(b.cols);
#pragma omp for schedule(static)
      for (std::ptrdiff_t r = 0; r < n; ++r) {
        const auto rr = static_cast<std::size_t>(r);
        if (pass == 0) {
          a.row_blocks(rr, buffer);
          for (const auto& entry : buffer)
            for (std::size_t f = b.row_start[entry.first]; f < b.row_start[entry.first + 1]; ++f) acc.mark(b.column[f]);
          c.row_start[rr + 1] = acc.columns().size();
        } else {
          product_row(a, b, rr, buffer, acc);
          finish(rr, acc.columns(), acc.blocks());
          std::copy(acc.columns().begin(), acc.columns().end(),
                    c.column.begin() + static_cast<std::ptrdiff_t>(c.row_start[rr]));
          for (std::size_t e = 0; e < acc.blocks().size(); ++e)
            c.block[c.row_start[rr] + e] = acc.blocks()[e].cast<float>();
        }
        acc.clear();
      }
    }
    if (pass == 0) {
      for (std::size_t r = 0; r < c.rows; ++r) c.row_start[r + 1] += c.row_start[r];
      c.column.resize(c.row_start.back());
      c.block.resize(c.row_start.back());
    }
  }
  return c;
}

// Coarse row I of P^T A P is the sum over the fine rows r in column I of P (ascending) of
// P(r, I)^T (A P)(r, :). The coarse rows are taken in groups of consecutive ones (aggregates
// numbered in node order, so spatially close); a group forms the rows of A P its columns need
// once, then its own rows. Each coarse row is summed in the same order whatever the grouping or
// the thread, and A P is never held whole (it has about twice the blocks of P).
BlockSparseMatrix galerkin_product(const SinglePrecisionBlocks& p, const TransposedPattern& pt,
                                   const BlockOperator& a) {
  COBEAM_VERIFY(a.rows() == p.rows && pt.rows == p.cols, "shapes " << a.rows() << ", " << p.rows << ", " << pt.rows);
  constexpr std::size_t group = 64;
  const std::size_t coarse = p.cols;
  RowsByRow out(coarse);
  const auto groups = static_cast<std::ptrdiff_t>((coarse + group - 1) / group);
#pragma omp parallel if (static_cast <std::ptrdiff_t>(p.rows) >= parallel_min_items())
  {
    RowBlocks buffer;
    RowAccumulator acc(coarse), row(coarse);
    std::vector<std::uint32_t> local(p.rows, kUnseen);  // fine row -> its slot in the group's A P rows
    std::vector<std::uint32_t> needed;
    std::vector<std::size_t> start;
    std::vector<std::uint32_t> column;
    std::vector<Mat6> block;
#pragma omp for schedule(dynamic, 1)
    for (std::ptrdiff_t g = 0; g < groups; ++g) {
      const std::size_t lo = static_cast<std::size_t>(g) * group, hi = std::min(coarse, lo + group);
      needed.clear();
      for (std::size_t c = lo; c < hi; ++c)
        for (std::size_t e = pt.row_start[c]; e < pt.row_start[c + 1]; ++e)
          if (local[pt.column[e]] == kUnseen) {
            local[pt.column[e]] = static_cast<std::uint32_t>(needed.size());
            needed.push_back(pt.column[e]);
          }
      start.assign(1, 0);
      column.clear();
      block.clear();
      for (std::uint32_t r : needed) {
        product_row(a, p, r, buffer, acc);
        column.insert(column.end(), acc.columns().begin(), acc.columns().end());
        block.insert(block.end(), acc.blocks().begin(), acc.blocks().end());
        start.push_back(column.size());
        acc.clear();
      }
      for (std::size_t c = lo; c < hi; ++c) {
        for (std::size_t e = pt.row_start[c]; e < pt.row_start[c + 1]; ++e) {
          const Mat6 left = p.block[pt.source[e]].cast<double>().transpose();
          const std::uint32_t s = local[pt.column[e]];
          add_products(left, column, block, start[s], start[s + 1], row);
        }
        out.take(c, row);
        row.clear();
      }
      for (std::uint32_t r : needed) local[r] = kUnseen;
    }
  }
  return out.matrix(coarse);
}

}  // namespace cobeam
