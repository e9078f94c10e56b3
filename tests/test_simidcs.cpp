// SiMIDCS (../shared/specs/algorithms/SiMIDCS.md): the Halton-RR2 start, the
// role split, the k_t schedule, the attraction-repulsion term, the Linnik
// step, the evaluation accounting and the sanity numbers of section 8.2.
#include <gtest/gtest.h>

#include <algorithm>
#include <bit>
#include <cstdint>
#include <cmath>
#include <set>
#include <vector>

#include "optimizers/attraction_repulsion.hpp"
#include "optimizers/dcs_common.hpp"
#include "optimizers/halton.hpp"
#include "optimizers/linnik.hpp"
#include "optimizers/simidcs.hpp"
#include "tests/support/spheres.hpp"
#include "tests/support/test_problems.hpp"

namespace {

using mh::test::Sphere;

struct Recorder final : mh::EvalObserver {
    std::vector<double> points;
    std::size_t keep = 0;  // points to keep
    void on_evaluation(long long, std::span<const double> x, double) override {
        if (points.size() < keep) points.insert(points.end(), x.begin(), x.end());
    }
};

mh::Params params(const std::map<std::string, std::string>& o = {}) {
    return mh::Params("SiMIDCS", mh::SiMIDCS::info().params, o);
}

double run_best(const mh::Problem& p, long long max_fes, int n, std::uint64_t seed,
                const std::map<std::string, std::string>& o = {}) {
    mh::SiMIDCS opt(params(o));
    mh::EvalContext ctx(p, seed, {.max_fes = max_fes, .population = n});
    mh::run_optimizer(opt, ctx);
    EXPECT_EQ(ctx.used(), max_fes);
    return ctx.best_value();
}

double median_best(const mh::Problem& p, long long max_fes, int n, int seeds,
                   const std::map<std::string, std::string>& o = {}) {
    std::vector<double> v;
    for (int s = 1; s <= seeds; ++s) v.push_back(run_best(p, max_fes, n, static_cast<std::uint64_t>(s), o));
    std::sort(v.begin(), v.end());
    return v[v.size() / 2];
}

// ---- Section 4: Halton with RR2 scrambling --------------------------------

TEST(SiMIDCSHalton, Rr2PermutationsOfTheSpecTable) {
    const std::vector<std::pair<int, std::vector<int>>> table = {
        {2, {0, 1}},
        {3, {0, 2, 1}},
        {5, {0, 4, 2, 1, 3}},
        {7, {0, 4, 2, 6, 1, 5, 3}},
        {11, {0, 8, 4, 2, 10, 6, 1, 9, 5, 3, 7}},
        {13, {0, 8, 4, 12, 2, 10, 6, 1, 9, 5, 3, 11, 7}},
        {17, {0, 16, 8, 4, 12, 2, 10, 6, 14, 1, 9, 5, 13, 3, 11, 7, 15}},
        {19, {0, 16, 8, 4, 12, 2, 18, 10, 6, 14, 1, 17, 9, 5, 13, 3, 11, 7, 15}},
        {23, {0, 16, 8, 4, 20, 12, 2, 18, 10, 6, 22, 14, 1, 17, 9, 5, 21, 13, 3, 19, 11, 7, 15}},
        {29, {0, 16, 8, 24, 4, 20, 12, 28, 2, 18, 10, 26, 6, 22, 14, 1, 17, 9, 25, 5, 21, 13, 3, 19, 11, 27, 7, 23, 15}},
    };
    for (const auto& [b, perm] : table) EXPECT_EQ(mh::halton::rr2_permutation(b), perm) << "base " << b;
    EXPECT_EQ(mh::halton::first_primes(10), (std::vector<int>{2, 3, 5, 7, 11, 13, 17, 19, 23, 29}));
    EXPECT_EQ(mh::halton::first_primes(50).back(), 229);
}

TEST(SiMIDCSHalton, RadicalInverseByHand) {
    // n = 1000 in base 2 is 1111101000: digits a_0.. = 0,0,0,1,0,1,1,1,1,1 (identity permutation).
    const auto p2 = mh::halton::rr2_permutation(2);
    EXPECT_DOUBLE_EQ(mh::halton::scrambled_radical_inverse(1000, 2, p2), 0.0927734375);
    // n = 1000 in base 3 = 1101001 -> digits (lsd first) 1,0,0,1,0,1,1 -> pi_3 = 2,0,0,2,0,2,2.
    const auto p3 = mh::halton::rr2_permutation(3);
    const double expect3 = 2 / 3.0 + 2 / 81.0 + 2 / 729.0 + 2 / 2187.0;
    EXPECT_NEAR(mh::halton::scrambled_radical_inverse(1000, 3, p3), expect3, 1e-15);
    EXPECT_EQ(mh::halton::scrambled_radical_inverse(0, 7, mh::halton::rr2_permutation(7)), 0.0);
}

TEST(SiMIDCSHalton, TestVectorsD3) {
    const auto u = mh::halton::rr2_points(4, 3, 1000, 100);
    const double expect[4][3] = {{0.0927734, 0.6950160, 0.0028800},
                                 {0.6958008, 0.2958390, 0.8268800},
                                 {0.3012695, 0.6497485, 0.4140800},
                                 {0.9086914, 0.7882945, 0.2166400}};
    for (int k = 0; k < 4; ++k)
        for (int j = 0; j < 3; ++j) EXPECT_NEAR(u[static_cast<std::size_t>(k * 3 + j)], expect[k][j], 6e-8) << k << "," << j;
}

const double kD10[4][10] = {
    {0.0927734375, 0.6950160037, 0.00288, 0.4789670970, 0.6731780616, 0.6081019572, 0.6686342357, 0.5108616416,
     0.6308046355, 0.5071958670},
    {0.6958007812, 0.2958390489, 0.82688, 0.4223240317, 0.7956423742, 0.4228493400, 0.1876653776, 0.7900568596,
     0.5091641325, 0.5202755341},
    {0.3012695312, 0.6497485139, 0.41408, 0.8567263640, 0.2419233659, 0.5093309058, 0.7948300427, 0.1557078291,
     0.0913947563, 0.7664110870},
    {0.9348754883, 0.7533404461, 0.747904, 0.4086392575, 0.6645037907, 0.6630720213, 0.0579016056, 0.3876428204,
     0.5283142928, 0.0793800484},
};
const int kD10Rows[4] = {1, 2, 3, 100};

TEST(SiMIDCSHalton, TestVectorsD10) {
    const auto u = mh::halton::rr2_points(100, 10, 1000, 100);
    for (int r = 0; r < 4; ++r)
        for (int j = 0; j < 10; ++j)
            EXPECT_NEAR(u[static_cast<std::size_t>((kD10Rows[r] - 1) * 10 + j)], kD10[r][j], 1e-10)
                << "point " << kD10Rows[r] << " coordinate " << j;
    // MATLAB's defaults (Skip = Leap = 0): the first point is the origin.
    const auto u0 = mh::halton::rr2_points(2, 10, 0, 0);
    for (int j = 0; j < 10; ++j) EXPECT_EQ(u0[static_cast<std::size_t>(j)], 0.0);
}

TEST(SiMIDCSHalton, InitialPopulationIsTheHaltonSetInTheBoxForEverySeed) {
    Sphere p(10, -100, 100);
    std::vector<double> first;
    for (std::uint64_t seed : {1u, 77u}) {
        mh::SiMIDCS opt(params());
        mh::EvalContext ctx(p, seed, {.max_fes = 300, .population = 100});
        Recorder rec;
        rec.keep = 100 * 10;
        ctx.add_observer(&rec);
        mh::run_optimizer(opt, ctx);
        ASSERT_EQ(rec.points.size(), 1000u);
        for (int r = 0; r < 4; ++r)
            for (int j = 0; j < 10; ++j)
                EXPECT_NEAR(rec.points[static_cast<std::size_t>((kD10Rows[r] - 1) * 10 + j)],
                            -100 + 200 * kD10[r][j], 2e-8);
        if (first.empty()) first = rec.points;
        else EXPECT_EQ(rec.points, first);  // identical in every run
    }
    // The uniform reading (item 23) depends on the seed.
    mh::SiMIDCS a(params({{"init", "uniform"}})), b(params({{"init", "uniform"}}));
    mh::EvalContext ca(p, 1, {.max_fes = 100, .population = 100}), cb(p, 2, {.max_fes = 100, .population = 100});
    mh::run_optimizer(a, ca);
    mh::run_optimizer(b, cb);
    EXPECT_NE(ca.best_value(), cb.best_value());
}

// ---- Section 3: roles, k_t, horizon ---------------------------------------

std::array<std::vector<int>, 3> roles(int n, bool literal) {
    std::array<std::vector<int>, 3> r;
    for (int i = 1; i <= n; ++i) r[static_cast<int>(mh::simidcs::role(i, n, literal))].push_back(i);
    return r;
}

std::vector<int> range(int a, int b) {
    std::vector<int> v;
    for (int i = a; i <= b; ++i) v.push_back(i);
    return v;
}

TEST(SiMIDCSSchedule, RoleCounts) {
    using R = mh::simidcs::Role;
    auto r100 = roles(100, false);
    EXPECT_EQ(r100[static_cast<int>(R::High)], range(1, 2));
    EXPECT_EQ(r100[static_cast<int>(R::Average)], range(3, 95));
    EXPECT_EQ(r100[static_cast<int>(R::LowCandidate)], range(96, 100));
    auto r30 = roles(30, false);
    EXPECT_EQ(r30[static_cast<int>(R::High)], range(1, 2));
    EXPECT_EQ(r30[static_cast<int>(R::Average)], range(3, 28));
    EXPECT_EQ(r30[static_cast<int>(R::LowCandidate)], range(29, 30));
    // Literal Eq. 61 (item 9): N = 100 -> H 2, A 3, L 95; N = 30 -> H 2, A 0, L 28.
    auto l100 = roles(100, true);
    EXPECT_EQ(l100[static_cast<int>(R::High)].size(), 2u);
    EXPECT_EQ(l100[static_cast<int>(R::Average)], range(3, 5));
    EXPECT_EQ(l100[static_cast<int>(R::LowCandidate)], range(6, 100));
    auto l30 = roles(30, true);
    EXPECT_EQ(l30[static_cast<int>(R::Average)].size(), 0u);
    EXPECT_EQ(l30[static_cast<int>(R::LowCandidate)], range(3, 30));
    // ngS, the lower end of the r2 pool.
    EXPECT_EQ(mh::dcs::high_count(100), 21);
    EXPECT_EQ(mh::dcs::high_count(30), 6);
}

TEST(SiMIDCSSchedule, NeighbourCountIsTheFloatingPointExpression) {
    // Where floor((1 - t/T) N) + 1 differs from the integer shortcut N - t + 1 (section 3).
    auto differing = [](int n) {
        std::set<int> s;
        for (int t = 1; t <= n; ++t) {
            const int k = mh::simidcs::neighbour_count(t, n, n, false);
            EXPECT_TRUE(k == n - t + 1 || k == n - t) << "t = " << t;
            if (k != n - t + 1) s.insert(t);
        }
        return s;
    };
    EXPECT_EQ(differing(100), (std::set<int>{34, 55, 56, 67, 68, 78, 79, 80, 81, 89, 90, 91, 92, 93}));
    EXPECT_EQ(differing(30), (std::set<int>{23, 24, 25, 26, 27, 28, 29}));
    EXPECT_EQ(mh::simidcs::neighbour_count(1, 100, 100, false), 100);
    EXPECT_EQ(mh::simidcs::neighbour_count(34, 100, 100, false), 66);  // shortcut would say 67
    EXPECT_EQ(mh::simidcs::neighbour_count(100, 100, 100, false), 1);
    // Item 8 (ceil): one less than floor + 1 except where q*N rounds to a value just
    // above an integer (t = 99: (1 - 0.99)*100 = 1.0000000000000009 -> 2); 0 at t = T clamps to 1.
    for (int t = 1; t <= 100; ++t) {
        const int kc = mh::simidcs::neighbour_count(t, 100, 100, true);
        const int kf = mh::simidcs::neighbour_count(t, 100, 100, false);
        EXPECT_TRUE(kc == kf - 1 || kc == kf || (t == 100 && kc == 1)) << t;
    }
    EXPECT_EQ(mh::simidcs::neighbour_count(99, 100, 100, true), 2);
    EXPECT_EQ(mh::simidcs::neighbour_count(100, 100, 100, true), 1);
    EXPECT_EQ(mh::simidcs::neighbour_count(50, 100, 100, true), 50);
    EXPECT_EQ(mh::simidcs::horizon(10000, 100, false), 100);
    EXPECT_EQ(mh::simidcs::horizon(900, 30, false), 30);
    EXPECT_EQ(mh::simidcs::horizon(10000, 100, true), 99);
    EXPECT_EQ(mh::simidcs::horizon(900, 30, true), 29);
}

// ---- Section 5.5 step 2: the attraction-repulsion term (shared with AROA) ----

TEST(AttractionRepulsion, HandComputedExample) {
    // N = 4, D = 2: p0 = (0,0), p1 = (1,0), p2 = (0,2), p3 = (3,1); F = 5, 3, 7, 5.
    const std::vector<double> P = {0, 0, 1, 0, 0, 2, 3, 1};
    const std::vector<double> F = {5, 3, 7, 5};
    std::vector<double> S(16);
    mh::squared_distance_matrix(P, 4, 2, S);
    EXPECT_EQ(S, (std::vector<double>{0, 1, 4, 10, 1, 0, 5, 5, 4, 5, 0, 10, 10, 5, 10, 0}));
    std::vector<double> out(2);
    std::vector<double> scratch;
    // Row 0: Smax = 10; k = 3 -> {0, 1, 2}.
    // j = 1 better (sign -1), weight 0.9: -(p0-p1)*0.9 = (+0.9, 0)   (attraction)
    // j = 2 worse (sign +1), weight 0.6: (p0-p2)*0.6 = (0, -1.2)     (repulsion)
    // times beta/N = 2.375/4 (SiMIDCS's scale).
    const double scale = 2.375 / 4;
    mh::attraction_repulsion(P, 2, F, 0, 3, std::span<const double>(S).first(4), scale, out, scratch);
    EXPECT_NEAR(out[0], 0.9 * scale, 1e-15);
    EXPECT_NEAR(out[1], -1.2 * scale, 1e-15);
    // k = 2 -> {0, 1} only.
    mh::attraction_repulsion(P, 2, F, 0, 2, std::span<const double>(S).first(4), scale, out, scratch);
    EXPECT_NEAR(out[0], 0.9 * scale, 1e-15);
    EXPECT_EQ(out[1], 0.0);
    // k = 4 adds j = 3: equal fitness, and the farthest point has weight 0 anyway.
    mh::attraction_repulsion(P, 2, F, 0, 4, std::span<const double>(S).first(4), scale, out, scratch);
    EXPECT_NEAR(out[0], 0.9 * scale, 1e-15);
    EXPECT_NEAR(out[1], -1.2 * scale, 1e-15);
    // Row 1 (F = 3, the best): everyone is worse, all repel. Smax = 5, k = 4:
    // j = 0: (1,0) * (1 - 1/5) = (0.8, 0); j = 2 and 3 are at the maximum: weight 0.
    mh::attraction_repulsion(P, 2, F, 1, 4, std::span<const double>(S).subspan(4, 4), 1.0, out, scratch);
    EXPECT_NEAR(out[0], 0.8, 1e-15);
    EXPECT_EQ(out[1], 0.0);
    // k = 1: only the individual itself.
    mh::attraction_repulsion(P, 2, F, 0, 1, std::span<const double>(S).first(4), scale, out, scratch);
    EXPECT_EQ(out, (std::vector<double>{0, 0}));
}

TEST(AttractionRepulsion, TiesGoToTheLowerIndexAndDegenerateRowsGiveZero) {
    // p0 at the origin; p1, p2, p3 at distance 1; p4 far away. All others worse.
    const std::vector<double> P = {0, 0, 1, 0, 0, 1, -1, 0, 5, 0};
    const std::vector<double> F = {0, 1, 1, 1, 1};
    std::vector<double> S(25), out(2);
    std::vector<double> scratch;
    mh::squared_distance_matrix(P, 5, 2, S);
    // k = 3 -> {0, 1, 2} (p3 loses the tie); weights 1 - 1/25 = 0.96.
    mh::attraction_repulsion(P, 2, F, 0, 3, std::span<const double>(S).first(5), 1.0, out, scratch);
    EXPECT_NEAR(out[0], -0.96, 1e-15);
    EXPECT_NEAR(out[1], -0.96, 1e-15);
    std::vector<std::size_t> nb(3), nb_scratch;
    mh::nearest_neighbours(std::span<const double>(S).first(5), 3, nb, nb_scratch);
    EXPECT_EQ(nb, (std::vector<std::size_t>{0, 1, 2}));
    // All points coincide: Smax = 0 -> zero (not NaN).
    const std::vector<double> Q(6, 2.5), G = {1, 2, 3};
    std::vector<double> T(9);
    mh::squared_distance_matrix(Q, 3, 2, T);
    mh::attraction_repulsion(Q, 2, G, 1, 3, std::span<const double>(T).subspan(3, 3), 1.0, out, scratch);
    EXPECT_EQ(out, (std::vector<double>{0, 0}));
}

TEST(AttractionRepulsion, AgreesWithAStableSortDefinitionOnPopulationsWithTies) {
    // Integer coordinates make many equal distances; the operator must match
    // the literal definition (stable sort of the row, first k) for every i, k.
    mh::Rng rng(21);
    const std::size_t n = 12, d = 2;
    std::vector<double> P(n * d), F(n), S(n * n), out(d), ref(d);
    std::vector<double> scratch;
    for (int rep = 0; rep < 20; ++rep) {
        for (double& x : P) x = static_cast<double>(rng.below(4));
        for (double& f : F) f = static_cast<double>(rng.below(3));
        mh::squared_distance_matrix(P, n, d, S);
        for (std::size_t i = 0; i < n; ++i) {
            const auto row = std::span<const double>(S).subspan(i * n, n);
            std::vector<std::size_t> idx(n);
            for (std::size_t j = 0; j < n; ++j) idx[j] = j;
            std::stable_sort(idx.begin(), idx.end(), [&](std::size_t a, std::size_t b) { return row[a] < row[b]; });
            const double dmax = *std::max_element(row.begin(), row.end());
            for (std::size_t k = 1; k <= n; ++k) {
                std::fill(ref.begin(), ref.end(), 0.0);
                for (std::size_t q = 0; q < k && dmax > 0; ++q) {
                    const std::size_t j = idx[q];
                    const double sg = F[j] > F[i] ? 1 : (F[j] < F[i] ? -1 : 0);
                    for (std::size_t c = 0; c < d; ++c)
                        ref[c] += (P[i * d + c] - P[j * d + c]) * (1 - row[j] / dmax) * sg / static_cast<double>(n);
                }
                mh::attraction_repulsion(P, d, F, i, k, row, 1.0 / static_cast<double>(n), out, scratch);
                for (std::size_t c = 0; c < d; ++c) ASSERT_NEAR(out[c], ref[c], 1e-13) << rep << " " << i << " " << k;
            }
        }
    }
}

TEST(AttractionRepulsion, SelectionAgreesWithNthElement) {
    mh::Rng rng(8);
    for (std::size_t n : {1u, 2u, 5u, 16u, 17u, 30u, 100u, 257u}) {
        for (int rep = 0; rep < 30; ++rep) {
            std::vector<double> a(n);
            const bool ties = rep % 2 == 0;  // many equal values, or all distinct
            for (double& v : a) v = ties ? static_cast<double>(rng.below(4)) : rng.uniform();
            for (std::size_t k = 0; k < n; ++k) {
                auto b = a, c = a;
                std::nth_element(c.begin(), c.begin() + static_cast<std::ptrdiff_t>(k), c.end());
                ASSERT_EQ(mh::kth_smallest(b, k), c[k]) << n << " " << k;
                std::sort(b.begin(), b.end());
                auto s = a;
                std::sort(s.begin(), s.end());
                ASSERT_EQ(b, s);  // a permutation of the input
            }
        }
    }
}

TEST(AttractionRepulsion, UpdatedDistanceMatrixIsBitForBitTheFullOne) {
    // SiMIDCS and AROA update each iteration's matrix from the previous one:
    // rows permuted (SiMIDCS's rank sort) and a few moved. Every entry must be
    // exactly what the full computation gives.
    mh::Rng rng(5);
    const std::size_t n = 23, d = 7;
    std::vector<double> prev(n * d), X(n * d), prev_S(n * n), S(n * n), full(n * n);
    std::vector<unsigned char> same;
    for (double& x : prev) x = rng.uniform(-100, 100);
    mh::squared_distance_matrix(prev, n, d, prev_S);
    for (int rep = 0; rep < 20; ++rep) {
        const auto perm = rng.permutation(static_cast<int>(n));
        std::vector<std::size_t> map(perm.begin(), perm.end());
        const bool identity = rep % 4 == 0;
        std::size_t moved = 0;
        for (std::size_t r = 0; r < n; ++r) {
            const std::size_t src = identity ? r : map[r];
            std::copy_n(prev.begin() + static_cast<std::ptrdiff_t>(src * d), d, X.begin() + static_cast<std::ptrdiff_t>(r * d));
            if (rng.uniform() < 0.3) {  // this row moved
                X[r * d + rng.below(d)] += rng.uniform(-1, 1);
                ++moved;
            }
        }
        const std::size_t recomputed = mh::update_squared_distance_matrix(
            X, prev, prev_S, identity ? std::span<const std::size_t>{} : std::span<const std::size_t>(map), n, d, S, same);
        mh::squared_distance_matrix(X, n, d, full);
        EXPECT_EQ(recomputed, moved);
        for (std::size_t e = 0; e < n * n; ++e) ASSERT_EQ(std::bit_cast<std::uint64_t>(S[e]), std::bit_cast<std::uint64_t>(full[e])) << rep << " " << e;
        prev.swap(X);
        prev_S.swap(S);
    }
}

// ---- Section 5.4: the Linnik step ------------------------------------------

TEST(Linnik, ValuesSignSymmetryAndScale) {
    using mh::linnik::step_from_uniforms;
    // u4 = 0.5 gives R = sin(x) cot(x/2) - cos(x) = 1 exactly (x = pi alpha / 2): Lk = sigma ln(u1/u2).
    EXPECT_NEAR(step_from_uniforms(0.5, 0.25, 0.75, 0.5), 0.05 * std::log(2.0), 1e-15);
    // The sign: u3 < 0.5 negates, u3 == 0.5 gives 0; swapping u1, u2 negates too.
    for (double u4 : {0.05, 0.3, 0.5, 0.9}) {
        const double a = step_from_uniforms(0.9, 0.3, 0.8, u4);
        EXPECT_EQ(step_from_uniforms(0.9, 0.3, 0.2, u4), -a);
        EXPECT_NEAR(step_from_uniforms(0.3, 0.9, 0.8, u4), -a, 1e-15 * std::fabs(a));
        EXPECT_EQ(step_from_uniforms(0.9, 0.3, 0.5, u4), 0.0);
        // Scale: linear in sigma.
        EXPECT_NEAR(step_from_uniforms(0.9, 0.3, 0.8, u4, false, mh::linnik::kAlpha, 0.5), 10 * a, 1e-14 * std::fabs(a));
        // The indicator reading is {0, 1} times the magnitude.
        EXPECT_EQ(step_from_uniforms(0.9, 0.3, 0.8, u4, true), a);
        EXPECT_EQ(step_from_uniforms(0.9, 0.3, 0.2, u4, true), 0.0);
    }
    // R -> 0 as u4 -> 1 (lower limit exactly 0, clamped: never NaN); heavy tail as u4 -> 0.
    EXPECT_NEAR(step_from_uniforms(0.9, 0.3, 0.8, 1.0), 0.0, 1e-20);
    EXPECT_FALSE(std::isnan(step_from_uniforms(0.9, 0.3, 0.8, 1.0 - 1e-16)));
    EXPECT_GT(std::fabs(step_from_uniforms(0.9, 0.3, 0.8, 0.001)), 1e3);
    EXPECT_NEAR(step_from_uniforms(0.9, 0.3, 0.8, 0.1), 0.05 * std::log(3.0) * 28.39893995783649, 1e-9);
}

TEST(Linnik, DrawsFourUniformsInOrderAndIsSymmetric) {
    mh::Rng a(99), b(99);
    for (int k = 0; k < 100; ++k) {
        const double u1 = b.uniform_open(), u2 = b.uniform_open(), u3 = b.uniform(), u4 = b.uniform();
        EXPECT_EQ(mh::linnik::step(a), mh::linnik::step_from_uniforms(u1, u2, u3, u4));
    }
    EXPECT_EQ(a.state(), b.state());
    // Over many draws: half positive; median |Lk| = 0.029616 (numerical integration
    // of P(|Z| Y <= m) with |Z| ~ Exp(1) and Y = sigma R^(1/alpha)).
    mh::Rng r(5);
    const int n = 100000;
    std::vector<double> mag;
    int positive = 0;
    for (int k = 0; k < n; ++k) {
        const double s = mh::linnik::step(r);
        positive += s > 0;
        mag.push_back(std::fabs(s));
    }
    EXPECT_NEAR(positive / double(n), 0.5, 0.01);
    std::nth_element(mag.begin(), mag.begin() + n / 2, mag.end());
    EXPECT_NEAR(mag[n / 2] / 0.0296161, 1.0, 0.03);
}

// ---- Sections 5.2-5.5: the first iteration replayed from the random stream ----
//
// A transcription of the spec's per-individual update, written out step by
// step in the spec's draw order, against the evaluations the optimizer makes.
// It pins the order of the random draws of the High, Average and Low moves.

struct Replay {
    const mh::Problem& p;
    int n, d;
    std::vector<double> X, f;
    mh::Rng rng;
    std::size_t g = 0;
    long long t = 1, t_max = 1;

