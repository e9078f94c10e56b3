// The generator and its conversions against fixed vectors (uav.md §1.4 and our own).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "optimizers/rng.hpp"

namespace {

TEST(Rng, SplitMix64ConformanceSeed0) {
    mh::Rng r(0);
    EXPECT_EQ(r.next(), 0xE220A8397B1DCDAFULL);
    EXPECT_EQ(r.next(), 0x6E789E6AA1B965F4ULL);
    EXPECT_EQ(r.next(), 0x06C45D188009454FULL);
}

TEST(Rng, UniformConformanceSeed42) {
    mh::Rng r(42);
    EXPECT_EQ(r.uniform(), 0.7415648787718233);
    EXPECT_EQ(r.uniform(), 0.1599103928769201);
    EXPECT_EQ(r.uniform(), 0.27860113025513866);
}

TEST(Rng, ConversionsFollowTheirDefinition) {
    // Each conversion is re-derived from next() of an identical generator.
    mh::Rng a(7), b(7);
    const double u = a.uniform_open();
    EXPECT_EQ(u, (static_cast<double>(b.next() >> 11) + 0.5) * 0x1.0p-53);
    EXPECT_EQ(a.below(10), static_cast<std::size_t>((b.next() >> 11) * 0x1.0p-53 * 10));
    const double n = a.normal();
    const double u1 = (static_cast<double>(b.next() >> 11) + 0.5) * 0x1.0p-53;
    const double u2 = static_cast<double>(b.next() >> 11) * 0x1.0p-53;
    EXPECT_EQ(n, std::sqrt(-2.0 * std::log(u1)) * std::cos(2.0 * mh::Rng::kPi * u2));
    const double c = a.cauchy(0.5, 0.1);
    EXPECT_EQ(c, 0.5 + 0.1 * std::tan(mh::Rng::kPi * (static_cast<double>(b.next() >> 11) * 0x1.0p-53 - 0.5)));
    EXPECT_EQ(a.state(), b.state());
}

TEST(Rng, FixedVectorsOfTheConversions) {
    // Pinned from this implementation (g++ 12, glibc 2.36): they must never
    // change, or every published mhbench result changes with them.
    mh::Rng r(2024);
    EXPECT_EQ(r.uniform(), 0.62276553664610967);
    EXPECT_EQ(r.uniform_open(), 0.097231908487692753);
    EXPECT_EQ(r.below(1000), 298u);
    EXPECT_EQ(r.integer(-5, 5), -4);
    EXPECT_DOUBLE_EQ(r.normal(), -0.57656328449768512);
    EXPECT_DOUBLE_EQ(r.cauchy(0, 1), -2.1826131553781316);
    EXPECT_EQ(r.permutation(8), (std::vector<int>{0, 6, 7, 3, 5, 2, 1, 4}));
}

TEST(Rng, UniformOpenNeverHitsTheEnds) {
    mh::Rng r(1);
    for (int i = 0; i < 100000; ++i) {
        const double u = r.uniform_open();
        ASSERT_GT(u, 0.0);
        ASSERT_LT(u, 1.0);
    }
}

TEST(Rng, IntegerCoversTheRangeUniformly) {
    mh::Rng r(3);
    int counts[7] = {};
    for (int i = 0; i < 70000; ++i) {
        const long long v = r.integer(-3, 3);
        ASSERT_GE(v, -3);
        ASSERT_LE(v, 3);
        ++counts[v + 3];
    }
    for (int c : counts) EXPECT_NEAR(c, 10000, 500);
}

TEST(Rng, NormalMoments) {
    mh::Rng r(11);
    double s = 0, s2 = 0;
    const int n = 200000;
    for (int i = 0; i < n; ++i) {
        const double z = r.normal();
        s += z;
        s2 += z * z;
    }
    EXPECT_NEAR(s / n, 0.0, 0.01);
    EXPECT_NEAR(s2 / n, 1.0, 0.01);
}

TEST(Rng, PermutationIsAPermutation) {
    mh::Rng r(5);
    auto p = r.permutation(50);
    auto sorted = p;
    std::sort(sorted.begin(), sorted.end());
    for (int i = 0; i < 50; ++i) EXPECT_EQ(sorted[static_cast<std::size_t>(i)], i);
    EXPECT_NE(p, sorted);
}

TEST(Rng, DiscardSkipsExactlyThatManyDraws) {
    // discard(k) leaves the generator where k calls of next() would.
    for (std::uint64_t k : {0ULL, 1ULL, 7ULL, 1000ULL}) {
        mh::Rng a(123), b(123);
        for (std::uint64_t q = 0; q < k; ++q) a.next();
        b.discard(k);
        EXPECT_EQ(a.state(), b.state()) << k;
        EXPECT_EQ(a.uniform(), b.uniform()) << k;
    }
}

}  // namespace
