// The elementary functions of cec2022/vecmath.hpp against libm, and the pack
// versions against the scalar ones bit for bit.
#include <gtest/gtest.h>

#include <bit>
#include <cmath>
#include <cstdint>
#include <limits>

#include "cec2022/vecmath.hpp"
#include "optimizers/rng.hpp"

namespace {

namespace vm = mh::cec2022::vm;
constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// |a - b| in units of the last place of b.
double ulps(double a, double b) {
    if (a == b || (std::isnan(a) && std::isnan(b))) return 0;
    const double u = std::fabs(std::nextafter(b, INFINITY) - b);
    return std::fabs(a - b) / std::fmax(u, 0x1p-1074);
}

TEST(Cec2022Math, ExpLogWithinTwoUlps) {
    mh::Rng rng(1);
    double worst_exp = 0, worst_log = 0;
    for (int i = 0; i < 200000; ++i) {
        const double x = rng.uniform(-745, 709.7);
        worst_exp = std::fmax(worst_exp, ulps(vm::exp(x), std::exp(x)));
        const double y = std::exp(rng.uniform(-744, 709));
        worst_log = std::fmax(worst_log, ulps(vm::log(y), std::log(y)));
    }
    EXPECT_LE(worst_exp, 2.0);
    EXPECT_LE(worst_log, 2.0);
}

// Near a zero of the function the error is absolute (in units of 2^-53).
double trig_error(double mine, double ref) {
    return std::fabs(ref) > 1e-3 ? ulps(mine, ref) : std::fabs(mine - ref) / 0x1p-53;
}

TEST(Cec2022Math, SinCosWithinTwoUlpsOrAbsolute1e16) {
    mh::Rng rng(2);
    double worst_sin = 0, worst_cos = 0, worst_sin2 = 0;
    for (int i = 0; i < 200000; ++i) {
        const double x = rng.uniform(-1, 1) * std::pow(10.0, i % 6);
        const double sx = std::sin(x);
        worst_sin = std::fmax(worst_sin, trig_error(vm::sin(x), sx));
        worst_cos = std::fmax(worst_cos, trig_error(vm::cos(x), std::cos(x)));
        // against sin(x)^2 rounded twice, itself up to 1.5 ulp off
        worst_sin2 = std::fmax(worst_sin2, trig_error(vm::sin2(x), sx * sx));
    }
    EXPECT_LE(worst_sin, 2.0);
    EXPECT_LE(worst_cos, 2.0);
    EXPECT_LE(worst_sin2, 4.0);
}

TEST(Cec2022Math, CosAbsWithinTwoUlpOfOneAbsolute) {
    mh::Rng rng(5);
    double worst = 0;
    for (int i = 0; i < 200000; ++i) {
        const double x = rng.uniform(-1, 1) * std::pow(10.0, i % 7);
        worst = std::fmax(worst, std::fabs(vm::cos_abs(x) - std::cos(x)));
    }
    EXPECT_LE(worst, 4.45e-16);  // 2 ulp of 1
    EXPECT_EQ(vm::cos_abs(0.0), 1.0);
    EXPECT_TRUE(std::isnan(vm::cos_abs(kInf)));
}

TEST(Cec2022Math, SpecialValues) {
    EXPECT_EQ(vm::exp(0.0), 1.0);
    EXPECT_EQ(vm::exp(-kInf), 0.0);
    EXPECT_EQ(vm::exp(kInf), kInf);
    EXPECT_EQ(vm::exp(710.0), kInf);
    EXPECT_EQ(vm::exp(-746.0), 0.0);
    EXPECT_EQ(vm::exp(-745.1), std::exp(-745.1));  // the smallest subnormal
    EXPECT_EQ(vm::exp(-720.0), std::exp(-720.0));
    EXPECT_TRUE(std::isnan(vm::exp(kNaN)));
    EXPECT_EQ(vm::log(1.0), 0.0);
    EXPECT_EQ(vm::log(0.0), -kInf);
    EXPECT_EQ(vm::log(kInf), kInf);
    EXPECT_TRUE(std::isnan(vm::log(-1.0)));
    EXPECT_LE(ulps(vm::log(1e-310), std::log(1e-310)), 2.0);
    EXPECT_EQ(vm::pow_pos(0.0, 0.2), 0.0);
    EXPECT_EQ(vm::sin(0.0), 0.0);
    EXPECT_EQ(vm::cos(0.0), 1.0);
    EXPECT_TRUE(std::isnan(vm::sin(kInf)));
}

// The pack versions (the scalar ones are libm's floor and nearbyint).
double pack_floor(double x) { return vm::floor(vm::splat<vm::Pack>(x))[0]; }
double pack_rint(double x) { return vm::rint(vm::splat<vm::Pack>(x))[0]; }
double pack_fmod(double x) { return vm::fmod_pos(vm::splat<vm::Pack>(x), 500.0)[0]; }

TEST(Cec2022Math, FloorAndFmodAreExact) {
    mh::Rng rng(3);
    for (int i = 0; i < 100000; ++i) {
        const double x = rng.uniform(-1, 1) * std::pow(10.0, i % 17);
        EXPECT_EQ(pack_floor(x), std::floor(x)) << x;
        EXPECT_EQ(pack_floor(x + 0.5), std::floor(x + 0.5)) << x;
        EXPECT_EQ(pack_rint(x), std::nearbyint(x)) << x;
        if (std::fabs(x) < 1e14) {
            EXPECT_EQ(pack_fmod(std::fabs(x)), std::fmod(std::fabs(x), 500.0)) << x;
            EXPECT_EQ(vm::fmod_pos(std::fabs(x), 500.0), std::fmod(std::fabs(x), 500.0)) << x;
        }
    }
    for (double x : {0.5, -0.5, 1.5, 2.5, -2.5, 0x1p52, -0x1p52, 0x1p51 + 0.5, -0x1p51 - 1.5, 0x1p60,
                     0.49999999999999994, -0.0, 1e300, -kInf, kInf}) {
        EXPECT_EQ(pack_floor(x), std::floor(x)) << x;
        EXPECT_EQ(pack_rint(x), std::nearbyint(x)) << x;
    }
    EXPECT_TRUE(std::isnan(pack_floor(kNaN)));
    for (double x : {500.0, 1000.0, 999.9999999999999, 1500.0000000000002, 0.0})
        EXPECT_EQ(pack_fmod(x), std::fmod(x, 500.0)) << x;
}

TEST(Cec2022Math, PackLanesEqualScalarBitForBit) {
#ifdef __FP_FAST_FMA
    // This file is not compiled with -ffp-contract=off (cec2022/ is), so with
    // FMA available the two instantiations here may be contracted differently.
    // The library's own single/batch identity is tested in test_cec2022.
    GTEST_SKIP() << "FMA contraction may differ in this test file";
#endif
    mh::Rng rng(4);
    for (int i = 0; i < 20000; ++i) {
        vm::Pack x{};
        for (int l = 0; l < vm::kLanes; ++l) x[l] = rng.uniform(-1, 1) * std::pow(10.0, (i + l) % 7);
        const vm::Pack s2 = vm::sin2(x), ca = vm::cos_abs(x);
        const vm::Pack s = vm::sin(x), c = vm::cos(x), e = vm::exp(x), g = vm::log(vm::abs(x)), f = vm::floor(x);
        for (int l = 0; l < vm::kLanes; ++l) {
            EXPECT_EQ(std::bit_cast<std::uint64_t>(s[l]), std::bit_cast<std::uint64_t>(vm::sin(x[l])));
            EXPECT_EQ(std::bit_cast<std::uint64_t>(c[l]), std::bit_cast<std::uint64_t>(vm::cos(x[l])));
            EXPECT_EQ(std::bit_cast<std::uint64_t>(s2[l]), std::bit_cast<std::uint64_t>(vm::sin2(x[l])));
            EXPECT_EQ(std::bit_cast<std::uint64_t>(ca[l]), std::bit_cast<std::uint64_t>(vm::cos_abs(x[l])));
            EXPECT_EQ(std::bit_cast<std::uint64_t>(e[l]), std::bit_cast<std::uint64_t>(vm::exp(x[l])));
            EXPECT_EQ(std::bit_cast<std::uint64_t>(g[l]), std::bit_cast<std::uint64_t>(vm::log(std::fabs(x[l]))));
            EXPECT_EQ(std::bit_cast<std::uint64_t>(f[l]), std::bit_cast<std::uint64_t>(vm::floor(x[l])));
        }
    }
}

}  // namespace
