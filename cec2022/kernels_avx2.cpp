// The avx2 build of the pack kernels (see kernels_x86.hpp). Every standard
// header is included before the target pragma, so that only this folder's
// inline functions (in their own namespace isa_avx2) are compiled for it.
#include <array>
#include <bit>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <vector>

#include "cec2022/instance.hpp"
#include "cec2022/kernels_x86.hpp"

#ifdef MHBENCH_CEC2022_X86_DISPATCH

#pragma GCC push_options
#pragma GCC target("avx2")
#undef MHBENCH_CEC2022_LANES
#define MHBENCH_CEC2022_ISA isa_avx2
#define MHBENCH_CEC2022_LANES 4
#include "cec2022/functions.hpp"

namespace mh::cec2022::x86 {
std::size_t evaluate_packs_avx2(const detail::Instance& d, const double* xs, std::size_t count, double* out) {
    return isa_avx2::kernel::evaluate_packs(d, xs, count, out);
}
}  // namespace mh::cec2022::x86
#pragma GCC pop_options

#endif
