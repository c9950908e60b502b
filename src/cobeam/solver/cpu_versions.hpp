#pragma once
// Defines `void name params { call; }` three times, for AVX-512 (x86-64-v4), AVX2+FMA (v3) and the
// baseline x86-64 (GCC's function multiversioning: the loader picks the one the CPU runs), as the
// bond kernel is built. The solver's loops are otherwise compiled for the baseline, without FMA.
// The versions' bits may differ from each other (FMA contraction), never between thread counts:
// every thread runs the same version. `call` should be an always-inline function.
#if defined(__x86_64__) && defined(__GNUC__) && !defined(__clang__)
#define COBEAM_CPU_VERSIONS(name, params, call)                \
  [[gnu::target("arch=x86-64-v4")]] void name params { call; } \
  [[gnu::target("arch=x86-64-v3")]] void name params { call; } \
  [[gnu::target("default")]] void name params { call; }
#else
#define COBEAM_CPU_VERSIONS(name, params, call) \
  void name params { call; }
#endif
