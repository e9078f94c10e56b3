# The CEC 2022 competition: protocol facts, the per-run result files, the
# organizers' scoring and the leaderboard. Analysis code: it needs the output
# files, the statistics and the figure code, not the runner.
file(GLOB _srcs CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(mh_competition OBJECT ${_srcs})
target_link_libraries(mh_competition PUBLIC mh_options nlohmann_json::nlohmann_json fmt::fmt)