    Replay(const mh::Problem& prob, int n_, std::uint64_t seed, long long max_fes)
        : p(prob), n(n_), d(prob.dim()), rng(seed), t_max(max_fes / n_) {
        const auto u = mh::halton::rr2_points(static_cast<std::size_t>(n), d, 1000, 100);
        X.resize(u.size());
        for (std::size_t k = 0; k < u.size(); ++k) {
            const std::size_t j = k % static_cast<std::size_t>(d);
            X[k] = p.lower()[j] + u[k] * (p.upper()[j] - p.lower()[j]);
        }
        for (int i = 0; i < n; ++i) f.push_back(p.evaluate(row(i)));
        // 5.1: stable sort by fitness.
        std::vector<int> idx(static_cast<std::size_t>(n));
        for (int i = 0; i < n; ++i) idx[static_cast<std::size_t>(i)] = i;
        std::stable_sort(idx.begin(), idx.end(), [&](int a, int b) { return f[static_cast<std::size_t>(a)] < f[static_cast<std::size_t>(b)]; });
        std::vector<double> X2, f2;
        for (int i : idx) {
            X2.insert(X2.end(), row(i).begin(), row(i).end());
            f2.push_back(f[static_cast<std::size_t>(i)]);
        }
        X = X2;
        f = f2;
    }
    std::span<const double> row(int i) const { return std::span<const double>(X).subspan(static_cast<std::size_t>(i * d), static_cast<std::size_t>(d)); }
    double x(int i, int j) const { return X[static_cast<std::size_t>(i * d + j)]; }
    int pick(int lo, int hi, std::initializer_list<int> ex) {  // 1-based, rejection
        for (;;) {
            const int r = lo + static_cast<int>(rng.below(static_cast<std::size_t>(hi - lo + 1)));
            if (std::find(ex.begin(), ex.end(), r) == ex.end()) return r;
        }
    }
    // Trial of 0-based index i; Xm, S, k: the iteration snapshot.
    std::vector<double> trial(int i, const std::vector<double>& Xm, const std::vector<double>& S, int k, double pc) {
        const int rank = i + 1;
        const double phi = 0.25 + 0.55 * std::sqrt(double(rank) / n);
        const double ua = rng.uniform(), ub = rng.uniform();
        const double eta = (std::round(ua * phi) + (ub <= phi)) / 2;
        const int jr = static_cast<int>(rng.below(static_cast<std::size_t>(d)));
        std::vector<double> v(row(i).begin(), row(i).end());
        const auto lb = p.lower(), ubd = p.upper();
        const int G = static_cast<int>(g);
        if (rank > 0.95 * n && rng.uniform() < pc) {
            const double theta = mh::Rng::kPi * rng.uniform();
            const int c1 = static_cast<int>(rng.below(static_cast<std::size_t>(n)));
            const int c2 = static_cast<int>(rng.below(static_cast<std::size_t>(n)));
            const double u1 = rng.uniform(), u2 = rng.uniform();
            const double T = double(t_max), tt = double(t);
            const double a = u1 < u2 ? std::pow(tt / T, 2 / tt) : std::pow(1 - tt / T, 2 * tt / T);
            std::vector<double> rp1(static_cast<std::size_t>(d)), rp2(static_cast<std::size_t>(d));
            for (int j = 0; j < d; ++j) rp1[static_cast<std::size_t>(j)] = x(i, j) + a * std::cos(theta) * (x(c1, j) - x(c2, j));
            for (int j = 0; j < d; ++j) {
                const double u = rng.uniform(), u2b = rng.uniform();
                rp2[static_cast<std::size_t>(j)] = x(i, j) + a * std::cos(theta) * (lb[static_cast<std::size_t>(j)] + u * (ubd[static_cast<std::size_t>(j)] - lb[static_cast<std::size_t>(j)])) * (u2b < 0.2);
            }
            for (auto* rp : {&rp2, &rp1}) {
                const double c = rng.uniform(), c2b = rng.uniform();
                for (int j = 0; j < d; ++j) {
                    double& r = (*rp)[static_cast<std::size_t>(j)];
                    const double lo = lb[static_cast<std::size_t>(j)], hi = ubd[static_cast<std::size_t>(j)];
                    if (c < c2b) {
                        if (r < lo || r > hi) r = lo + rng.uniform() * (hi - lo);
                    } else {
                        r = std::clamp(r, lo, hi);
                    }
                }
            }
            const int c3 = static_cast<int>(rng.below(static_cast<std::size_t>(n)));
            const double q1 = rng.uniform(), q2 = rng.uniform();
            const auto& P = q1 < q2 ? rp1 : rp2;
            for (int j = 0; j < d; ++j) {
                const double w1 = rng.uniform(), w2 = rng.uniform();
                if (w1 > w2) {
                    const double ra = rng.uniform(), rb = rng.uniform();
                    v[static_cast<std::size_t>(j)] = x(i, j) + ra * (x(G, j) - x(i, j)) + rb * (P[static_cast<std::size_t>(j)] - x(c3, j));
                }
            }
        } else if (rank <= 2) {
            const int r1 = pick(1, n, {rank, G + 1}) - 1;
            for (int j = 0; j < d; ++j)
                if (rng.uniform() <= eta || j == jr) v[static_cast<std::size_t>(j)] = x(r1, j) + mh::linnik::step(rng);
        } else {
            const int r1 = pick(1, n, {rank, G + 1});
            const int r2 = pick(mh::dcs::high_count(n) + 1, n, {rank, G + 1, r1});
            const double omega = rng.uniform();
            const double lambda = 0.1 + 0.518 * (1 - std::sqrt(double(t) / double(t_max)));
            // C_i: the spec's formula with a stable sort of the snapshot row.
            std::vector<int> idx(static_cast<std::size_t>(n));
            for (int j = 0; j < n; ++j) idx[static_cast<std::size_t>(j)] = j;
            auto Srow = [&](int j) { return S[static_cast<std::size_t>(i * n + j)]; };
            std::stable_sort(idx.begin(), idx.end(), [&](int a, int b) { return Srow(a) < Srow(b); });
            double smax = 0;
            for (int j = 0; j < n; ++j) smax = std::max(smax, Srow(j));
            std::vector<double> C(static_cast<std::size_t>(d), 0.0);
            for (int q = 0; q < k; ++q) {
                const int j = idx[static_cast<std::size_t>(q)];
                const double fj = f[static_cast<std::size_t>(j)], fi = f[static_cast<std::size_t>(i)];
                const double sg = fj > fi ? 1 : (fj < fi ? -1 : 0);
                for (int c = 0; c < d; ++c)
                    C[static_cast<std::size_t>(c)] += (Xm[static_cast<std::size_t>(i * d + c)] - Xm[static_cast<std::size_t>(j * d + c)]) * (1 - Srow(j) / smax) * sg / n;
            }
            for (int j = 0; j < d; ++j) {
                if (rng.uniform() <= eta || j == jr)
                    v[static_cast<std::size_t>(j)] = x(G, j) + lambda * (x(r2 - 1, j) - x(i, j)) + omega * (x(r1 - 1, j) - x(i, j));
                else
                    v[static_cast<std::size_t>(j)] = x(i, j) + 2.375 * C[static_cast<std::size_t>(j)];
            }
        }
        for (int j = 0; j < d; ++j) v[static_cast<std::size_t>(j)] = std::clamp(v[static_cast<std::size_t>(j)], lb[static_cast<std::size_t>(j)], ubd[static_cast<std::size_t>(j)]);
        return v;
    }
    void keep(int i, const std::vector<double>& v) {  // 5.2 step 8
        const double fv = p.evaluate(v);
        if (fv <= f[static_cast<std::size_t>(i)]) {
            std::copy(v.begin(), v.end(), X.begin() + i * d);
            if (fv < f[g]) g = static_cast<std::size_t>(i);
            f[static_cast<std::size_t>(i)] = fv;
        }
    }
};

void replay_first_iteration(const mh::Problem& p, int n, std::uint64_t seed, int trials, double pc) {
    const long long max_fes = static_cast<long long>(n) * 10;  // T_max = 10, t = 1
    Replay r(p, n, seed, max_fes);
    const std::vector<double> Xm = r.X;
    std::vector<double> S(static_cast<std::size_t>(n * n));
    for (int i = 0; i < n; ++i)
        for (int j = 0; j < n; ++j) {
            double s = 0;
            for (int c = 0; c < r.d; ++c) s += (r.x(i, c) - r.x(j, c)) * (r.x(i, c) - r.x(j, c));
            S[static_cast<std::size_t>(i * n + j)] = s;
        }
    const int k = static_cast<int>(std::floor((1.0 - 1.0 / 10.0) * n)) + 1;
    std::vector<double> expect;
    for (int i = 0; i < trials; ++i) {
        const auto v = r.trial(i, Xm, S, k, pc);
        expect.insert(expect.end(), v.begin(), v.end());
        r.keep(i, v);
    }
    mh::SiMIDCS opt(params({{"pc", std::to_string(pc)}}));
    // The horizon must be the replay's T_max = 10: run with that max_fes, stop after `trials`.
    struct Stop final : mh::EvalObserver {
        long long at;
        void on_evaluation(long long index, std::span<const double>, double) override {
            if (index == at) throw mh::BudgetExhausted{};
        }
    } stop;
    stop.at = n + trials;
    mh::EvalContext ctx2(p, seed, {.max_fes = max_fes, .population = n});
    Recorder rec2;
    rec2.keep = static_cast<std::size_t>((n + trials) * p.dim());
    ctx2.add_observer(&rec2);
    ctx2.add_observer(&stop);
    mh::run_optimizer(opt, ctx2);
    ASSERT_EQ(rec2.points.size(), static_cast<std::size_t>((n + trials) * p.dim()));
    const std::vector<double> got(rec2.points.begin() + n * p.dim(), rec2.points.end());
    ASSERT_EQ(got.size(), expect.size());
    for (std::size_t q = 0; q < got.size(); ++q)
        EXPECT_NEAR(got[q], expect[q], 1e-12 * (1 + std::fabs(expect[q]))) << "coordinate " << q;
}

TEST(SiMIDCSReplay, HighAndAverageMovesOfTheFirstIteration) {
    mh::test::ShiftedSphere p(4, -10, 10);
    for (std::uint64_t seed : {1u, 2u, 3u}) replay_first_iteration(p, 20, seed, 19, 0.5);  // ranks 1..19
}

TEST(SiMIDCSReplay, LowMoveOfTheFirstIteration) {
    // N = 20: rank 20 is the only Low candidate; pc = 1 makes it take the recovery move.
    mh::test::ShiftedSphere p(3, -10, 10);
    for (std::uint64_t seed : {4u, 5u, 6u, 7u}) replay_first_iteration(p, 20, seed, 20, 1.0);
}

// ---- Section 2: evaluation accounting ----------------------------------------

TEST(SiMIDCSBudget, EvaluationsPerIteration) {
    Sphere p(3, -100, 100);
    struct Case {
        long long max_fes;
        int n;
        std::map<std::string, std::string> o;
        std::vector<long long> expect;
    };
    auto full = [](int n, int iters, long long last) {
        std::vector<long long> v(static_cast<std::size_t>(iters) + 1, n);
        if (last >= 0) v.push_back(last);
        return v;
    };
    const std::vector<Case> cases = {
        {900, 30, {}, full(30, 29, -1)},             // the UAV setting: 30 + 29 * 30
        {10000, 100, {}, full(100, 99, -1)},         // CEC2022: 100 + 99 * 100
        {1001, 37, {}, full(37, 26, 2)},             // last iteration cut after 2 trials
        {1001, 37, {{"update", "generational"}}, full(37, 26, 2)},
        {1001, 37, {{"horizon", "max-fes-minus-init"}}, full(37, 26, 2)},
        {20, 30, {}, {20}},                           // budget below N: a short run
    };
    for (const auto& c : cases) {
        mh::SiMIDCS opt(params(c.o));
        std::vector<long long> evals;
        opt.record_evaluations_per_iteration(&evals);
        mh::EvalContext ctx(p, 3, {.max_fes = c.max_fes, .population = c.n});
        mh::run_optimizer(opt, ctx);
        EXPECT_EQ(evals, c.expect) << c.max_fes << " " << c.n;
        EXPECT_EQ(ctx.used(), c.max_fes);
    }
}

TEST(SiMIDCSBudget, TrialsStayInsideAnAsymmetricBox) {
    // The UAV planner's box (uav.md section 4).
    struct Box final : mh::Problem {
        Box() : Problem("uav-box", {2, 0, -3.14159265358979}, {10, 3.14159265358979, 3.14159265358979}, 0.0) {}
        double evaluate(std::span<const double> x) const override {
            return std::pow(x[0] - 2.5, 2) + std::pow(x[1] - 3.0, 2) + std::pow(x[2] + 1.0, 2);
        }
        void evaluate_batch(std::span<const double> xs, std::span<double> out) const override {
            for (std::size_t i = 0; i < out.size(); ++i) out[i] = evaluate(xs.subspan(i * 3, 3));
        }
    } box;
    struct Inside final : mh::EvalObserver {
        const mh::Problem* p;
        long long outside = 0;
        void on_evaluation(long long, std::span<const double> x, double) override {
            for (std::size_t j = 0; j < 3; ++j)
                if (x[j] < p->lower()[j] || x[j] > p->upper()[j]) ++outside;
        }
    } watch;
    watch.p = &box;
    mh::SiMIDCS opt(params());
    mh::EvalContext ctx(box, 8, {.max_fes = 900, .population = 30});
    ctx.add_observer(&watch);
    mh::run_optimizer(opt, ctx);
    EXPECT_EQ(watch.outside, 0);
    EXPECT_LT(ctx.best_value(), 1e-3);
}

// ---- Section 8.2: sanity numbers ---------------------------------------------

TEST(SiMIDCSSanity, Sphere10D) {
    Sphere p(10, -100, 100);
    const double med = median_best(p, 10000, 100, 5);
    RecordProperty("median_sphere10", std::to_string(med));
    EXPECT_LT(med, 1e-11);  // spec: ~1e-14 (median 4e-15); > 1e-11 indicates a bug
    EXPECT_GT(med, 1e-18);
    // Readings of section 7 that the sphere tells apart (spec medians: 3e-3, 2e-4, 1e-8).
    const double self = median_best(p, 10000, 100, 5, {{"eq57_base", "self"}});
    const double no_ar = median_best(p, 10000, 100, 5, {{"beta", "0"}});
    const double literal = median_best(p, 10000, 100, 5, {{"split", "literal"}});
    EXPECT_GT(self, 1e-5);
    EXPECT_LT(self, 1.0);
    EXPECT_GT(no_ar, 1e-6);
    EXPECT_LT(no_ar, 1e-2);
    EXPECT_GT(literal, 1e-11);
    EXPECT_LT(literal, 1e-5);
    std::printf("SiMIDCS sphere D=10 median: default %.3g, x_i base %.3g, beta=0 %.3g, literal split %.3g\n", med,
                self, no_ar, literal);
}

TEST(SiMIDCSSanity, Sphere3DUavBudget) {
    Sphere p(3, -100, 100);
    const double med = median_best(p, 900, 30, 9);
    std::printf("SiMIDCS sphere D=3 N=30 900 FEs median %.3g\n", med);
    EXPECT_GT(med, 1e-8);  // spec: around 1e-5 (median 1.8e-5)
    EXPECT_LT(med, 1e-3);
}

TEST(SiMIDCSSanity, NonDefaultReadingsRunAndStayBudgetExact) {
    Sphere p(5, -10, 10);
    const std::vector<std::map<std::string, std::string>> variants = {
        {{"pairing", "paper"}},         {{"r2_pool", "high"}},          {{"ar_sign", "flipped"}},
        {{"ar_distance", "euclidean"}}, {{"neighbours", "ceil"}},
        {{"learning_rate", "per-iteration"}, {"rp_correction", "per-iteration"}},
        {{"rp_choice", "reuse"}, {"recovery_partner", "c1-c2"}},
        {{"bound_rule", "parent-midpoint"}, {"linnik_indicator", "true"}},
        {{"init", "halton-rr2-noskip"}}, {{"ar_normalise", "false"}, {"beta", "0.95"}},
    };
    // (ar_fitness = snapshot is not listed: in a population sorted at the top of
    // the iteration, live and snapshot fitness give different signs only for
    // ties f_j == f_i, so on a continuous problem the runs coincide.)
    const double base = run_best(p, 2000, 20, 4);
    for (const auto& v : variants) {
        const double b = run_best(p, 2000, 20, 4, v);
        EXPECT_TRUE(std::isfinite(b)) << v.begin()->first;
        EXPECT_NE(b, base) << v.begin()->first << " changed nothing";
    }
}

}  // namespace

namespace {

// Spec pitfall 16 (DCS pitfall 13): N < 10 must not loop forever in the
// partner rejection sampling; every population size runs budget-exact.
TEST(DcsFamily, TinyPopulationsRunBudgetExact) {
    mh::test::ShiftedSphere p(3, -5, 5);
    for (const char* name : {"SiMIDCS", "DCS", "AROA"})
        for (int n : {1, 2, 3, 4, 5, 7, 9}) {
            auto opt = mh::Registry::instance().create(name);
            mh::EvalContext ctx(p, 1, {.max_fes = 200, .population = n});
            mh::run_optimizer(*opt, ctx);
            EXPECT_EQ(ctx.used(), 200) << name << " N = " << n;
            EXPECT_TRUE(std::isfinite(ctx.best_value())) << name << " N = " << n;
        }
}

}  // namespace
