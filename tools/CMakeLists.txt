file(GLOB _srcs CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_executable(mhbench ${_srcs})
mh_link_all(mhbench)
target_link_libraries(mhbench PRIVATE CLI11::CLI11 nlohmann_json::nlohmann_json fmt::fmt)
