// The pack kernels compiled again for AVX2 (4 lanes) and AVX-512 (8 lanes),
// chosen at run time by what the CPU has. The operations are the same IEEE
// ones as in the base build (no FMA: this folder builds with
// -ffp-contract=off; no libm calls), so every value is bit-identical to the
// single-point path whichever kernel runs.
#pragma once

#include <cstddef>

#include "cec2022/instance.hpp"

#if defined(__x86_64__) && !defined(MHBENCH_PORTABLE) && defined(__GNUC__) && !defined(__clang__)
#define MHBENCH_CEC2022_X86_DISPATCH 1
namespace mh::cec2022::x86 {
enum class Isa { base, avx2, avx512 };
Isa best();  // the widest this CPU runs
const char* name(Isa isa);
// kernel::evaluate_packs of each build.
std::size_t evaluate_packs_avx2(const detail::Instance& d, const double* xs, std::size_t count, double* out);
std::size_t evaluate_packs_avx512(const detail::Instance& d, const double* xs, std::size_t count, double* out);
}  // namespace mh::cec2022::x86
#endif
