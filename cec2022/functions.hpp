// The CEC2022 functions as templates over the lane type V: `double` for one
// point, vm::Pack for kLanes points at once (coordinate j of the lanes in
// x[j]). Both instantiations run the same operations in the same order, so
// they give identical bits. The order of operations follows the official C
// code (cec22_test_func.cpp) wherever that changes rounding noticeably; the
// three places where the official code differs from the technical report are
// reproduced and marked QUIRK.
#pragma once

#include <array>
#include <cstddef>
#include <vector>

#include "cec2022/instance.hpp"
#include "cec2022/vecmath.hpp"

namespace mh::cec2022::inline MHBENCH_CEC2022_ISA::kernel {

using ::mh::cec2022::detail::Instance;
using ::mh::cec2022::detail::kMaxComponents;
using ::mh::cec2022::detail::kMaxDim;

inline constexpr double kPi = 3.1415926535897932384626433832795029;
inline constexpr double kE = 2.7182818284590452353602874713526625;

using vm::sel;
using vm::splat;

// z = M ((x - o) * rate), with the sum over j in the official order. Rows in
// blocks of four so that four independent sums are in flight. Returns
// |x - o|^2 (the compositions' weights need it; unused, it is optimised away).
template <class V>
inline V shift_rotate(const V* x, const double* o, const double* m, double rate, int n, V* z) {
    V y[kMaxDim];
    V d2 = splat<V>(0.0);
    for (int j = 0; j < n; ++j) {
        const V t = x[j] - o[j];
        d2 = d2 + t * t;
        y[j] = t * rate;
    }
    int i = 0;
    for (; i + 4 <= n; i += 4) {
        const double* m0 = m + i * n;
        V a0 = y[0] * m0[0], a1 = y[0] * m0[n], a2 = y[0] * m0[2 * n], a3 = y[0] * m0[3 * n];
        for (int j = 1; j < n; ++j) {
            a0 = a0 + y[j] * m0[j];
            a1 = a1 + y[j] * m0[n + j];
            a2 = a2 + y[j] * m0[2 * n + j];
            a3 = a3 + y[j] * m0[3 * n + j];
        }
        z[i] = a0;
        z[i + 1] = a1;
        z[i + 2] = a2;
        z[i + 3] = a3;
    }
    for (; i < n; ++i) {
        const double* mi = m + i * n;
        V a = y[0] * mi[0];
        for (int j = 1; j < n; ++j) a = a + y[j] * mi[j];
        z[i] = a;
    }
    return d2;
}

// z = (x - o) * rate, and optionally the squared distance |x - o|^2.
template <class V>
inline V shift_scale(const V* x, const double* o, double rate, int n, V* z) {
    V d2 = splat<V>(0.0);
    for (int j = 0; j < n; ++j) {
        const V t = x[j] - o[j];
        d2 = d2 + t * t;
        z[j] = t * rate;
    }
    return d2;
}

// ---- basic functions on an already shifted, rotated and scaled z ----

template <class V> inline V zakharov(const V* z, int n) {
    V s1 = splat<V>(0.0), s2 = splat<V>(0.0);
    for (int i = 0; i < n; ++i) {
        s1 = s1 + z[i] * z[i];
        s2 = s2 + (0.5 * (i + 1)) * z[i];
    }
    const V q = s2 * s2;
    return s1 + q + q * q;
}

template <class V> inline V rosenbrock(const V* z, int n) {  // z scaled by 2.048/100
    V f = splat<V>(0.0);
    V zi = z[0] + 1.0;
    for (int i = 0; i < n - 1; ++i) {
        const V zn = z[i + 1] + 1.0;
        const V t1 = zi * zi - zn;
        const V t2 = zi - 1.0;
        f = f + (100.0 * t1 * t1 + t2 * t2);
        zi = zn;
    }
    return f;
}

template <class V> inline V rastrigin(const V* z, int n) {  // z scaled by 5.12/100
    V f = splat<V>(0.0);
    for (int i = 0; i < n; ++i) f = f + ((z[i] * z[i] - 10.0 * vm::cos_abs((2.0 * kPi) * z[i])) + 10.0);
    return f;
}

template <class V> inline V levy(const V* z, int n) {
    auto sq = [](V a) { return a * a; };
    const V w0 = 1.0 + z[0] / 4.0;
    const V wl = 1.0 + z[n - 1] / 4.0;
    const V term1 = vm::sin2(kPi * w0);
    const V term3 = sq(wl - 1.0) * (1.0 + vm::sin2(2.0 * kPi * wl));
    V sum = splat<V>(0.0);
    for (int i = 0; i < n - 1; ++i) {
        const V wi = 1.0 + z[i] / 4.0;
        sum = sum + sq(wi - 1.0) * (1.0 + 10.0 * vm::sin2(kPi * wi + 1.0));
    }
    return term1 + sum + term3;
}

// Schaffer F7 on the vector it is handed (see the QUIRK notes at the callers).
template <class V> inline V schaffer_f7(const V* y, int n) {
    V f = splat<V>(0.0);
    for (int i = 0; i < n - 1; ++i) {
        const V s = vm::sqrt(y[i] * y[i] + y[i + 1] * y[i + 1]);
        const V t2 = vm::sin2(50.0 * vm::pow_pos(s, 0.2));
        const V r = vm::sqrt(s);
        f = f + (r + r * t2);
    }
    return f * f / static_cast<double>(n - 1) / static_cast<double>(n - 1);
}

template <class V> inline V bent_cigar(const V* z, int n) {
    V f = z[0] * z[0];
    for (int i = 1; i < n; ++i) f = f + 1e6 * z[i] * z[i];
    return f;
}

template <class V> inline V discus(const V* z, int n) {
    V f = 1e6 * z[0] * z[0];
    for (int i = 1; i < n; ++i) f = f + z[i] * z[i];
    return f;
}

template <class V> inline V ellips(const V* z, int n, const double* coef) {
    V f = splat<V>(0.0);
    for (int i = 0; i < n; ++i) f = f + coef[i] * z[i] * z[i];
    return f;
}

template <class V> inline V hgbat(const V* zin, int n) {  // zin scaled by 5/100
    V r2 = splat<V>(0.0), sz = splat<V>(0.0);
    for (int i = 0; i < n; ++i) {
        const V z = zin[i] - 1.0;
        r2 = r2 + z * z;
        sz = sz + z;
    }
    return vm::sqrt(vm::abs(r2 * r2 - sz * sz)) + (0.5 * r2 + sz) / static_cast<double>(n) + 0.5;
}

template <class V> inline V happycat(const V* zin, int n) {  // zin scaled by 5/100
    V r2 = splat<V>(0.0), sz = splat<V>(0.0);
    for (int i = 0; i < n; ++i) {
        const V z = zin[i] - 1.0;
        r2 = r2 + z * z;
        sz = sz + z;
    }
    // |r2 - n|^(1/4) as two square roots.
    return vm::sqrt(vm::sqrt(vm::abs(r2 - static_cast<double>(n)))) + (0.5 * r2 + sz) / static_cast<double>(n) + 0.5;
}

template <class V> inline V ackley(const V* z, int n) {
    V s1 = splat<V>(0.0), s2 = splat<V>(0.0);
    for (int i = 0; i < n; ++i) {
        s1 = s1 + z[i] * z[i];
        s2 = s2 + vm::cos_abs((2.0 * kPi) * z[i]);
    }
    s1 = -0.2 * vm::sqrt(s1 / static_cast<double>(n));
    s2 = s2 / static_cast<double>(n);
    return kE - 20.0 * vm::exp(s1) - vm::exp(s2) + 20.0;
}

template <class V> inline V griewank(const V* z, int n, const double* div) {  // z scaled by 600/100
    V s = splat<V>(0.0), p = splat<V>(1.0);
    for (int i = 0; i < n; ++i) {
        s = s + z[i] * z[i];
        p = p * vm::cos_abs(z[i] / div[i]);
    }
    return 1.0 + s / 4000.0 - p;
}

template <class V> inline V schwefel(const V* zin, int n) {  // zin scaled by 1000/100
    V f = splat<V>(0.0);
    for (int i = 0; i < n; ++i) {
        const V z = zin[i] + 4.209687462275036e+002;
        const auto hi = z > 500.0;
        const auto lo = z < -500.0;
        const V m = vm::fmod_pos(vm::abs(z), 500.0);  // fmod(|z|, 500): the official fmod(z, 500) when z > 500
        const V a = 500.0 - m;
        const V arg = sel(hi || lo, a, vm::abs(z));
        const V mult = sel(hi, a, sel(lo, m - 500.0, z));
        f = f - mult * vm::sin(vm::sqrt(arg));
        const V tmp = sel(hi, (z - 500.0) / 100.0, sel(lo, (z + 500.0) / 100.0, splat<V>(0.0)));
        f = sel(hi || lo, f + tmp * tmp / static_cast<double>(n), f);
    }
    return f + 4.189828872724338e+002 * n;
}

template <class V> inline V grie_rosen(const V* zin, int n) {  // zin scaled by 5/100
    auto term = [](V a, V b) {
        const V t1 = a * a - b;
        const V t2 = a - 1.0;
        const V t = 100.0 * t1 * t1 + t2 * t2;
        return (t * t) / 4000.0 - vm::cos_abs(t) + 1.0;
    };
    V f = splat<V>(0.0);
    const V z0 = zin[0] + 1.0;
    V zi = z0;
    for (int i = 0; i < n - 1; ++i) {
        const V zn = zin[i + 1] + 1.0;
        f = f + term(zi, zn);
        zi = zn;
    }
    return f + term(zi, z0);
}

template <class V> inline V escaffer6(const V* z, int n) {
    auto term = [](V a, V b) {
        const V s = a * a + b * b;
        const V t1 = vm::sin2(vm::sqrt(s));
        const V t2 = 1.0 + 0.001 * s;
        return 0.5 + (t1 - 0.5) / (t2 * t2);
    };
    V f = splat<V>(0.0);
    for (int i = 0; i < n - 1; ++i) f = f + term(z[i], z[i + 1]);
    return f + term(z[n - 1], z[0]);
}

// Katsuura with the product of the D powers taken as one exp of a sum of logs.
template <class V> inline V katsuura(const V* zin, int n, double expo, double scale) {
    V logsum = splat<V>(0.0);
    for (int i = 0; i < n; ++i) {
        const V z = zin[i];
        V temp = splat<V>(0.0);
        double p = 1.0;
        for (int j = 1; j <= 32; ++j) {
            p *= 2.0;
            const V t = p * z;
            temp = temp + vm::abs(t - vm::floor(t + 0.5)) / p;
        }
        logsum = logsum + vm::log(1.0 + (i + 1) * temp);
    }
    return vm::exp(logsum * expo) * scale - scale;
}

template <class V> inline void scaled(const V* y, double rate, int n, V* z) {
    for (int i = 0; i < n; ++i) z[i] = y[i] * rate;
}

// ---- the composition weights (official cf_cal) ----
template <class V, std::size_t K>
inline V compose(const Instance& d, const V (&dist2)[K], V (&fit)[K], const std::array<double, K>& bias) {
    V w[K];
    V wmax = splat<V>(0.0);
    for (std::size_t k = 0; k < K; ++k) {
        fit[k] = fit[k] + bias[k];
        const V wk = vm::sqrt(1.0 / dist2[k]) * vm::exp(dist2[k] * d.cf_expcoef[k]);
        w[k] = sel(dist2[k] != 0.0, wk, splat<V>(1.0e99));
        wmax = sel(w[k] > wmax, w[k], wmax);
    }
    V wsum = splat<V>(0.0);
    for (std::size_t k = 0; k < K; ++k) wsum = wsum + w[k];
    const auto none = wmax == 0.0;
    wsum = sel(none, splat<V>(static_cast<double>(K)), wsum);
    V f = splat<V>(0.0);
    for (std::size_t k = 0; k < K; ++k) f = f + sel(none, splat<V>(1.0), w[k]) / wsum * fit[k];
    return f;
}

// ---- the twelve functions, bias included ----
template <class V> inline V evaluate(const Instance& d, const V* x) {
    const int n = d.dim;
    if (n < 2 || n > kMaxDim) __builtin_unreachable();  // checked at construction
    const double* o = d.shift.data();
    const double* m = d.matrix.data();
    V z[kMaxDim];
    switch (d.function) {
        case 1: {
            if (d.zakharov_fast) {
                V s1 = splat<V>(0.0), s2 = splat<V>(0.0);
                for (int j = 0; j < n; ++j) {
                    const V t = x[j] - o[j];
                    s1 = s1 + t * t;
                    s2 = s2 + d.zakharov_w[static_cast<std::size_t>(j)] * t;
                }
                const V q = s2 * s2;
                return s1 + q + q * q + 300.0;
            }
            shift_rotate(x, o, m, 1.0, n, z);
            return zakharov(z, n) + 300.0;
        }
        case 2:
            shift_rotate(x, o, m, 2.048 / 100.0, n, z);
            return rosenbrock(z, n) + 400.0;
        case 3:
            // QUIRK 1: the official schaffer_F7_func rotates into z but then reads y,
            // the shifted vector before rotation (scale 1.0): the rotation is dead code.
            for (int j = 0; j < n; ++j) z[j] = (x[j] - o[j]) * 1.0;
            return schaffer_f7(z, n) + 600.0;
        case 4:
            // QUIRK 2: the official step_rastrigin_func rounds y before sr_func, which then
            // overwrites y: no step is left, the function is shifted-rotated Rastrigin.
            shift_rotate(x, o, m, 5.12 / 100.0, n, z);
            return rastrigin(z, n) + 800.0;
        case 5:
            shift_rotate(x, o, m, 1.0, n, z);
            return levy(z, n) + 900.0;
        case 6: {  // hf02: Bent Cigar, HGBat, Rastrigin on the shuffled rotated vector
            V y[kMaxDim], t[kMaxDim];
            shift_rotate(x, o, m, 1.0, n, y);  // rows already permuted: y = z[S - 1]
            const int* s = d.seg_start.data();
            const int* l = d.seg_len.data();
            V f = bent_cigar(y + s[0], l[0]);
            scaled(y + s[1], 5.0 / 100.0, l[1], t);
            f = f + hgbat(t, l[1]);
            scaled(y + s[2], 5.12 / 100.0, l[2], t);
            return f + rastrigin(t, l[2]) + 1800.0;
        }
        case 7: {  // hf10: HGBat, Katsuura, Ackley, Rastrigin, Schwefel, Schaffer F7
            V y[kMaxDim], t[kMaxDim];
            shift_rotate(x, o, m, 1.0, n, y);
            const int* s = d.seg_start.data();
            const int* l = d.seg_len.data();
            scaled(y + s[0], 5.0 / 100.0, l[0], t);
            V f = hgbat(t, l[0]);
            scaled(y + s[1], 5.0 / 100.0, l[1], t);
            f = f + katsuura(t, l[1], d.katsuura_exp[1], d.katsuura_scale[1]);
            f = f + ackley(y + s[2], l[2]);
            scaled(y + s[3], 5.12 / 100.0, l[3], t);
            f = f + rastrigin(t, l[3]);
            scaled(y + s[4], 1000.0 / 100.0, l[4], t);
            f = f + schwefel(t, l[4]);
            // QUIRK 3: the official schaffer_F7_func reads the global y, i.e. the first
            // l[5] entries of the shuffled vector, unscaled, not its own segment.
            f = f + schaffer_f7(y, l[5]);
            return f + 2000.0;
        }
        case 8: {  // hf06: Katsuura, HappyCat, Griewank-Rosenbrock, Schwefel, Ackley
            V y[kMaxDim], t[kMaxDim];
            shift_rotate(x, o, m, 1.0, n, y);
            const int* s = d.seg_start.data();
            const int* l = d.seg_len.data();
            scaled(y + s[0], 5.0 / 100.0, l[0], t);
            V f = katsuura(t, l[0], d.katsuura_exp[0], d.katsuura_scale[0]);
            scaled(y + s[1], 5.0 / 100.0, l[1], t);
            f = f + happycat(t, l[1]);
            scaled(y + s[2], 5.0 / 100.0, l[2], t);
            f = f + grie_rosen(t, l[2]);
            scaled(y + s[3], 1000.0 / 100.0, l[3], t);
            f = f + schwefel(t, l[3]);
            f = f + ackley(y + s[4], l[4]);
            return f + 2200.0;
        }
        case 9: {  // cf01
            const int dd = n * n;
            V d2[5], fit[5];
            d2[0] = shift_rotate(x, o, m, 2.048 / 100.0, n, z);
            fit[0] = 10000.0 * rosenbrock(z, n) / 1e+4;
            d2[1] = shift_rotate(x, o + n, m + dd, 1.0, n, z);
            fit[1] = 10000.0 * ellips(z, n, d.ellips_coef.data()) / 1e+10;
            d2[2] = shift_rotate(x, o + 2 * n, m + 2 * dd, 1.0, n, z);
            fit[2] = 10000.0 * bent_cigar(z, n) / 1e+30;
            d2[3] = shift_rotate(x, o + 3 * n, m + 3 * dd, 1.0, n, z);
            fit[3] = 10000.0 * discus(z, n) / 1e+10;
            d2[4] = shift_scale(x, o + 4 * n, 1.0, n, z);
            fit[4] = 10000.0 * ellips(z, n, d.ellips_coef.data()) / 1e+10;
            return compose(d, d2, fit, std::array<double, 5>{0, 200, 300, 100, 400}) + 2300.0;
        }
        case 10: {  // cf02
            const int dd = n * n;
            V d2[3], fit[3];
            d2[0] = shift_scale(x, o, 1000.0 / 100.0, n, z);
            fit[0] = schwefel(z, n);
            d2[1] = shift_rotate(x, o + n, m + dd, 5.12 / 100.0, n, z);
            fit[1] = rastrigin(z, n);
            d2[2] = shift_rotate(x, o + 2 * n, m + 2 * dd, 5.0 / 100.0, n, z);
            fit[2] = hgbat(z, n);
            return compose(d, d2, fit, std::array<double, 3>{0, 200, 100}) + 2400.0;
        }
        case 11: {  // cf06
            const int dd = n * n;
            V d2[5], fit[5];
            d2[0] = shift_rotate(x, o, m, 1.0, n, z);
            fit[0] = 10000.0 * escaffer6(z, n) / 2e+7;
            d2[1] = shift_rotate(x, o + n, m + dd, 1000.0 / 100.0, n, z);
            fit[1] = schwefel(z, n);
            d2[2] = shift_rotate(x, o + 2 * n, m + 2 * dd, 600.0 / 100.0, n, z);
            fit[2] = 1000.0 * griewank(z, n, d.griewank_div.data()) / 100.0;
            d2[3] = shift_rotate(x, o + 3 * n, m + 3 * dd, 2.048 / 100.0, n, z);
            fit[3] = rosenbrock(z, n);
            d2[4] = shift_rotate(x, o + 4 * n, m + 4 * dd, 5.12 / 100.0, n, z);
            fit[4] = 10000.0 * rastrigin(z, n) / 1e+3;
            return compose(d, d2, fit, std::array<double, 5>{0, 200, 300, 400, 200}) + 2600.0;
        }
        case 12: {  // cf07
            const int dd = n * n;
            V d2[6], fit[6];
            d2[0] = shift_rotate(x, o, m, 5.0 / 100.0, n, z);
            fit[0] = 10000.0 * hgbat(z, n) / 1000.0;
            d2[1] = shift_rotate(x, o + n, m + dd, 5.12 / 100.0, n, z);
            fit[1] = 10000.0 * rastrigin(z, n) / 1e+3;
            d2[2] = shift_rotate(x, o + 2 * n, m + 2 * dd, 1000.0 / 100.0, n, z);
            fit[2] = 10000.0 * schwefel(z, n) / 4e+3;
            d2[3] = shift_rotate(x, o + 3 * n, m + 3 * dd, 1.0, n, z);
            fit[3] = 10000.0 * bent_cigar(z, n) / 1e+30;
            d2[4] = shift_rotate(x, o + 4 * n, m + 4 * dd, 1.0, n, z);
            fit[4] = 10000.0 * ellips(z, n, d.ellips_coef.data()) / 1e+10;
            d2[5] = shift_rotate(x, o + 5 * n, m + 5 * dd, 1.0, n, z);
            fit[5] = 10000.0 * escaffer6(z, n) / 2e+7;
            return compose(d, d2, fit, std::array<double, 6>{0, 300, 500, 100, 400, 200}) + 2700.0;
        }
        default:
            return splat<V>(NAN);
    }
}

// Evaluates the first count - count % kLanes points of xs (row-major) in
// packs; returns how many it did.
inline std::size_t evaluate_packs(const Instance& d, const double* xs, std::size_t count, double* out) {
    constexpr auto L = static_cast<std::size_t>(vm::kLanes);
    const auto n = static_cast<std::size_t>(d.dim);
    std::size_t i = 0;
    for (; i + L <= count; i += L) {
        vm::Pack x[kMaxDim];
        const double* p = xs + i * n;
        for (std::size_t j = 0; j < n; ++j)
            for (std::size_t l = 0; l < L; ++l) x[j][l] = p[l * n + j];
        const vm::Pack f = evaluate<vm::Pack>(d, x);
        for (std::size_t l = 0; l < L; ++l) out[i + l] = f[l];
    }
    return i;
}

}  // namespace mh::cec2022::MHBENCH_CEC2022_ISA::kernel
