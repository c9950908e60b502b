#pragma once
// What the model's arrays hold in memory (capacities, not sizes), per part, for the run's log and
// summary.json: the "memory of the model", apart from the set-up transients
// (packing, cell list, pair list) that peak RSS also counts.
#include <cstddef>

#include "cobeam/model/model.hpp"

namespace cobeam {

struct MemoryFootprint {
  std::size_t particles = 0;  // bytes
  std::size_t bonds = 0;      // including the per-bond output buffers
  std::size_t incidence = 0;
  std::size_t springs = 0;
  std::size_t total() const { return particles + bonds + incidence + springs; }
};

MemoryFootprint memory_footprint(const Model& model);

/// Peak resident set size of this process so far, bytes (getrusage; 0 where unavailable).
std::size_t peak_rss_bytes();

/// Current resident set size, bytes (/proc/self/statm; 0 where unavailable).
std::size_t current_rss_bytes();
/// The machine's physical memory (0 if unknown).
std::size_t physical_memory_bytes();

}  // namespace cobeam
