mh_room(mh_cec2022)
target_link_libraries(mh_cec2022 PUBLIC mh_optimizers Eigen3::Eigen fmt::fmt)
# The functions are written once for one point and for a pack of points
# (cec2022/functions.hpp); no contraction into FMA and no errno handling keep
# both instantiations to the same IEEE operations (bit-identical results) and
# let sqrt vectorise.
target_compile_options(mh_cec2022 PRIVATE -ffp-contract=off -fno-math-errno -Wno-psabi)
