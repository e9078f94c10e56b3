#include "planning/obstacles.hpp"

namespace mh::uav {

std::vector<Cylinder> scenario1_cylinders() {
    // Table 4 rows are x, y and radius; the released initialization.m gives the
    // same values as multiples of 5.13. Obstacle 7 has y = 184.68 (36 %), kept.
    return {{102.6, 410.4, 15.39},  {102.6, 102.6, 15.39},  {410.4, 102.6, 15.39},  {410.4, 410.4, 15.39},
            {179.55, 333.45, 15.39}, {179.55, 179.55, 15.39}, {333.45, 184.68, 15.39}, {333.45, 333.45, 15.39},
            {256.5, 256.5, 15.39},  {256.5, 410.4, 15.39},  {256.5, 102.6, 15.39},  {410.4, 256.5, 15.39},
            {102.6, 256.5, 15.39}};
}

}  // namespace mh::uav
