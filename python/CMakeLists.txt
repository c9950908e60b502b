# The Python module: build/python/cobeam/ holds the package's .py files and the compiled _cobeam,
# so `PYTHONPATH=build/python python3` imports it (docs/python.md).
#
# Debian's interpreter unless -DPython3_EXECUTABLE says otherwise: python3-numpy, python3-pandas and
# python3-pytest are installed for it, and a pyenv or venv interpreter first on PATH would lack them.
if(NOT DEFINED Python3_EXECUTABLE AND EXISTS /usr/bin/python3)
  set(Python3_EXECUTABLE /usr/bin/python3)
endif()
find_package(Python3 COMPONENTS Interpreter Development.Module QUIET)
find_package(pybind11 CONFIG QUIET)
if(NOT Python3_FOUND OR NOT pybind11_FOUND)
  message(FATAL_ERROR "the Python module needs python3-dev and pybind11-dev: apt-get install python3-dev "
                      "pybind11-dev (or run scripts/install-deps.sh), or configure with -DCOBEAM_PYTHON_MODULE=OFF")
endif()

set(COBEAM_PYTHON_PACKAGE ${PROJECT_BINARY_DIR}/python/cobeam)
pybind11_add_module(_cobeam NO_EXTRAS src/module.cpp src/case_text.cpp src/python_run.cpp)
target_link_libraries(_cobeam PRIVATE cobeam_lib)
set_target_properties(_cobeam PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${COBEAM_PYTHON_PACKAGE})
cobeam_set_warnings(_cobeam)

# The pure-Python part, copied next to the extension at every build.
file(GLOB COBEAM_PYTHON_FILES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/cobeam/*)
add_custom_target(cobeam_python_files ALL
  COMMAND ${CMAKE_COMMAND} -E make_directory ${COBEAM_PYTHON_PACKAGE}
  COMMAND ${CMAKE_COMMAND} -E copy_if_different ${COBEAM_PYTHON_FILES} ${COBEAM_PYTHON_PACKAGE}
  DEPENDS ${COBEAM_PYTHON_FILES}
  COMMENT "Python package files -> ${COBEAM_PYTHON_PACKAGE}")
add_dependencies(_cobeam cobeam_python_files)

if(COBEAM_TESTS)
  execute_process(COMMAND ${Python3_EXECUTABLE} -c "import pytest" RESULT_VARIABLE COBEAM_NO_PYTEST
                  OUTPUT_QUIET ERROR_QUIET)
  if(COBEAM_NO_PYTEST)
    message(FATAL_ERROR "the Python module's tests need pytest for ${Python3_EXECUTABLE}: apt-get install "
                        "python3-pytest (or run scripts/install-deps.sh)")
  endif()
  # One ctest per test file, labelled python (ctest -L python).
  file(GLOB COBEAM_PYTEST_FILES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/tests/test_*.py)
  foreach(file ${COBEAM_PYTEST_FILES})
    get_filename_component(name ${file} NAME_WE)
    add_test(NAME Python.${name} COMMAND ${Python3_EXECUTABLE} -m pytest -q -p no:cacheprovider ${file})
    set_tests_properties(Python.${name} PROPERTIES LABELS python
      ENVIRONMENT "PYTHONPATH=${PROJECT_BINARY_DIR}/python;COBEAM_SOURCE_DIR=${PROJECT_SOURCE_DIR};COBEAM_BINARY=$<TARGET_FILE:cobeam>")
  endforeach()
endif()
