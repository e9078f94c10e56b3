# Files in and out: JSON input with line numbers, number encodings, atomic
# writes, subprocesses, point lists, build provenance. Uses optimizers for
# printable.hpp (text echoed in messages), no other room.
mh_room(mh_io)
target_link_libraries(mh_io PUBLIC mh_optimizers nlohmann_json::nlohmann_json fmt::fmt)
# Build facts go into build_info.cpp only (a new commit rebuilds one file).
set_source_files_properties(build_info.cpp PROPERTIES COMPILE_DEFINITIONS
  "MHBENCH_VERSION=\"${PROJECT_VERSION}\";MHBENCH_CXX_FLAGS=\"${CMAKE_CXX_FLAGS} ${CMAKE_CXX_FLAGS_RELEASE}\";MHBENCH_COMPILER=\"${CMAKE_CXX_COMPILER_ID} ${CMAKE_CXX_COMPILER_VERSION}\"")
set_source_files_properties(build_info.cpp PROPERTIES OBJECT_DEPENDS ${MHBENCH_GENERATED_DIR}/git_commit.hpp)
target_include_directories(mh_io PRIVATE ${MHBENCH_GENERATED_DIR})
add_dependencies(mh_io mh_git_commit)
