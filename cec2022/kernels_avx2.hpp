// The pack kernels compiled a second time for AVX2 (4 lanes), chosen at run
// time when the CPU has AVX2 and the build does not already target it. The
// operations are the same IEEE ones as in the base build (no FMA: this folder
// builds with -ffp-contract=off), so the values are bit-identical to the
// single-point path.
#pragma once

#include <cstddef>

#include "cec2022/instance.hpp"

#if defined(__x86_64__) && !defined(__AVX2__) && !defined(MHBENCH_PORTABLE) && defined(__GNUC__) && \
    !defined(__clang__)
#define MHBENCH_CEC2022_HAVE_AVX2 1
namespace mh::cec2022::avx2 {
bool supported();
// kernel::evaluate_packs of the AVX2 build.
std::size_t evaluate_packs(const detail::Instance& d, const double* xs, std::size_t count, double* out);
}  // namespace mh::cec2022::avx2
#endif
