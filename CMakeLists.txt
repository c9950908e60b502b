cmake_minimum_required(VERSION 3.25)
project(cobeam VERSION 0.1.0 LANGUAGES CXX)

option(COBEAM_OPENMP "Parallelise kernels with OpenMP" ON)
option(COBEAM_NATIVE "Tune for the build machine (-march=native)" OFF)
option(COBEAM_TESTS "Build the test suite" ON)
option(COBEAM_WERROR "Turn warnings into errors (CI)" OFF)
option(COBEAM_PYTHON_MODULE "Build the Python module (python/, needs pybind11-dev and python3-dev)" ON)

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

include(cmake/cobeam_dependencies.cmake)
include(cmake/cobeam_warnings.cmake)

# The commit the build was configured from (recorded in summary.json; "unknown" outside git).
execute_process(COMMAND git rev-parse --short=12 HEAD WORKING_DIRECTORY ${PROJECT_SOURCE_DIR}
                OUTPUT_VARIABLE COBEAM_GIT_COMMIT OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET)
if(NOT COBEAM_GIT_COMMIT)
  set(COBEAM_GIT_COMMIT unknown)
endif()

file(GLOB_RECURSE COBEAM_SOURCES CONFIGURE_DEPENDS src/cobeam/*.cpp)
add_library(cobeam_lib STATIC ${COBEAM_SOURCES})
# The bond kernel's vector loop needs sqrt without errno (it then maps to vsqrtpd); the results are
# the same, only the unused errno write goes.
set_source_files_properties(src/cobeam/physics/bond_kernel.cpp PROPERTIES COMPILE_OPTIONS "-fno-math-errno")
target_include_directories(cobeam_lib PUBLIC src)
target_compile_features(cobeam_lib PUBLIC cxx_std_20)
target_compile_definitions(cobeam_lib PUBLIC COBEAM_VERSION="${PROJECT_VERSION}" COBEAM_GIT_COMMIT="${COBEAM_GIT_COMMIT}")
target_link_libraries(cobeam_lib PUBLIC Eigen3::Eigen tomlplusplus::tomlplusplus fmt::fmt
                                        nlohmann_json::nlohmann_json ZLIB::ZLIB)
if(COBEAM_OPENMP)
  target_link_libraries(cobeam_lib PUBLIC OpenMP::OpenMP_CXX)
endif()
if(COBEAM_NATIVE)
  target_compile_options(cobeam_lib PUBLIC -march=native)
endif()
cobeam_set_warnings(cobeam_lib)
# The Python module links the library into a shared object. Without semantic interposition the
# library's own calls are bound and inlined as in an executable (-fPIE, GCC's default on Debian).
if(COBEAM_PYTHON_MODULE)
  set_target_properties(cobeam_lib PROPERTIES POSITION_INDEPENDENT_CODE ON)
  target_compile_options(cobeam_lib PRIVATE -fno-semantic-interposition)
endif()

add_executable(cobeam app/cobeam.cpp)
target_link_libraries(cobeam PRIVATE cobeam_lib CLI11::CLI11)
cobeam_set_warnings(cobeam)

if(COBEAM_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()

if(COBEAM_PYTHON_MODULE)
  add_subdirectory(python)
endif()
