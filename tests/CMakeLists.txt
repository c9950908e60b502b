# One GoogleTest executable per tier; every .cpp in a tier's folder belongs to it. ctest labels are
# the tier names (unit, property, verification, regression), so `ctest -L unit` runs one tier.
find_package(GTest QUIET)
if(NOT GTest_FOUND)
  message(FATAL_ERROR "the tests need GoogleTest: apt-get install libgtest-dev (or scripts/install-deps.sh)")
endif()
include(GoogleTest)

# Python from Debian (not a pyenv shim): the VTU reader check needs python3-meshio.
find_program(COBEAM_PYTHON NAMES python3 PATHS /usr/bin NO_DEFAULT_PATH)
if(NOT COBEAM_PYTHON)
  find_program(COBEAM_PYTHON NAMES python3)
endif()

foreach(tier unit property verification regression)
  file(GLOB tier_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${tier}/*.cpp)
  if(tier_sources)
    add_executable(cobeam_${tier}_tests ${tier_sources})
    target_link_libraries(cobeam_${tier}_tests PRIVATE cobeam_lib GTest::gtest_main)
    target_include_directories(cobeam_${tier}_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
    target_compile_definitions(cobeam_${tier}_tests PRIVATE
      COBEAM_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
      COBEAM_BINARY="$<TARGET_FILE:cobeam>"
      COBEAM_PYTHON="${COBEAM_PYTHON}")
    add_dependencies(cobeam_${tier}_tests cobeam)
    cobeam_set_warnings(cobeam_${tier}_tests)
    gtest_discover_tests(cobeam_${tier}_tests PROPERTIES LABELS ${tier} DISCOVERY_TIMEOUT 60)
  endif()
endforeach()

# The bond kernel is built in an x86-64-v4, a v3 and a baseline version (physics/bond_kernel.cpp),
# and a run uses the one its CPU supports. Valgrind's simulated CPU has no AVX-512, so under it the
# kernel's tests check the v3 version too (on an AVX-512 machine the plain run checks v4).
find_program(COBEAM_VALGRIND valgrind)
if(COBEAM_VALGRIND AND CMAKE_SYSTEM_PROCESSOR MATCHES "x86_64|AMD64")
  add_test(NAME BondKernel.UnderValgrindItsV3Version
           COMMAND ${COBEAM_VALGRIND} --tool=none --error-exitcode=1 $<TARGET_FILE:cobeam_unit_tests>
                   --gtest_filter=BondKernel.*)
  set_tests_properties(BondKernel.UnderValgrindItsV3Version PROPERTIES LABELS unit)
else()
  message(STATUS "valgrind not found: the bond kernel's v3 version is tested only on CPUs without AVX-512")
endif()

# No include in src/cobeam runs upward through the layers (docs/architecture.md).
add_test(NAME Layering.NoIncludeRunsUpward COMMAND ${COBEAM_PYTHON} ${PROJECT_SOURCE_DIR}/tools/check_layering.py
                                                   ${PROJECT_SOURCE_DIR})
set_tests_properties(Layering.NoIncludeRunsUpward PROPERTIES LABELS unit)
