#include "cobeam/solver/block_sparse_matrix.hpp"

#include <algorithm>

#include "cobeam/core/error.hpp"
#include "cobeam/physics/beam_bond.hpp"
#include "cobeam/solver/cpu_versions.hpp"

namespace cobeam {

namespace {

// y = A x (b null) or b - A x over the rows [lo, hi).
template <class Block>
COBEAM_INLINE void product_rows(const BlockSparse<Block>& a, const Vector& x, const Vector* b, Vector& y,
                                std::ptrdiff_t lo, std::ptrdiff_t hi) {
  for (std::ptrdiff_t r = lo; r < hi; ++r) {
    Vec6 s = Vec6::Zero();
    for (std::size_t e = a.row_start[r]; e < a.row_start[r + 1]; ++e)
      s.noalias() += a.block[e].template cast<double>() * x.segment<6>(6 * static_cast<Eigen::Index>(a.column[e]));
    if (b)
      y.segment<6>(6 * r) = b->segment<6>(6 * r) - s;
    else
      y.segment<6>(6 * r) = s;
  }
}

COBEAM_INLINE void diagonal_rows(const std::vector<Mat6>& d, const Vector& x, Vector& z, std::ptrdiff_t lo,
                                 std::ptrdiff_t hi) {
  for (std::ptrdiff_t r = lo; r < hi; ++r)
    z.segment<6>(6 * r).noalias() = d[static_cast<std::size_t>(r)] * x.segment<6>(6 * r);
}

COBEAM_CPU_VERSIONS(product_chunk,
                    (const BlockSparseMatrix& a, const Vector& x, const Vector* b, Vector& y, std::ptrdiff_t lo,
                     std::ptrdiff_t hi),
                    product_rows(a, x, b, y, lo, hi))
COBEAM_CPU_VERSIONS(product_chunk,
                    (const SinglePrecisionBlocks& a, const Vector& x, const Vector* b, Vector& y, std::ptrdiff_t lo,
                     std::ptrdiff_t hi),
                    product_rows(a, x, b, y, lo, hi))
// partial += A(lo..hi, :)^T x(lo..hi)
COBEAM_INLINE void scatter_rows(const SinglePrecisionBlocks& a, const Vector& x, Vector& partial, std::ptrdiff_t lo,
                                std::ptrdiff_t hi) {
  for (std::ptrdiff_t r = lo; r < hi; ++r) {
    const Vec6 xr = x.segment<6>(6 * r);
    for (std::size_t e = a.row_start[r]; e < a.row_start[r + 1]; ++e)
      partial.segment<6>(6 * static_cast<Eigen::Index>(a.column[e])).noalias() +=
          a.block[e].cast<double>().transpose() * xr;
  }
}

COBEAM_CPU_VERSIONS(scatter_chunk,
                    (const SinglePrecisionBlocks& a, const Vector& x, Vector& partial, std::ptrdiff_t lo,
                     std::ptrdiff_t hi),
                    scatter_rows(a, x, partial, lo, hi))
COBEAM_CPU_VERSIONS(diagonal_chunk,
                    (const std::vector<Mat6>& d, const Vector& x, Vector& z, std::ptrdiff_t lo, std::ptrdiff_t hi),
                    diagonal_rows(d, x, z, lo, hi))

template <class Block>
void multiply_any(const BlockSparse<Block>& a, const Vector& x, Vector& y) {
  COBEAM_VERIFY(x.size() == static_cast<Eigen::Index>(6 * a.cols), "x size " << x.size());
  y.resize(static_cast<Eigen::Index>(6 * a.rows));
  for_each_chunk(static_cast<std::ptrdiff_t>(a.rows),
                 [&](std::ptrdiff_t lo, std::ptrdiff_t hi) { product_chunk(a, x, nullptr, y, lo, hi); });
}

}  // namespace

void multiply(const BlockSparseMatrix& a, const Vector& x, Vector& y) { multiply_any(a, x, y); }
void multiply(const SinglePrecisionBlocks& a, const Vector& x, Vector& y) { multiply_any(a, x, y); }

void residual(const BlockSparseMatrix& a, const Vector& x, const Vector& b, Vector& out) {
  out.resize(static_cast<Eigen::Index>(6 * a.rows));
  for_each_chunk(static_cast<std::ptrdiff_t>(a.rows),
                 [&](std::ptrdiff_t lo, std::ptrdiff_t hi) { product_chunk(a, x, &b, out, lo, hi); });
}

TransposedPattern transpose_pattern(const SinglePrecisionBlocks& a) {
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

void multiply_transposed(const SinglePrecisionBlocks& a, const Vector& x, Vector& y, std::vector<Vector>& partials) {
  COBEAM_VERIFY(x.size() == static_cast<Eigen::Index>(6 * a.rows), "x size " << x.size());
  const auto rows = static_cast<std::ptrdiff_t>(a.rows);
  const std::ptrdiff_t slices = std::clamp<std::ptrdiff_t>((rows + kChunk - 1) / kChunk, 1, 16);
  partials.resize(static_cast<std::size_t>(slices));
  const auto size = static_cast<Eigen::Index>(6 * a.cols);
#pragma omp parallel for schedule(static) if (rows >= parallel_min_items())
  for (std::ptrdiff_t s = 0; s < slices; ++s) {
    Vector& partial = partials[static_cast<std::size_t>(s)];
    partial.setZero(size);
    scatter_chunk(a, x, partial, s * rows / slices, (s + 1) * rows / slices);
  }
  y = partials[0];
  for_each_chunk(size, [&](std::ptrdiff_t lo, std::ptrdiff_t hi) {
    for (std::size_t s = 1; s < partials.size(); ++s) y.segment(lo, hi - lo) += partials[s].segment(lo, hi - lo);
  });
}

void multiply_blocks(const std::vector<Mat6>& d, const Vector& x, Vector& z) {
  z.resize(x.size());
  for_each_chunk(static_cast<std::ptrdiff_t>(d.size()),
                 [&](std::ptrdiff_t lo, std::ptrdiff_t hi) { diagonal_chunk(d, x, z, lo, hi); });
}

}  // namespace cobeam
