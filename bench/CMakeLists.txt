# Benchmark programs. Standalone: cmake -S bench -B build-bench (builds cobeam_lib from the parent
# project too); bench/static_vs_explicit.sh does this. A parent build may also add_subdirectory(bench).
cmake_minimum_required(VERSION 3.25)
if(NOT TARGET cobeam_lib)
  project(cobeam_bench LANGUAGES CXX)
  set(COBEAM_TESTS OFF CACHE BOOL "Build the test suite" FORCE)
  add_subdirectory(${CMAKE_CURRENT_SOURCE_DIR}/.. cobeam EXCLUDE_FROM_ALL)
endif()

add_executable(static_vs_explicit static_vs_explicit.cpp)
target_link_libraries(static_vs_explicit PRIVATE cobeam_lib)
cobeam_set_warnings(static_vs_explicit)

# The FCC lattice benchmark (bench/fcc_lattice.sh): the problem, the
# end-to-end run, and the Google Benchmark kernels with their serial reference loops.
add_library(cobeam_fcc_problem STATIC fcc_problem.cpp reference_kernel.cpp)
target_link_libraries(cobeam_fcc_problem PUBLIC cobeam_lib)
cobeam_set_warnings(cobeam_fcc_problem)

add_executable(fcc_lattice fcc_lattice.cpp)
target_link_libraries(fcc_lattice PRIVATE cobeam_fcc_problem)
cobeam_set_warnings(fcc_lattice)

find_package(benchmark QUIET)
if(benchmark_FOUND)
  add_executable(kernels kernels.cpp)
  target_link_libraries(kernels PRIVATE cobeam_fcc_problem benchmark::benchmark)
  cobeam_set_warnings(kernels)
else()
  message(WARNING "bench/kernels needs Google Benchmark: apt-get install libbenchmark-dev (skipped)")
endif()

# Pass-by-pass timing of the explicit step on a large packing file (separate against fused loops).
add_executable(step_passes step_passes.cpp)
target_link_libraries(step_passes PRIVATE cobeam_lib)
cobeam_set_warnings(step_passes)
