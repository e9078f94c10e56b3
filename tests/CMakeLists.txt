include(GoogleTest)
# One test executable per tests/test_*.cpp, so a change rebuilds and runs only its own tests.
file(GLOB _tests CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/test_*.cpp)
file(GLOB _support CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/support/*.cpp)
add_library(mh_test_support OBJECT ${_support})
target_link_libraries(mh_test_support PUBLIC mhbench::mhbench mh_options GTest::gtest)
# Paths only in the support object (tests call shared_dir(), source_dir(),
# binary_dir()), so the test sources compile the same in any checkout.
target_compile_definitions(mh_test_support PRIVATE
  MHBENCH_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  MHBENCH_SHARED_DIR="${PROJECT_SOURCE_DIR}/../shared"
  MHBENCH_BINARY_DIR="${PROJECT_BINARY_DIR}")
function(mh_add_test name)
  add_executable(${name} ${ARGN})
  mh_link_all(${name})
  target_link_libraries(${name} PRIVATE mh_test_support GTest::gtest GTest::gtest_main)
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES LABELS unit)
endfunction()
foreach(_t ${_tests})
  get_filename_component(_name ${_t} NAME_WE)
  mh_add_test(${_name} ${_t})
endforeach()
# The conformance tests are also installed, for optimizers built outside this
# tree (mhbench_add_conformance_test, docs/adding-an-optimizer.md).
mh_add_test(test_conformance conformance/conformance_tests.cpp)

# The installed package, used by a project of its own (docs/examples/out-of-tree-optimizer).
# Not in the sanitizer build: the example is built without the sanitizers.
if(NOT MHBENCH_SANITIZE)
  add_test(NAME out_of_tree_example
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/scripts/out_of_tree_example.sh ${PROJECT_BINARY_DIR}
                   ${PROJECT_SOURCE_DIR}/docs/examples/out-of-tree-optimizer)
  set_tests_properties(out_of_tree_example PROPERTIES LABELS install TIMEOUT 600)
endif()

# The includes follow the arrows of the CMake targets (docs/architecture.md).
add_test(NAME include_arrows COMMAND python3 ${CMAKE_CURRENT_SOURCE_DIR}/scripts/check_arrows.py ${PROJECT_SOURCE_DIR})
set_tests_properties(include_arrows PROPERTIES LABELS unit)

# The scale-out recipes of docs/scaling-out.md, run from the doc's own text: a
# job array on a private Slurm (as root) and the GNU parallel line; each exits
# 77 (skipped, saying why) where it cannot run. Not in the sanitizer build:
# they test the recipes, not the code, and CI would run them twice.
if(NOT MHBENCH_SANITIZE)
  foreach(_s slurm_array parallel_line)
    add_test(NAME scale_out.${_s} COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/scale_out/${_s}.sh $<TARGET_FILE:mhbench>)
    set_tests_properties(scale_out.${_s} PROPERTIES LABELS scale-out SKIP_RETURN_CODE 77 TIMEOUT 120)
  endforeach()
endif()
