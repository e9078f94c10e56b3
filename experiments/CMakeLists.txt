mh_object_library(mh_experiments)
# Build facts go into build_info.cpp only (a new commit rebuilds one file).
set_source_files_properties(build_info.cpp PROPERTIES COMPILE_DEFINITIONS
  "MHBENCH_VERSION=\"${PROJECT_VERSION}\";MHBENCH_CXX_FLAGS=\"${CMAKE_CXX_FLAGS} ${CMAKE_CXX_FLAGS_RELEASE}\";MHBENCH_COMPILER=\"${CMAKE_CXX_COMPILER_ID} ${CMAKE_CXX_COMPILER_VERSION}\"")
set_source_files_properties(build_info.cpp PROPERTIES OBJECT_DEPENDS ${MHBENCH_GENERATED_DIR}/git_commit.hpp)
target_include_directories(mh_experiments PRIVATE ${MHBENCH_GENERATED_DIR})
add_dependencies(mh_experiments mh_git_commit)
target_link_libraries(mh_experiments PUBLIC mh_optimizers mh_cec2022 mh_planning
  nlohmann_json::nlohmann_json fmt::fmt Boost::headers OpenMP::OpenMP_CXX Threads::Threads)
