// Elementary functions written once for a scalar `double` and for a pack of
// points (`Pack`, a GCC vector of kLanes doubles), so that the single-point
// and the batch paths of the CEC2022 functions run the same IEEE operations
// in the same order and give the same bits. Only +, -, *, /, sqrt and bit
// manipulation are used (no libm calls), so the compiler vectorises a pack
// without a vector maths library, and -ffp-contract=off (set for this folder)
// keeps it from fusing differently in the two paths.
//
// Accuracy (checked in tests/test_cec2022_math.cpp against libm): 2 ulp
// for exp and log on their whole range, and for sin/cos on |x| < 1e6 (the
// Cody-Waite reduction below is exact for |x| < 2^20 * pi/2); beyond that
// the error grows like ulp(x), i.e. like the conditioning of sin itself.
#pragma once

#include <bit>
#include <cmath>
#include <cstdint>

// Passing a 32-byte vector by value changes the ABI without AVX; these are
// inline functions used inside one translation unit, so that is harmless.
#pragma GCC diagnostic ignored "-Wpsabi"

// Each instruction-set build of these functions lives in its own inline
// namespace (isa_base, isa_avx2, isa_avx512), so that inline functions compiled for different
// targets never merge at link time.
#ifndef MHBENCH_CEC2022_ISA
#define MHBENCH_CEC2022_ISA isa_base
#endif

