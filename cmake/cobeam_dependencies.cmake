# Every dependency comes from a Debian package; a missing one names the package to install.
function(cobeam_require package apt_name)
  find_package(${package} ${ARGN} QUIET)
  if(NOT ${package}_FOUND)
    message(FATAL_ERROR "cobeam needs ${package}: install it with `apt-get install ${apt_name}` "
                        "(or run scripts/install-deps.sh)")
  endif()
endfunction()

cobeam_require(Eigen3 libeigen3-dev 3.3 NO_MODULE)
cobeam_require(tomlplusplus libtomlplusplus-dev)
cobeam_require(fmt libfmt-dev)
cobeam_require(nlohmann_json nlohmann-json3-dev)
cobeam_require(CLI11 libcli11-dev)
cobeam_require(ZLIB zlib1g-dev)
if(COBEAM_OPENMP)
  cobeam_require(OpenMP libomp-dev)
endif()
