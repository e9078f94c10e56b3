mh_object_library(mh_experiments)
target_compile_definitions(mh_experiments PRIVATE
  MHBENCH_VERSION="${PROJECT_VERSION}" MHBENCH_GIT_COMMIT="${MHBENCH_GIT_COMMIT}"
  MHBENCH_CXX_FLAGS="${CMAKE_CXX_FLAGS} ${CMAKE_CXX_FLAGS_RELEASE}"
  MHBENCH_COMPILER="${CMAKE_CXX_COMPILER_ID} ${CMAKE_CXX_COMPILER_VERSION}"
  MHBENCH_DEFAULT_DATA_DIR="${MHBENCH_DEFAULT_DATA_DIR}")
target_link_libraries(mh_experiments PUBLIC mh_optimizers mh_cec2022 mh_planning
  nlohmann_json::nlohmann_json fmt::fmt Boost::headers OpenMP::OpenMP_CXX Threads::Threads)
