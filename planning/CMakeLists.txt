mh_room(mh_planning)
target_link_libraries(mh_planning PUBLIC mh_optimizers Eigen3::Eigen fmt::fmt)
# The evaluator's per-ball loops select between precomputed values; without
# -fno-trapping-math GCC will not if-convert (and so not vectorise) them. The
# option changes no value (it only lets the compiler assume FP exceptions do
# not trap; nothing in mhbench enables traps).
set_source_files_properties(cost.cpp PROPERTIES COMPILE_OPTIONS -fno-trapping-math)
