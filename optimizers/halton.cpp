// Halton RR2 points; see halton.hpp and ../shared/specs/algorithms/SiMIDCS.md section 4.
#include "optimizers/halton.hpp"

#include <stdexcept>

#include <fmt/format.h>

namespace mh::halton {

std::vector<int> first_primes(int count) {
    std::vector<int> primes;
    primes.reserve(static_cast<std::size_t>(count > 0 ? count : 0));
    for (int c = 2; static_cast<int>(primes.size()) < count; ++c) {
        bool prime = true;
        for (int p : primes) {
            if (p * p > c) break;
            if (c % p == 0) {
                prime = false;
                break;
            }
        }
        if (prime) primes.push_back(c);
    }
    return primes;
}

std::vector<int> rr2_permutation(int base) {
    if (base < 2) throw std::invalid_argument(fmt::format("halton::rr2_permutation: base {} < 2", base));
    int m = 0;
    while ((1 << m) < base) ++m;  // smallest m with 2^m >= b
    std::vector<int> perm;
    perm.reserve(static_cast<std::size_t>(base));
    for (int n = 0; n < (1 << m); ++n) {
        int r = 0;  // n written with m bits, read backwards
        for (int bit = 0; bit < m; ++bit)
            if (n & (1 << bit)) r |= 1 << (m - 1 - bit);
        if (r < base) perm.push_back(r);
    }
    return perm;
}

double scrambled_radical_inverse(std::uint64_t n, int base, const std::vector<int>& perm) {
    // Accumulate the permuted digits as an integer numerator over b^K and
    // divide once: exact (one rounding) while b^K < 2^53, which holds for every
    // index this project uses. Beyond that, fall back to the digit-by-digit sum.
    const auto b = static_cast<std::uint64_t>(base);
    std::uint64_t num = 0, den = 1;
    constexpr std::uint64_t kExact = std::uint64_t{1} << 53;
    std::uint64_t m = n;
    while (m > 0 && den <= kExact / b) {
        num = num * b + static_cast<std::uint64_t>(perm[m % b]);
        den *= b;
        m /= b;
    }
    double value = static_cast<double>(num) / static_cast<double>(den);
    double scale = 1.0 / static_cast<double>(den);
    while (m > 0) {  // only for astronomically large n
        scale /= static_cast<double>(base);
        value += static_cast<double>(perm[m % b]) * scale;
        m /= b;
    }
    return value;
}

std::vector<double> rr2_points(std::size_t count, int dim, std::uint64_t skip, std::uint64_t leap) {
    const auto primes = first_primes(dim);
    std::vector<std::vector<int>> perms;
    perms.reserve(primes.size());
    for (int b : primes) perms.push_back(rr2_permutation(b));
    const auto d = static_cast<std::size_t>(dim);
    std::vector<double> pts(count * d);
    for (std::size_t k = 0; k < count; ++k) {
        const std::uint64_t n = skip + static_cast<std::uint64_t>(k) * (leap + 1);
        for (std::size_t j = 0; j < d; ++j) pts[k * d + j] = scrambled_radical_inverse(n, primes[j], perms[j]);
    }
    return pts;
}

}  // namespace mh::halton
