// The AVX2 build of the pack kernels (see kernels_avx2.hpp). Every standard
// header is included before the target pragma, so that only this folder's
// inline functions (in namespace mh::cec2022::avx2) are compiled for AVX2.
#include <array>
#include <bit>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <vector>

#include "cec2022/instance.hpp"
#include "cec2022/kernels_avx2.hpp"

#ifdef MHBENCH_CEC2022_HAVE_AVX2

namespace mh::cec2022::avx2 {
bool supported() { return __builtin_cpu_supports("avx2"); }
}  // namespace mh::cec2022::avx2

#pragma GCC push_options
#pragma GCC target("avx2")
#define MHBENCH_CEC2022_ISA isa_avx2
#define MHBENCH_CEC2022_LANES 4
#include "cec2022/functions.hpp"

namespace mh::cec2022::avx2 {
std::size_t evaluate_packs(const detail::Instance& d, const double* xs, std::size_t count, double* out) {
    return isa_avx2::kernel::evaluate_packs(d, xs, count, out);
}
}  // namespace mh::cec2022::avx2
#pragma GCC pop_options

#endif
