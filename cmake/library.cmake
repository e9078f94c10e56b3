# The mhbench library: the objects of every folder (registry, optimizers,
# suites, harness, analysis, UAV experiment) in one library.
#
# Optimizers and problem suites register themselves through static
# initialisers in their own object files, which nothing else references. A
# shared library keeps every object it was linked from, and the loader runs
# all their initialisers when a program starts, so the registry is complete
# in every program. The static variant (-DMHBENCH_SHARED=OFF) is linked
# --whole-archive (CMake's WHOLE_ARCHIVE feature) for the same reason.
include(GNUInstallDirs)
include(CMakePackageConfigHelpers)

if(MHBENCH_SHARED)
  add_library(libmhbench SHARED)
else()
  add_library(libmhbench STATIC)
endif()
foreach(_room ${MH_ROOMS})
  target_sources(libmhbench PRIVATE $<TARGET_OBJECTS:${_room}>)
endforeach()
set_target_properties(libmhbench PROPERTIES OUTPUT_NAME mhbench EXPORT_NAME mhbench
  VERSION ${PROJECT_VERSION} SOVERSION ${PROJECT_VERSION_MAJOR}.${PROJECT_VERSION_MINOR})
target_compile_features(libmhbench PUBLIC cxx_std_20)
target_include_directories(libmhbench PUBLIC
  $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}/mhbench>)
# What the public headers include.
target_link_libraries(libmhbench PUBLIC Eigen3::Eigen fmt::fmt nlohmann_json::nlohmann_json Boost::headers
  OpenMP::OpenMP_CXX Threads::Threads)
target_link_libraries(libmhbench PRIVATE $<BUILD_INTERFACE:mh_options>)

if(MHBENCH_SHARED)
  add_library(mhbench::mhbench ALIAS libmhbench)
else()
  add_library(mh_whole INTERFACE)
  target_link_libraries(mh_whole INTERFACE "$<LINK_LIBRARY:WHOLE_ARCHIVE,libmhbench>")
  add_library(mhbench::mhbench ALIAS mh_whole)
endif()

# cmake --install: the library, the headers, the command (tools/) and a CMake
# package: find_package(mhbench) then target_link_libraries(... mhbench::mhbench).
foreach(_dir optimizers cec2022 planning experiments)
  install(DIRECTORY ${PROJECT_SOURCE_DIR}/${_dir}/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/mhbench/${_dir}
          FILES_MATCHING PATTERN "*.hpp" PATTERN "studies" EXCLUDE)
endforeach()
install(FILES ${PROJECT_SOURCE_DIR}/tests/support/test_problems.hpp
        DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/mhbench/tests/support)
# The conformance tests, compiled into a user's test program by
# mhbench_add_conformance_test() (cmake/mhbenchConfig.cmake.in).
install(FILES ${PROJECT_SOURCE_DIR}/tests/conformance/conformance_tests.cpp
              ${PROJECT_SOURCE_DIR}/tests/support/test_problems.cpp
        DESTINATION ${CMAKE_INSTALL_DATADIR}/mhbench/conformance)
set(_cmakedir ${CMAKE_INSTALL_LIBDIR}/cmake/mhbench)
if(MHBENCH_SHARED)
  install(TARGETS libmhbench EXPORT mhbenchTargets
          LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR} ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR})
  set(MHBENCH_TARGET_NAME mhbench)
else()
  set_target_properties(libmhbench PROPERTIES EXPORT_NAME mhbench_static)
  set_target_properties(mh_whole PROPERTIES EXPORT_NAME mhbench)
  install(TARGETS libmhbench mh_whole EXPORT mhbenchTargets ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR})
endif()
install(EXPORT mhbenchTargets NAMESPACE mhbench:: DESTINATION ${_cmakedir})
configure_package_config_file(${PROJECT_SOURCE_DIR}/cmake/mhbenchConfig.cmake.in
  ${PROJECT_BINARY_DIR}/mhbenchConfig.cmake INSTALL_DESTINATION ${_cmakedir})
write_basic_package_version_file(${PROJECT_BINARY_DIR}/mhbenchConfigVersion.cmake COMPATIBILITY SameMinorVersion)
install(FILES ${PROJECT_BINARY_DIR}/mhbenchConfig.cmake ${PROJECT_BINARY_DIR}/mhbenchConfigVersion.cmake
        DESTINATION ${_cmakedir})