namespace mh::cec2022::inline MHBENCH_CEC2022_ISA::vm {

// Lanes per pack: the width of the widest vector unit the build targets
// (SSE2: 2 doubles, AVX: 4, AVX-512: 8), so that every pack operation is one instruction.
#ifndef MHBENCH_CEC2022_LANES
#if defined(__AVX512F__)
#define MHBENCH_CEC2022_LANES 8
#elif defined(__AVX__)
#define MHBENCH_CEC2022_LANES 4
#else
#define MHBENCH_CEC2022_LANES 2
#endif
#endif
inline constexpr int kLanes = MHBENCH_CEC2022_LANES;
using Pack = double __attribute__((vector_size(kLanes * sizeof(double))));
using PackU = std::uint64_t __attribute__((vector_size(kLanes * sizeof(double))));

template <class V> struct Bits;
template <> struct Bits<double> { using type = std::uint64_t; };
template <> struct Bits<Pack> { using type = PackU; };
template <class V> using BitsOf = typename Bits<V>::type;

template <class V> inline BitsOf<V> as_bits(V x) { return std::bit_cast<BitsOf<V>>(x); }
template <class V> inline V from_bits(BitsOf<V> u) { return std::bit_cast<V>(u); }
template <class V> inline V splat(double c) { return V{} + c; }

// m ? a : b, lane by lane.
template <class M, class V> inline V sel(M m, V a, V b) { return m ? a : b; }

inline double sqrt(double x) { return std::sqrt(x); }
inline Pack sqrt(Pack x) {
    Pack r = x;
    for (int i = 0; i < kLanes; ++i) r[i] = std::sqrt(x[i]);
    return r;
}

template <class V> inline V abs(V x) { return from_bits<V>(as_bits(x) & 0x7fffffffffffffffULL); }

inline constexpr double kMagic = 0x1.8p52;  // adding it rounds to an integer (|x| < 2^51)

// Round to nearest (ties to even), exact for every double: below 2^52,
// adding 2^52 to |x| leaves no fraction bits; from 2^52 on, x is an integer.
template <class V> inline V rint(V x) {
    const V ax = abs(x);
    const V r = sel(ax < 0x1p52, (ax + 0x1p52) - 0x1p52, ax);
    return from_bits<V>(as_bits(r) | (as_bits(x) & 0x8000000000000000ULL));
}
// floor(x), exact for every double.
template <class V> inline V floor(V x) {
    const V r = rint(x);
    return sel(r > x, r - 1.0, r);
}
// Exact operations give the same bits however they are computed: the scalar
// path may use libm's.
template <> inline double floor<double>(double x) { return std::floor(x); }
template <> inline double rint<double>(double x) { return std::nearbyint(x); }

// fmod(x, m) for m > 0 an integer below 2^20 and |x| < 2^50 (exact there).
template <class V> inline V fmod_pos(V x, double m) {
    const V ax = abs(x);
    V r = ax - floor(ax / m) * m;   // exact once the quotient is right
    r = sel(r < 0.0, r + m, r);
    r = sel(r >= m, r - m, r);
    return from_bits<V>(as_bits(r) | (as_bits(x) & 0x8000000000000000ULL));
}

// e^x, correctly scaled into the subnormal range, 0 below, inf above.
template <class V> inline V exp(V x) {
    constexpr double kLog2e = 1.4426950408889634;
    constexpr double kLn2Hi = 0x1.62e42fee00000p-1;  // 32 bits: k * kLn2Hi is exact
    constexpr double kLn2Lo = 1.9082149292705877e-10;
    x = sel(x < -746.0, splat<V>(-746.0), x);
    x = sel(x > 710.0, splat<V>(710.0), x);
    const V t = x * kLog2e + kMagic;
    const V k = t - kMagic;
    const V r = (x - k * kLn2Hi) - k * kLn2Lo;  // |r| <= ln2/2
    // e^r = 1 + r + r^2 g(r), g a degree-9 polynomial fitted (Chebyshev, in
    // 40-digit arithmetic) on [-ln2/2, ln2/2]: relative error below 2e-17.
    V g = splat<V>(2.5100375832561234e-08);
    g = g * r + 2.7620075879983367e-07;
    g = g * r + 2.7557268480310024e-06;
    g = g * r + 2.4801521322368692e-05;
    g = g * r + 0.00019841269863040545;
    g = g * r + 0.0013888888917196719;
    g = g * r + 0.008333333333330065;
    g = g * r + 0.041666666666624164;
    g = g * r + 0.16666666666666669;
    g = g * r + 0.5000000000000001;
    const V p = 1.0 + (r + (r * r) * g);
    // 2^k as 2^(k + adj) * 2^-adj so that both factors are normal numbers.
    const V adj = sel(k < -1000.0, splat<V>(1000.0), sel(k > 1000.0, splat<V>(-1000.0), splat<V>(0.0)));
    const V post = sel(k < -1000.0, splat<V>(0x1p-1000), sel(k > 1000.0, splat<V>(0x1p1000), splat<V>(1.0)));
    const auto ki = as_bits((k + adj) + kMagic) - as_bits(kMagic);  // integer k + adj, two's complement
    const V scale = from_bits<V>((ki + 1023) << 52);
    return (p * scale) * post;
}

// Natural logarithm: -inf at 0, NaN below, inf at inf.
template <class V> inline V log(V x) {
    constexpr double kLn2Hi = 0x1.62e42fee00000p-1;
    constexpr double kLn2Lo = 1.9082149292705877e-10;
    const auto tiny = x < 0x1p-1022;
    const V xs = sel(tiny, x * 0x1p54, x);
    const auto u = as_bits(xs);
    const V e_raw = from_bits<V>((u >> 52) | as_bits(0x1p52)) - 0x1p52;  // biased exponent, 0..2047
    V m = from_bits<V>((u & 0x000fffffffffffffULL) | 0x3ff0000000000000ULL);  // [1, 2)
    V e = e_raw - sel(tiny, splat<V>(1023.0 + 54.0), splat<V>(1023.0));
    const auto big = m > 1.4142135623730951;
    m = sel(big, m * 0.5, m);
    e = sel(big, e + 1.0, e);
    const V f = (m - 1.0) / (m + 1.0);  // |f| <= 0.1716
    const V s = f * f;
    // log(m) = 2 atanh(f) = 2f + f s g(s), g a degree-6 polynomial fitted on
    // [0, 0.0295]: relative error below 5e-18.
    V p = splat<V>(0.14616449685043406);
    p = p * s + 0.15331721600556042;
    p = p * s + 0.18182889125261723;
    p = p * s + 0.2222221113479508;
    p = p * s + 0.28571428625975487;
    p = p * s + 0.39999999999899505;
    p = p * s + 0.666666666666667;
    const V lm = f * 2.0 + f * s * p;
    V r = e * kLn2Hi + (lm + e * kLn2Lo);
    r = sel(x == 0.0, splat<V>(-HUGE_VAL), r);
    r = sel(x < 0.0, splat<V>(NAN), r);
    r = sel(x == HUGE_VAL, splat<V>(HUGE_VAL), r);
    r = sel(x != x, x, r);
    return r;
}

// b^e for b >= 0 (0^e = 0 for e > 0).
template <class V> inline V pow_pos(V b, double e) {
    return sel(b == 0.0, splat<V>(0.0), exp(log(b) * e));
}

namespace detail {
// sin and cos of r, |r| <= pi/4: sin r = r + r s g(s), cos r = 1 - s h(s),
// s = r^2, g and h polynomials fitted on [0, (pi/4)^2] (errors below 3e-17).
template <class V> inline V sin_poly(V r) {
    const V s = r * r;
    V p = splat<V>(1.5918129294866608e-10);
    p = p * s - 2.5051131845003624e-08;
    p = p * s + 2.755731610255244e-06;
    p = p * s - 0.00019841269836758574;
    p = p * s + 0.008333333333330948;
    p = p * s - 0.16666666666666666;
    return r + r * s * p;
}
template <class V> inline V cos_poly(V r) {
    const V s = r * r;
    V p = splat<V>(1.1367998654022494e-11);
    p = p * s - 2.0875886738047052e-09;
    p = p * s + 2.7557315566341895e-07;
    p = p * s - 2.480158729369346e-05;
    p = p * s + 0.0013888888888880775;
    p = p * s - 0.04166666666666664;
    p = p * s + 0.5;
    return 1.0 - s * p;
}
// x = q * pi/2 + r; returns r, q (mod 2^64) through `q`.
template <class V> inline V reduce(V x, BitsOf<V>& q) {
    constexpr double kTwoOverPi = 0.6366197723675814;
    constexpr double kP1 = 0x1.921fb54400000p+0;  // pi/2 in three 33-bit pieces
    constexpr double kP2 = 0x1.0b4611a600000p-34;
    constexpr double kP3 = 0x1.3198a2e000000p-69;
    constexpr double kP4 = 8.4784276603689e-32;
    const V t = x * kTwoOverPi + kMagic;
    const V k = t - kMagic;
    q = as_bits(t) - as_bits(kMagic);
    return (((x - k * kP1) - k * kP2) - k * kP3) - k * kP4;
}
}  // namespace detail

template <class V> inline V sin(V x) {
    BitsOf<V> q;
    const V r = detail::reduce(x, q);
    const V s = detail::sin_poly(r), c = detail::cos_poly(r);
    const V v = sel((q & 1) != 0, c, s);
    return from_bits<V>(as_bits(v) ^ ((q & 2) << 62));
}

template <class V> inline V cos(V x) {
    BitsOf<V> q;
    const V r = detail::reduce(x, q);
    const V s = detail::sin_poly(r), c = detail::cos_poly(r);
    const V v = sel((q & 1) != 0, s, c);
    return from_bits<V>(as_bits(v) ^ (((q + 1) & 2) << 62));
}

// cos(x) to an absolute error below 4.4e-16, 2 ulp of 1 (not relative: near the zeros of
// cos the relative error grows), with one polynomial: x = k pi + r, |r| <= pi/2,
// cos x = (-1)^k (1 - s h(s)), s = r^2, h fitted on [0, (pi/2)^2]. Used where
// cos enters a sum (Rastrigin, Ackley, Griewank-Rosenbrock) or a product
// that is compared with 1 (Griewank).
template <class V> inline V cos_abs(V x) {
    constexpr double kOneOverPi = 0.3183098861837907;
    constexpr double kP1 = 2 * 0x1.921fb54400000p+0;  // pi in three 33-bit pieces and a rest
    constexpr double kP2 = 2 * 0x1.0b4611a600000p-34;
    constexpr double kP3 = 2 * 0x1.3198a2e000000p-69;
    constexpr double kP4 = 2 * 8.4784276603689e-32;
    const V t = x * kOneOverPi + kMagic;
    const V k = t - kMagic;
    const auto q = as_bits(t) - as_bits(kMagic);
    const V r = (((x - k * kP1) - k * kP2) - k * kP3) - k * kP4;
    const V s = r * r;
    V p = splat<V>(1.5169166967261124e-16);
    p = p * s - 4.777404889695354e-14;
    p = p * s + 1.147069401087498e-11;
    p = p * s - 2.0876756238770223e-09;
    p = p * s + 2.7557319217593045e-07;
    p = p * s - 2.4801587301556646e-05;
    p = p * s + 0.0013888888888888816;
    p = p * s - 0.041666666666666664;
    p = p * s + 0.5;
    const V c = 1.0 - s * p;
    return from_bits<V>(as_bits(c) ^ ((q & 1) << 63));
}

// sin(x)^2 with one polynomial: sin^2 r or cos^2 r = 1 - sin^2 r by quadrant.
template <class V> inline V sin2(V x) {
    BitsOf<V> q;
    const V r = detail::reduce(x, q);
    const V s = detail::sin_poly(r);
    const V s2 = s * s;
    return sel((q & 1) != 0, 1.0 - s2, s2);
}

}  // namespace mh::cec2022::MHBENCH_CEC2022_ISA::vm
