#pragma once
// FNV-1a, 64 bits, over raw bytes: fingerprints of packings, cases and models (which file or run a
// result belongs to), not a protection against tampering.
#include <cstddef>
#include <cstdint>

namespace cobeam {

inline constexpr std::uint64_t fnv1a_seed = 14695981039346656037ull;

/// The hash `h` continued over `bytes` bytes at `data`.
inline std::uint64_t fnv1a(const void* data, std::size_t bytes, std::uint64_t h = fnv1a_seed) {
  const auto* p = static_cast<const unsigned char*>(data);
  for (std::size_t k = 0; k < bytes; ++k) h = (h ^ p[k]) * 1099511628211ull;
  return h;
}

}  // namespace cobeam
