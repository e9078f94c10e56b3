// Halton points with RR2 digit scrambling, as MATLAB's
// scramble(haltonset(D, 'Skip', skip, 'Leap', leap), 'RR2') generates them
// (../shared/specs/algorithms/SiMIDCS.md section 4; Kocis and Whiten 1997).
//
//  * Base of coordinate j (0-based): the (j+1)-th prime.
//  * RR2 permutation of the digits of base b: the bit-reversed integers
//    0 .. 2^m - 1 (2^m >= b, m minimal) in order, with the values >= b removed.
//    One permutation per base, the same for every digit position.
//  * Scrambled radical inverse: n = sum a_i b^i  ->  sum pi_b(a_i) b^-(i+1).
//  * Point k (1-based) of the set uses n_k = skip + (k-1)*(leap+1); the
//    sequence itself starts at n = 0 (the origin).
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

namespace mh::halton {

// The first `count` primes (2, 3, 5, ...).
std::vector<int> first_primes(int count);

// pi_b(0 .. b-1) for base b >= 2.
std::vector<int> rr2_permutation(int base);

// Phi_b(n) with digit permutation `perm` (perm.size() == base).
double scrambled_radical_inverse(std::uint64_t n, int base, const std::vector<int>& perm);

// `count` points in [0,1)^dim, row-major (point k at [k*dim, (k+1)*dim)),
// RR2-scrambled, with MATLAB's Skip and Leap.
std::vector<double> rr2_points(std::size_t count, int dim, std::uint64_t skip, std::uint64_t leap);

}  // namespace mh::halton
