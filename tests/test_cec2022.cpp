// The CEC2022 suite against the official values: every reference point, the
// value at the shift vector, batch == single bit for bit, concurrency.
#include <gtest/gtest.h>

#include <bit>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <string>
#include <fstream>
#include <map>
#include <memory>
#include <thread>
#include <vector>

#include <fmt/format.h>

#include "cec2022/cec2022.hpp"
#include "experiments/suites/problems.hpp"
#include "optimizers/rng.hpp"
#include "tests/support/cec2022_test_data.hpp"

namespace {

namespace fs = std::filesystem;
using mh::cec2022::make_problem;

struct Pair {
    int f, d;
};
std::vector<Pair> defined_pairs() {
    std::vector<Pair> v;
    for (int d : {2, 10, 20})
        for (int f = 1; f <= 12; ++f)
            if (!(d == 2 && f >= 6 && f <= 8)) v.push_back({f, d});
    return v;
}

double rel(double got, double want) { return std::fabs(got - want) / std::fabs(want); }

TEST(Cec2022, EveryReferencePointToRelativeError1e10) {
    const auto dir = mh::test::cec2022_data_dir();
    const auto cases = mh::test::cec2022_reference();
    ASSERT_EQ(cases.size(), 462u);
    std::map<std::pair<int, int>, std::unique_ptr<mh::Problem>> problems;
    std::map<std::pair<int, int>, int> count;
    for (const auto& c : cases) {
        auto& p = problems[{c.function, c.dim}];
        if (!p) p = make_problem(c.function, c.dim, dir);
        const double got = p->evaluate(c.x);
        double batch = 0;
        p->evaluate_batch(c.x, std::span(&batch, 1));
        EXPECT_LE(rel(got, c.f), 1e-10) << "F" << c.function << " D=" << c.dim << " " << c.kind << ": " << got
                                        << " vs " << c.f;
        EXPECT_EQ(std::bit_cast<std::uint64_t>(got), std::bit_cast<std::uint64_t>(batch));
        ++count[{c.function, c.dim}];
    }
    EXPECT_EQ(count.size(), 33u);  // every defined (function, dimension) pair is covered
}

TEST(Cec2022, ReferencePointsThroughTheSuiteInBatches) {
    mh::ProblemOptions opt;
    opt.data_dir = mh::test::cec2022_data_dir();
    std::map<std::pair<int, int>, std::vector<mh::test::ReferenceCase>> groups;
    for (const auto& c : mh::test::cec2022_reference()) groups[{c.function, c.dim}].push_back(c);
    for (const auto& [key, cs] : groups) {
        const auto p = mh::make_problem("cec2022:F" + std::to_string(key.first), key.second, opt);
        std::vector<double> xs;
        for (const auto& c : cs) xs.insert(xs.end(), c.x.begin(), c.x.end());
        std::vector<double> out(cs.size());
        p->evaluate_batch(xs, out);
        for (std::size_t i = 0; i < cs.size(); ++i)
            EXPECT_LE(rel(out[i], cs[i].f), 1e-10) << "F" << key.first << " D=" << key.second << " " << cs[i].kind;
    }
}

// The shift vector as the official code reads it: the first D numbers of
// shift_data_k.txt (F1-F8) or of its first line (F9-F12).
std::vector<double> shift_vector(const fs::path& dir, int f, int d) {
    std::ifstream in(dir / ("shift_data_" + std::to_string(f) + ".txt"));
    std::vector<double> o(static_cast<std::size_t>(d));
    for (auto& v : o) in >> v;
    EXPECT_TRUE(in.good());
    return o;
}

TEST(Cec2022, ValueAtTheShiftVectorIsTheBias) {
    const auto dir = mh::test::cec2022_data_dir();
    // The reference file gives the official value at o: exactly the bias,
    // hybrids and compositions included.
    std::map<std::pair<int, int>, double> official;
    for (const auto& c : mh::test::cec2022_reference())
        if (c.kind == "shift_optimum") official[{c.function, c.dim}] = c.f;
    for (const auto [f, d] : defined_pairs()) {
        const auto p = make_problem(f, d, dir);
        const double bias = mh::cec2022::kBias[static_cast<std::size_t>(f - 1)];
        const auto it = official.find(std::pair{f, d});
        ASSERT_NE(it, official.end());
        EXPECT_EQ(it->second, bias);
        EXPECT_EQ(p->evaluate(shift_vector(dir, f, d)), bias) << "F" << f << " D=" << d;
        EXPECT_EQ(p->optimum(), bias);
        EXPECT_EQ(p->name(), "cec2022:F" + std::to_string(f));
        ASSERT_EQ(p->dim(), d);
        for (int j = 0; j < d; ++j) {
            EXPECT_EQ(p->lower()[static_cast<std::size_t>(j)], -100.0);
            EXPECT_EQ(p->upper()[static_cast<std::size_t>(j)], 100.0);
        }
    }
}

TEST(Cec2022, BoundsOverrideChangesTheBoxOnly) {
    const auto dir = mh::test::cec2022_data_dir();
    const auto a = make_problem(4, 10, dir);
    const auto b = make_problem(4, 10, dir, std::pair{-5.0, 7.5});
    mh::ProblemOptions opt;
    opt.data_dir = dir;
    opt.bounds = std::pair{-1.0, 1.0};
    const auto c = mh::make_problem("cec2022:F4", 10, opt);
    for (std::size_t j = 0; j < 10; ++j) {
        EXPECT_EQ(b->lower()[j], -5.0);
        EXPECT_EQ(b->upper()[j], 7.5);
        EXPECT_EQ(c->lower()[j], -1.0);
        EXPECT_EQ(c->upper()[j], 1.0);
    }
    EXPECT_EQ(b->optimum(), 800.0);
    const std::vector<double> x(10, 3.25);
    EXPECT_EQ(a->evaluate(x), b->evaluate(x));
    EXPECT_EQ(a->evaluate(x), c->evaluate(x));
}

// Points inside and well outside the box, a count that leaves a remainder
// for every pack width.
std::vector<double> test_points(int d, int n, std::uint64_t seed) {
    mh::Rng rng(seed);
    std::vector<double> xs(static_cast<std::size_t>(n * d));
    for (std::size_t i = 0; i < xs.size(); ++i) {
        const int kind = static_cast<int>(i / static_cast<std::size_t>(d)) % 5;
        xs[i] = kind == 4 ? rng.uniform(-1e4, 1e4) : kind == 3 ? rng.uniform(-1e-3, 1e-3) : rng.uniform(-100, 100);
    }
    return xs;
}

// Caps the pack kernel chosen for problems made while it lives (base: the
// build's own, avx2, avx512: the run-time ones where the CPU has them).
struct IsaCap {
    explicit IsaCap(const char* isa) {
        if (const char* e = std::getenv("MHBENCH_CEC2022_ISA")) saved = e, had = true;
        ::setenv("MHBENCH_CEC2022_ISA", isa, 1);
    }
    ~IsaCap() {
        if (had) ::setenv("MHBENCH_CEC2022_ISA", saved.c_str(), 1);
        else ::unsetenv("MHBENCH_CEC2022_ISA");
    }
    std::string saved;
    bool had = false;
};

class BatchKernels : public ::testing::TestWithParam<const char*> {};

TEST_P(BatchKernels, BatchIsBitIdenticalToSingle) {
    const IsaCap cap(GetParam());
    const auto dir = mh::test::cec2022_data_dir();
    for (const auto [f, d] : defined_pairs()) {
        const auto p = make_problem(f, d, dir);
        const int n = 103;
        const auto xs = test_points(d, n, 7 + static_cast<std::uint64_t>(f * 31 + d));
        std::vector<double> out(static_cast<std::size_t>(n));
        p->evaluate_batch(xs, out);
        for (int i = 0; i < n; ++i) {
            const double s = p->evaluate(std::span(xs).subspan(static_cast<std::size_t>(i * d), static_cast<std::size_t>(d)));
            EXPECT_EQ(std::bit_cast<std::uint64_t>(s), std::bit_cast<std::uint64_t>(out[static_cast<std::size_t>(i)]))
                << "F" << f << " D=" << d << " point " << i << ": " << s << " vs " << out[static_cast<std::size_t>(i)];
        }
        // Every prefix length (so every remainder) gives the same values.
        for (int m : {1, 2, 3, 5, 7, 9}) {
            std::vector<double> part(static_cast<std::size_t>(m));
            p->evaluate_batch(std::span(xs).subspan(0, static_cast<std::size_t>(m * d)), part);
            for (int i = 0; i < m; ++i)
                EXPECT_EQ(std::bit_cast<std::uint64_t>(part[static_cast<std::size_t>(i)]),
                          std::bit_cast<std::uint64_t>(out[static_cast<std::size_t>(i)]));
        }
    }
}

TEST_P(BatchKernels, ReferencePointsInBatches) {
    const IsaCap cap(GetParam());
    const auto dir = mh::test::cec2022_data_dir();
    std::map<std::pair<int, int>, std::vector<mh::test::ReferenceCase>> groups;
    for (const auto& c : mh::test::cec2022_reference()) groups[{c.function, c.dim}].push_back(c);
    for (const auto& [key, cs] : groups) {
        const auto p = make_problem(key.first, key.second, dir);
        std::vector<double> xs;
        for (const auto& c : cs) xs.insert(xs.end(), c.x.begin(), c.x.end());
        std::vector<double> out(cs.size());
        p->evaluate_batch(xs, out);
        for (std::size_t i = 0; i < cs.size(); ++i)
            EXPECT_LE(rel(out[i], cs[i].f), 1e-10) << "F" << key.first << " D=" << key.second << " " << cs[i].kind;
    }
}

INSTANTIATE_TEST_SUITE_P(Isa, BatchKernels, ::testing::Values("base", "avx2", "avx512"));

TEST(Cec2022, WrongSizesAreRejected) {
    const auto p = make_problem(1, 10, mh::test::cec2022_data_dir());
    const std::vector<double> x(9, 0.0);
    EXPECT_THROW(p->evaluate(x), std::invalid_argument);
    std::vector<double> out(2);
    EXPECT_THROW(p->evaluate_batch(std::vector<double>(15, 0.0), out), std::invalid_argument);
}

TEST(Cec2022, ConcurrentEvaluationGivesTheSameValues) {
    const auto dir = mh::test::cec2022_data_dir();
    for (int f : {1, 4, 7, 8, 11, 12}) {
        const int d = 10, n = 64;
        const auto p = make_problem(f, d, dir);
        const auto xs = test_points(d, n, 99 + static_cast<std::uint64_t>(f));
        std::vector<double> serial(static_cast<std::size_t>(n));
        p->evaluate_batch(xs, serial);
        constexpr int kThreads = 4;
        std::vector<std::vector<double>> got(kThreads, std::vector<double>(static_cast<std::size_t>(2 * n)));
        std::vector<std::thread> threads;
        for (int t = 0; t < kThreads; ++t)
            threads.emplace_back([&, t] {
                auto& g = got[static_cast<std::size_t>(t)];
                for (int rep = 0; rep < 20; ++rep) {
                    p->evaluate_batch(xs, std::span(g).subspan(0, static_cast<std::size_t>(n)));
                    for (int i = 0; i < n; ++i)
                        g[static_cast<std::size_t>(n + i)] = p->evaluate(
                            std::span(xs).subspan(static_cast<std::size_t>(i * d), static_cast<std::size_t>(d)));
                }
            });
        for (auto& t : threads) t.join();
        for (int t = 0; t < kThreads; ++t)
            for (int i = 0; i < n; ++i) {
                const auto& g = got[static_cast<std::size_t>(t)];
                EXPECT_EQ(std::bit_cast<std::uint64_t>(g[static_cast<std::size_t>(i)]),
                          std::bit_cast<std::uint64_t>(serial[static_cast<std::size_t>(i)]));
                EXPECT_EQ(std::bit_cast<std::uint64_t>(g[static_cast<std::size_t>(n + i)]),
                          std::bit_cast<std::uint64_t>(serial[static_cast<std::size_t>(i)]));
            }
    }
}

TEST(Cec2022, SuiteIsRegisteredWithItsFunctionsAndDimensions) {
    const auto& s = mh::SuiteRegistry::instance().get("cec2022");
    ASSERT_EQ(s.functions.size(), 12u);
    EXPECT_EQ(s.functions.front(), "F1");
    EXPECT_EQ(s.functions.back(), "F12");
    EXPECT_EQ(s.dimensions, (std::vector<int>{2, 10, 20}));
    for (int f = 1; f <= 12; ++f)
        for (int d : {2, 10, 20}) {
            const std::string name = s.functions[static_cast<std::size_t>(f - 1)];
            EXPECT_EQ(name, fmt::format("F{}", f));
            EXPECT_EQ(s.defined(name, d), !(d == 2 && f >= 6 && f <= 8));
        }
    EXPECT_FALSE(s.defined("F1", 5));
    EXPECT_FALSE(s.defined("F13", 10));
    EXPECT_FALSE(s.defined("F01", 10));
}

}  // namespace
