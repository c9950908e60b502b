#pragma once
// Vector operations of the static solver, parallel and deterministic. Element-wise loops write
// disjoint slots; a reduction sums fixed chunks of kChunk entries (each serially, by Eigen) and
// then the chunk sums in chunk order. The chunks do not depend on the thread count, so neither do
// the bits of any result.
#include <Eigen/Core>
#include <algorithm>
#include <cstddef>
#include <vector>

#include "cobeam/core/parallel.hpp"

namespace cobeam {

using Vector = Eigen::VectorXd;
using Vec6 = Eigen::Matrix<double, 6, 1>;
using Mat6 = Eigen::Matrix<double, 6, 6>;

inline constexpr std::ptrdiff_t kChunk = 4096;

/// Calls body(begin, end) for the chunks [c kChunk, (c+1) kChunk) of [0, n), in parallel.
template <class Body>
void for_each_chunk(std::ptrdiff_t n, Body&& body) {
  const std::ptrdiff_t chunks = (n + kChunk - 1) / kChunk;
#pragma omp parallel for schedule(static) if (n >= parallel_min_items())
  for (std::ptrdiff_t c = 0; c < chunks; ++c) body(c * kChunk, std::min(n, (c + 1) * kChunk));
}

/// Sum over [0, n) of term(begin, end) (a value of type T per chunk), in a fixed order.
template <class T, class Term>
T chunked_sum(std::ptrdiff_t n, T zero, Term&& term) {
  const std::ptrdiff_t chunks = (n + kChunk - 1) / kChunk;
  std::vector<T> partial(static_cast<std::size_t>(chunks), zero);
#pragma omp parallel for schedule(static) if (n >= parallel_min_items())
  for (std::ptrdiff_t c = 0; c < chunks; ++c)
    partial[static_cast<std::size_t>(c)] = term(c * kChunk, std::min(n, (c + 1) * kChunk));
  T sum = zero;
  for (const T& s : partial) sum += s;
  return sum;
}

inline double dot(const Vector& a, const Vector& b) {
  return chunked_sum(a.size(), 0.0, [&](std::ptrdiff_t lo, std::ptrdiff_t hi) {
    return a.segment(lo, hi - lo).dot(b.segment(lo, hi - lo));
  });
}

/// y += alpha x
inline void axpy(double alpha, const Vector& x, Vector& y) {
  for_each_chunk(x.size(), [&](std::ptrdiff_t lo, std::ptrdiff_t hi) {
    y.segment(lo, hi - lo) += alpha * x.segment(lo, hi - lo);
  });
}

/// y = x + beta y
inline void xpby(const Vector& x, double beta, Vector& y) {
  for_each_chunk(x.size(), [&](std::ptrdiff_t lo, std::ptrdiff_t hi) {
    y.segment(lo, hi - lo) = x.segment(lo, hi - lo) + beta * y.segment(lo, hi - lo);
  });
}

}  // namespace cobeam
