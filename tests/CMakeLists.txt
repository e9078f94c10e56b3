include(GoogleTest)
# One test executable per tests/test_*.cpp, so a change rebuilds and runs only its own tests.
file(GLOB _tests CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/test_*.cpp)
file(GLOB _support CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/support/*.cpp)
add_library(mh_test_support OBJECT ${_support})
target_link_libraries(mh_test_support PUBLIC mh_optimizers mh_options GTest::gtest)
# Paths only in the support object (tests call shared_dir(), source_dir(),
# binary_dir()), so the test sources compile the same in any checkout.
target_compile_definitions(mh_test_support PRIVATE
  MHBENCH_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  MHBENCH_SHARED_DIR="${PROJECT_SOURCE_DIR}/../shared"
  MHBENCH_BINARY_DIR="${PROJECT_BINARY_DIR}")
foreach(_t ${_tests})
  get_filename_component(_name ${_t} NAME_WE)
  add_executable(${_name} ${_t})
  mh_link_all(${_name})
  target_link_libraries(${_name} PRIVATE mh_test_support GTest::gtest GTest::gtest_main)
  gtest_discover_tests(${_name} DISCOVERY_TIMEOUT 60 PROPERTIES LABELS unit)
endforeach()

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
