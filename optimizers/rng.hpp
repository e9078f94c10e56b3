// The one random generator family of mhbench: SplitMix64 (Steele, Lea and
// Flood 2014; the definition of ../shared/specs/uav.md section 1.4), with our
// own conversions to doubles, integers and variates.
//
// Every conversion below is defined here, in terms of next(), so a seed gives
// the same stream of values with any compiler and standard library. Do not use
// std:: distributions anywhere in mhbench: their output is implementation-
// defined. The transcendental functions used by normal() and cauchy() (log,
// sqrt, cos, tan) come from the C library; glibc's are correctly rounded in
// practice, so the values agree across x86-64 Linux machines.
//
// Conversions (u64 = next()):
//   uniform()       (u64 >> 11) * 2^-53                     in [0, 1)
//   uniform_open()  ((u64 >> 11) + 0.5) * 2^-53             in (0, 1)
//   uniform(a, b)   a + uniform() * (b - a)
//   below(n)        floor(uniform() * n) as an integer      in {0, .., n-1}
//   integer(a, b)   a + below(b - a + 1)                    in {a, .., b}
//   normal()        Box-Muller, one variate per call:
//                   sqrt(-2 ln u1) * cos(2 pi u2), u1 = uniform_open(), u2 = uniform()
//   normal(m, s)    m + s * normal()
//   cauchy(m, s)    m + s * tan(pi * (uniform() - 0.5))
//   shuffle(v)      Fisher-Yates from the back: for i = n-1 .. 1, swap v[i], v[below(i+1)]
//   permutation(n)  shuffle of 0 .. n-1
// No value is cached between calls: the state is the 64-bit counter alone.
#pragma once

#include <cmath>
#include <cstdint>
#include <numeric>
#include <span>
#include <string_view>
#include <utility>
#include <vector>

namespace mh {

// The SplitMix64 output function (the last three lines of next()).
constexpr std::uint64_t mix64(std::uint64_t z) noexcept {
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ULL;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBULL;
    return z ^ (z >> 31);
}

class Rng {
public:
    static constexpr std::uint64_t kGamma = 0x9E3779B97F4A7C15ULL;

    constexpr explicit Rng(std::uint64_t seed = 0) noexcept : state_(seed) {}

    constexpr std::uint64_t next() noexcept {
        state_ += kGamma;
        return mix64(state_);
    }

    constexpr std::uint64_t state() const noexcept { return state_; }

    // Skips k values of next() in O(1) (the state is a counter): the stream
    // then goes on exactly as after k calls of next().
    constexpr void discard(std::uint64_t k) noexcept { state_ += k * kGamma; }

    // [0, 1), 53 random bits.
    constexpr double uniform() noexcept { return static_cast<double>(next() >> 11) * 0x1.0p-53; }
    // (0, 1): never 0, never 1.
    constexpr double uniform_open() noexcept {
        return (static_cast<double>(next() >> 11) + 0.5) * 0x1.0p-53;
    }
    constexpr double uniform(double a, double b) noexcept { return a + uniform() * (b - a); }

    // An integer in {0, ..., n-1}; n >= 1.
    constexpr std::size_t below(std::size_t n) noexcept {
        auto k = static_cast<std::size_t>(uniform() * static_cast<double>(n));
        return k < n ? k : n - 1;  // guard against rounding for huge n
    }
    // An integer in {a, ..., b}; a <= b.
    constexpr long long integer(long long a, long long b) noexcept {
        return a + static_cast<long long>(below(static_cast<std::size_t>(b - a) + 1));
    }

    double normal() noexcept {
        const double u1 = uniform_open();
        const double u2 = uniform();
        return std::sqrt(-2.0 * std::log(u1)) * std::cos(2.0 * kPi * u2);
    }
    double normal(double mean, double sd) noexcept { return mean + sd * normal(); }
    double cauchy(double location, double scale) noexcept {
        return location + scale * std::tan(kPi * (uniform() - 0.5));
    }

    template <class T>
    void shuffle(std::span<T> v) noexcept {
        for (std::size_t i = v.size(); i > 1; --i) std::swap(v[i - 1], v[below(i)]);
    }
    std::vector<int> permutation(int n) {
        std::vector<int> p(static_cast<std::size_t>(n));
        std::iota(p.begin(), p.end(), 0);
        shuffle(std::span<int>(p));
        return p;
    }

    static constexpr double kPi = 3.14159265358979323846;

private:
    std::uint64_t state_;
};

// Seed derivation helpers (documented in docs/reproducibility.md).
// A 64-bit FNV-1a hash of a string, used to fold names into seeds.
constexpr std::uint64_t fnv1a64(std::string_view s) noexcept {
    std::uint64_t h = 0xCBF29CE484222325ULL;
    for (unsigned char c : s) {
        h ^= c;
        h *= 0x100000001B3ULL;
    }
    return h;
}

}  // namespace mh
