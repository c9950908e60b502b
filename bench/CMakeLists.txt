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
