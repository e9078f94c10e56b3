# Problem suites by name (cec2022:*, uav:*, basic:*): the problem side of a study.
mh_room(mh_suites)
target_link_libraries(mh_suites PUBLIC mh_optimizers mh_cec2022 mh_planning fmt::fmt)
