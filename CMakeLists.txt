cmake_minimum_required(VERSION 3.25)
project(mhbench VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(MHBENCH_SANITIZE "Build with AddressSanitizer and UBSan" OFF)
option(MHBENCH_NATIVE "Compile for the host CPU (-march=native); results may then differ across machines" OFF)
option(MHBENCH_PORTABLE "Bit-portable arithmetic: no FMA contraction, no vector maths library" OFF)
option(MHBENCH_BUILD_BENCHMARKS "Build the Google Benchmark targets" ON)
option(MHBENCH_BUILD_TESTS "Build the tests" ON)

find_program(CCACHE_PROGRAM ccache)
if(CCACHE_PROGRAM AND NOT CMAKE_CXX_COMPILER_LAUNCHER)
  set(CMAKE_CXX_COMPILER_LAUNCHER ${CCACHE_PROGRAM})
endif()

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(fmt REQUIRED)
find_package(nlohmann_json 3.10 REQUIRED)
find_package(CLI11 REQUIRED)
find_package(Boost 1.74 REQUIRED)
find_package(OpenMP REQUIRED COMPONENTS CXX)
find_package(Threads REQUIRED)
if(MHBENCH_BUILD_TESTS)
  find_package(GTest REQUIRED)
endif()
if(MHBENCH_BUILD_BENCHMARKS)
  find_package(benchmark REQUIRED)
endif()

# Common compile options for every mhbench target.
add_library(mh_options INTERFACE)
target_compile_options(mh_options INTERFACE -Wall -Wextra -Wpedantic -Wno-missing-field-initializers)
target_include_directories(mh_options INTERFACE ${PROJECT_SOURCE_DIR})
if(MHBENCH_NATIVE)
  target_compile_options(mh_options INTERFACE -march=native)
endif()
if(MHBENCH_PORTABLE)
  # No fused multiply-add contraction and no vector maths library: the same
  # binary inputs give the same bits with any conforming x86-64 or AArch64 g++.
  target_compile_options(mh_options INTERFACE -ffp-contract=off)
  target_compile_definitions(mh_options INTERFACE MHBENCH_PORTABLE=1)
else()
  # Loops marked `#pragma omp simd` may call glibc's vector maths library.
  target_compile_options(mh_options INTERFACE -fopenmp-simd)
endif()
if(MHBENCH_SANITIZE)
  target_compile_options(mh_options INTERFACE -fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  target_link_options(mh_options INTERFACE -fsanitize=address,undefined)
endif()

# Version and git commit, recorded in every report. The commit is read at
# every build, not at configure time, so reports name the code that made them.
set(MHBENCH_GENERATED_DIR ${PROJECT_BINARY_DIR}/generated)
add_custom_target(mh_git_commit
  COMMAND ${CMAKE_COMMAND} -DSRC=${PROJECT_SOURCE_DIR} -DOUT=${MHBENCH_GENERATED_DIR}/git_commit.hpp
          -P ${PROJECT_SOURCE_DIR}/cmake/git_commit.cmake
  BYPRODUCTS ${MHBENCH_GENERATED_DIR}/git_commit.hpp
  COMMENT "Reading the git commit" VERBATIM)

# Each folder (and each room of experiments/) is an OBJECT library whose
# target_link_libraries name the folders it uses: the arrows of
# docs/architecture.md. Their objects make up one library, `mhbench`
# (libmhbench.so; static with -DMHBENCH_SHARED=OFF), that every program links.
option(MHBENCH_SHARED "Build libmhbench as a shared library (OFF: static, linked whole)" ON)
set(CMAKE_POSITION_INDEPENDENT_CODE ${MHBENCH_SHARED})
# A program need not be relinked when only the shared library's code changed.
set(CMAKE_LINK_DEPENDS_NO_SHARED ON)
set(MH_ROOMS "" CACHE INTERNAL "")
function(mh_room name)
  file(GLOB _srcs CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
  add_library(${name} OBJECT ${_srcs})
  target_link_libraries(${name} PUBLIC mh_options)
  if(MHBENCH_SHARED)
    # Calls inside the library bind locally, so they inline and cost what
    # they cost in a static build.
    target_compile_options(${name} PRIVATE -fno-semantic-interposition)
  endif()
  set(MH_ROOMS ${MH_ROOMS} ${name} CACHE INTERNAL "")
endfunction()

# Programs of this tree (the command, tests, benchmarks) link the library.
function(mh_link_all target)
  target_link_libraries(${target} PRIVATE mhbench::mhbench mh_options)
endfunction()

add_subdirectory(optimizers)
add_subdirectory(cec2022)
add_subdirectory(planning)
add_subdirectory(experiments)
include(cmake/library.cmake)
add_subdirectory(tools)
if(MHBENCH_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(MHBENCH_BUILD_BENCHMARKS)
  add_subdirectory(benchmarks)
endif()
