# One benchmark executable per benchmarks/bench_*.cpp.
file(GLOB _benches CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/bench_*.cpp)
foreach(_b ${_benches})
  get_filename_component(_name ${_b} NAME_WE)
  add_executable(${_name} ${_b})
  mh_link_all(${_name})
  target_link_libraries(${_name} PRIVATE benchmark::benchmark benchmark::benchmark_main)
endforeach()
