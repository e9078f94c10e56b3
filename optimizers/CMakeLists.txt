mh_room(mh_optimizers)
target_link_libraries(mh_optimizers PUBLIC Eigen3::Eigen fmt::fmt)
