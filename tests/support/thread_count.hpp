#pragma once
// Helpers for the thread-count determinism tests: run a block with a given OpenMP thread count,
// and compare results bit for bit.
#include <cstddef>
#include <cstring>
#include <vector>

#ifdef _OPENMP
#include <omp.h>
#endif

#include "cobeam/core/parallel.hpp"

namespace cobeam::test {

template <class T>
bool same_bits(const std::vector<T>& a, const std::vector<T>& b) {
  return a.size() == b.size() && std::memcmp(a.data(), b.data(), a.size() * sizeof(T)) == 0;
}

#ifdef _OPENMP
/// Sets the OpenMP thread count for the lifetime of the object and restores the previous one.
/// Also makes every loop parallel, however short, so small samples exercise the split loops.
class ThreadCount {
 public:
  explicit ThreadCount(int n)
      : previous_(omp_get_max_threads()), dynamic_(omp_get_dynamic()), min_items_(parallel_min_items()) {
    omp_set_dynamic(0);
    omp_set_num_threads(n);
    set_parallel_min_items(1);
  }
  ~ThreadCount() {
    omp_set_num_threads(previous_);
    omp_set_dynamic(dynamic_);
    set_parallel_min_items(min_items_);
  }
  ThreadCount(const ThreadCount&) = delete;
  ThreadCount& operator=(const ThreadCount&) = delete;
  /// Threads a parallel region actually gets now.
  static int in_region() {
    int n = 0;
#pragma omp parallel
    {
#pragma omp single
      n = omp_get_num_threads();
    }
    return n;
  }

 private:
  int previous_, dynamic_;
  std::ptrdiff_t min_items_;
};
#endif

}  // namespace cobeam::test
