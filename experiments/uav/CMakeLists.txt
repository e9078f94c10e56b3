# The UAV experiments (Tables 8-9, pursuit): flights with the PSCM planner,
# their outputs, tables and figures.
mh_room(mh_uav_experiment)
target_link_libraries(mh_uav_experiment PUBLIC mh_harness mh_analysis mh_planning mh_io OpenMP::OpenMP_CXX)
