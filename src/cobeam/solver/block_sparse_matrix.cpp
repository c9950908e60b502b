#include "cobeam/solver/block_sparse_matrix.hpp"

#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>

#include "cobeam/core/error.hpp"

namespace cobeam {

void multiply(const BlockSparseMatrix& a, const Vector& x, Vector& y) {
  COBEAM_VERIFY(x.size() == static_cast<Eigen::Index>(6 * a.cols), "x size " << x.size());
  y.resize(static_cast<Eigen::Index>(6 * a.rows));
  const auto n = static_cast<std::ptrdiff_t>(a.rows);
#pragma omp parallel for schedule(static) if (n >= parallel_min_items())
  for (std::ptrdiff_t r = 0; r < n; ++r) {
    Vec6 s = Vec6::Zero();
    for (std::size_t e = a.row_start[r]; e < a.row_start[r + 1]; ++e)
      s.noalias() += a.block[e] * x.segment<6>(6 * static_cast<Eigen::Index>(a.column[e]));
    y.segment<6>(6 * r) = s;
  }
}

void residual(const BlockSparseMatrix& a, const Vector& x, const Vector& b, Vector& out) {
  out.resize(static_cast<Eigen::Index>(6 * a.rows));
  const auto n = static_cast<std::ptrdiff_t>(a.rows);
#pragma omp parallel for schedule(static) if (n >= parallel_min_items())
  for (std::ptrdiff_t r = 0; r < n; ++r) {
    Vec6 s = b.segment<6>(6 * r);
    for (std::size_t e = a.row_start[r]; e < a.row_start[r + 1]; ++e)
      s.noalias() -= a.block[e] * x.segment<6>(6 * static_cast<Eigen::Index>(a.column[e]));
    out.segment<6>(6 * r) = s;
  }
}

TransposedPattern transpose_pattern(const BlockSparseMatrix& a) {
  TransposedPattern t;
  t.rows = a.cols;
  t.cols = a.rows;
  t.row_start.assign(t.rows + 1, 0);
  for (std::uint32_t c : a.column) ++t.row_start[c + 1];
  for (std::size_t r = 0; r < t.rows; ++r) t.row_start[r + 1] += t.row_start[r];
  t.column.resize(a.column.size());
  t.source.resize(a.column.size());
  // Serial counting sort: visiting a's rows in order leaves each row of t sorted by column.
  std::vector<std::size_t> next(t.row_start.begin(), t.row_start.end() - 1);
  for (std::size_t r = 0; r < a.rows; ++r) {
    for (std::size_t e = a.row_start[r]; e < a.row_start[r + 1]; ++e) {
      const std::size_t slot = next[a.column[e]]++;
      t.column[slot] = static_cast<std::uint32_t>(r);
      t.source[slot] = e;
    }
  }
  return t;
}

void multiply_transposed(const BlockSparseMatrix& a, const TransposedPattern& t, const Vector& x, Vector& y) {
  COBEAM_VERIFY(x.size() == static_cast<Eigen::Index>(6 * t.cols), "x size " << x.size());
  y.resize(static_cast<Eigen::Index>(6 * t.rows));
  const auto n = static_cast<std::ptrdiff_t>(t.rows);
#pragma omp parallel for schedule(static) if (n >= parallel_min_items())
  for (std::ptrdiff_t r = 0; r < n; ++r) {
    Vec6 s = Vec6::Zero();
    for (std::size_t e = t.row_start[r]; e < t.row_start[r + 1]; ++e)
      s.noalias() += a.block[t.source[e]].transpose() * x.segment<6>(6 * static_cast<Eigen::Index>(t.column[e]));
    y.segment<6>(6 * r) = s;
  }
}

namespace {

// C = L B where row r of L has the entries row_start[r] .. row_start[r + 1] with columns
// column[e] and blocks left(e). Pass 1 counts each row's distinct columns, pass 2 fills them in
// the order they are first met (fixed by the data). A marker array per thread replaces a hash map.
template <class Left>
BlockSparseMatrix product(std::size_t rows, const std::vector<std::size_t>& row_start,
                          const std::vector<std::uint32_t>& column, Left left, const BlockSparseMatrix& b) {
  BlockSparseMatrix c;
  c.rows = rows;
  c.cols = b.cols;
  c.row_start.assign(c.rows + 1, 0);
  const auto n = static_cast<std::ptrdiff_t>(rows);
  constexpr std::uint32_t unseen = ~0u;
#pragma omp parallel if (n >= parallel_min_items())
  {
    std::vector<std::uint32_t> mark(b.cols, unseen);
#pragma omp for schedule(static)
    for (std::ptrdiff_t r = 0; r < n; ++r) {
      std::size_t count = 0;
      for (std::size_t e = row_start[r]; e < row_start[r + 1]; ++e) {
        const std::uint32_t k = column[e];
        for (std::size_t f = b.row_start[k]; f < b.row_start[k + 1]; ++f) {
          if (mark[b.column[f]] != static_cast<std::uint32_t>(r)) {
            mark[b.column[f]] = static_cast<std::uint32_t>(r);
            ++count;
          }
        }
      }
      c.row_start[r + 1] = count;
    }
  }
  for (std::size_t r = 0; r < c.rows; ++r) c.row_start[r + 1] += c.row_start[r];
  c.column.resize(c.row_start.back());
  c.block.resize(c.row_start.back());
#pragma omp parallel if (n >= parallel_min_items())
  {
    std::vector<std::uint32_t> mark(b.cols, unseen), slot(b.cols, 0);
#pragma omp for schedule(static)
    for (std::ptrdiff_t r = 0; r < n; ++r) {
      std::size_t next = c.row_start[r];
      for (std::size_t e = row_start[r]; e < row_start[r + 1]; ++e) {
        const std::uint32_t k = column[e];
        const Mat6 l = left(e);
        for (std::size_t f = b.row_start[k]; f < b.row_start[k + 1]; ++f) {
          const std::uint32_t j = b.column[f];
          if (mark[j] != static_cast<std::uint32_t>(r)) {
            mark[j] = static_cast<std::uint32_t>(r);
            slot[j] = static_cast<std::uint32_t>(next - c.row_start[r]);
            c.column[next] = j;
            c.block[next].noalias() = l * b.block[f];
            ++next;
          } else {
            c.block[c.row_start[r] + slot[j]].noalias() += l * b.block[f];
          }
        }
      }
    }
  }
  return c;
}

}  // namespace

BlockSparseMatrix multiply(const BlockSparseMatrix& a, const BlockSparseMatrix& b) {
  COBEAM_VERIFY(a.cols == b.rows, a.cols << " vs " << b.rows);
  return product(
      a.rows, a.row_start, a.column, [&](std::size_t e) { return a.block[e]; }, b);
}

BlockSparseMatrix multiply_transposed(const BlockSparseMatrix& a, const TransposedPattern& t,
                                      const BlockSparseMatrix& b) {
  COBEAM_VERIFY(t.cols == b.rows, t.cols << " vs " << b.rows);
  return product(
      t.rows, t.row_start, t.column, [&](std::size_t e) { return Mat6(a.block[t.source[e]].transpose()); }, b);
}

std::vector<Mat6> inverse_diagonal_blocks(const BlockSparseMatrix& a) {
  std::vector<Mat6> inv(a.rows, Mat6::Zero());
  const auto n = static_cast<std::ptrdiff_t>(a.rows);
  // The scale below which a block's eigenvalue counts as zero: 1e-12 of the largest diagonal entry.
  double largest = 0;
  for (std::size_t r = 0; r < a.rows; ++r)
    for (std::size_t e = a.row_start[r]; e < a.row_start[r + 1]; ++e)
      if (a.column[e] == r) largest = std::max(largest, a.block[e].diagonal().maxCoeff());
  const double zero = 1e-12 * largest;
#pragma omp parallel for schedule(static) if (n >= parallel_min_items())
  for (std::ptrdiff_t r = 0; r < n; ++r) {
    std::size_t diagonal = a.row_start[r + 1];
    for (std::size_t e = a.row_start[r]; e < a.row_start[r + 1]; ++e)
      if (a.column[e] == static_cast<std::uint32_t>(r)) diagonal = e;
    if (diagonal == a.row_start[r + 1]) continue;  // an empty row: nothing to invert
    const Mat6& d = a.block[diagonal];
    const Eigen::LLT<Mat6> llt(d);
    if (llt.info() == Eigen::Success && llt.matrixLLT().diagonal().minCoeff() > std::sqrt(zero)) {
      inv[static_cast<std::size_t>(r)] = llt.solve(Mat6::Identity());
      continue;
    }
    // A singular block (a coarse node whose aggregate holds only a floating cluster): the
    // pseudo-inverse, so that the smoother leaves its null directions alone.
    const Eigen::SelfAdjointEigenSolver<Mat6> eig(0.5 * (d + d.transpose()));
    Vec6 inverse_values = Vec6::Zero();
    for (int k = 0; k < 6; ++k)
      if (eig.eigenvalues()[k] > zero) inverse_values[k] = 1.0 / eig.eigenvalues()[k];
    inv[static_cast<std::size_t>(r)] =
        eig.eigenvectors() * inverse_values.asDiagonal() * eig.eigenvectors().transpose();
  }
  return inv;
}

void multiply_blocks(const std::vector<Mat6>& d, const Vector& x, Vector& z) {
  z.resize(x.size());
  const auto n = static_cast<std::ptrdiff_t>(d.size());
#pragma omp parallel for schedule(static) if (n >= parallel_min_items())
  for (std::ptrdiff_t r = 0; r < n; ++r)
    z.segment<6>(6 * r).noalias() = d[static_cast<std::size_t>(r)] * x.segment<6>(6 * r);
}

}  // namespace cobeam
