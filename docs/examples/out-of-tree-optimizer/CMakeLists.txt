# A project of its own that adds an optimizer to an installed mhbench:
#   cmake -S . -B build -DCMAKE_PREFIX_PATH=/where/mhbench/is/installed
#   cmake --build build && ctest --test-dir build
#   build/myopt_study study.json out/
cmake_minimum_required(VERSION 3.25)
project(myopt LANGUAGES CXX)

find_package(mhbench 0.1 REQUIRED)

# A study program: MyOpt runs next to every optimizer mhbench registers.
add_executable(myopt_study main.cpp my_opt.cpp)
target_link_libraries(myopt_study PRIVATE mhbench::mhbench)

# mhbench's conformance tests, run on MyOpt (and on the registered ones).
enable_testing()
mhbench_add_conformance_test(myopt_conformance SOURCES my_opt.cpp my_opt_test.cpp)
