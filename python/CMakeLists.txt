# The Python package mhbench: the extension mhbench._core (pybind11, for the
# interpreter MHBENCH_PYTHON_EXECUTABLE, /usr/bin/python3 by default) and the
# pure Python files, all in build/python/mhbench/, so that
#   PYTHONPATH=build/python /usr/bin/python3 -c 'import mhbench'
# works. Its tests (python/tests, pytest) run through ctest, label "python".
pybind11_add_module(mhbench_python MODULE
  src/module.cpp src/problems.cpp src/optimizers.cpp src/studies.cpp)
set_target_properties(mhbench_python PROPERTIES
  OUTPUT_NAME _core
  LIBRARY_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/python/mhbench)
target_link_libraries(mhbench_python PRIVATE mhbench::mhbench mh_options)

# The pure Python files next to the extension (copied again when they change).
file(GLOB _py CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/mhbench/*)
foreach(_f ${_py})
  get_filename_component(_n ${_f} NAME)
  configure_file(${_f} ${PROJECT_BINARY_DIR}/python/mhbench/${_n} COPYONLY)
endforeach()

execute_process(COMMAND ${MHBENCH_PYTHON_EXECUTABLE} -c "import pytest" RESULT_VARIABLE _no_pytest OUTPUT_QUIET ERROR_QUIET)
if(_no_pytest)
  message(STATUS "mhbench: no pytest for ${MHBENCH_PYTHON_EXECUTABLE} (python3-pytest): the Python tests are skipped")
endif()
if(MHBENCH_BUILD_TESTS AND NOT _no_pytest)
  # One ctest per test file, so ctest -j runs them side by side.
  file(GLOB _tests CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/tests/test_*.py)
  foreach(_t ${_tests})
    get_filename_component(_name ${_t} NAME_WE)
    add_test(NAME python_${_name}
             COMMAND ${MHBENCH_PYTHON_EXECUTABLE} -m pytest -q -p no:cacheprovider ${_t}
             WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
    set_tests_properties(python_${_name} PROPERTIES LABELS python
      ENVIRONMENT "PYTHONPATH=${PROJECT_BINARY_DIR}/python;MHBENCH_CLI=$<TARGET_FILE:mhbench>;MHBENCH_SOURCE_DIR=${PROJECT_SOURCE_DIR};OMP_NUM_THREADS=2")
  endforeach()
endif()
