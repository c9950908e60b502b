#pragma once
// Loops shorter than parallel_min_items() run on one thread: waking a thread team costs more than
// the work (microseconds per region), and on a loaded machine far more. Per-element loops give the
// same bits either way, so the threshold never changes results; tests lower it to exercise the
// parallel path on small samples.
#include <cstddef>
#include <vector>

namespace cobeam {

std::ptrdiff_t parallel_min_items();
void set_parallel_min_items(std::ptrdiff_t n);  // default 4096

/// Sum of term(k) for k in [0, n), in the same order for any thread count: fixed blocks of 4096
/// terms are summed in order, each by one thread, then the block sums in order. (An OpenMP
/// reduction combines per-thread partials, so its bits depend on the thread count.)
template <class Term>
double deterministic_sum(std::ptrdiff_t n, Term&& term) {
  constexpr std::ptrdiff_t block = 4096;
  const std::ptrdiff_t blocks = (n + block - 1) / block;
  std::vector<double> partial(static_cast<std::size_t>(blocks), 0.0);
#pragma omp parallel for schedule(static) if (n >= parallel_min_items())
  for (std::ptrdiff_t b = 0; b < blocks; ++b) {
    double s = 0;
    const std::ptrdiff_t end = b * block + block < n ? b * block + block : n;
    for (std::ptrdiff_t k = b * block; k < end; ++k) s += term(k);
    partial[static_cast<std::size_t>(b)] = s;
  }
  double total = 0;
  for (double s : partial) total += s;
  return total;
}

}  // namespace cobeam
