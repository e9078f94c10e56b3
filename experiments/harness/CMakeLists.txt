# Running a study: the parallel runner, the run log, the report writer.
mh_room(mh_harness)
target_link_libraries(mh_harness PUBLIC mh_study mh_analysis mh_io OpenMP::OpenMP_CXX Threads::Threads)
