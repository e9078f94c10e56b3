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
