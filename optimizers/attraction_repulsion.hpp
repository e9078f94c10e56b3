// AROA's attraction-repulsion operator (../shared/specs/algorithms/AROA.md
// section 5.1), shared by AROA and SiMIDCS (SiMIDCS.md section 5.5 step 2,
// Eq. 58). One definition, used by both:
//
//   n_i = scale * sum_{j in Nb_i} (p_i - p_j) * (1 - dist_ij / max_m dist_im) * sign(F_j - F_i)
//
//  * dist is a row of pairwise distances on P: squared Euclidean in both
//    reference codes (SiMIDCS's "euclidean" reading passes plain distances);
//  * the maximum is over the whole row (all N individuals);
//  * Nb_i = the k smallest entries of the row under a stable ascending sort
//    (ties go to the lower index); it contains i itself (distance 0), which
//    contributes nothing;
//  * sign(0) = 0; if the row maximum is 0 (all points coincide) n_i = 0;
//  * scale: AROA c/N (c = 0.95); SiMIDCS beta/N (beta = 2.375, Eq. 57).
//    A negative scale gives the flipped sign sign(F_i - F_j).
// Deterministic: no random number is drawn.
#pragma once

#include <cstddef>
#include <span>
#include <vector>

namespace mh {

// S[i*n + j] = ||X_i - X_j||^2 for the n rows of X (row-major, d columns);
// computed from coordinate differences (exact zero diagonal, no cancellation).
void squared_distance_matrix(std::span<const double> X, std::size_t n, std::size_t d, std::span<double> S);

// The same matrix for X, reusing an earlier one: prev_S is the matrix of
// prev_X, and row r of X was row map[r] of prev_X (map empty: the identity).
// Entries between two rows bitwise equal to their earlier rows are copied,
// the others computed as squared_distance_matrix does, so S is bit for bit
// what squared_distance_matrix(X) gives, at the cost of the changed rows only.
// S must not alias prev_S. `same` is scratch (resized to n on demand).
// Returns the number of rows recomputed.
std::size_t update_squared_distance_matrix(std::span<const double> X, std::span<const double> prev_X,
                                           std::span<const double> prev_S, std::span<const std::size_t> map,
                                           std::size_t n, std::size_t d, std::span<double> S,
                                           std::vector<unsigned char>& same);

// Writes out (size d) = n_i as defined above. P row-major (n rows), F size n,
// dist_row size n, 1 <= k <= n. `scratch` is resized to n on demand (no
// allocation once it has that size).
void attraction_repulsion(std::span<const double> P, std::size_t d, std::span<const double> F, std::size_t i,
                          std::size_t k, std::span<const double> dist_row, double scale, std::span<double> out,
                          std::vector<double>& scratch);

// The (k+1)-th smallest value of a (0-based k < a.size()), i.e. what
// std::nth_element would put at position k; reorders a. NaN-free input.
double kth_smallest(std::span<double> a, std::size_t k);

// The k nearest rows of a distance row: the first k indices of a stable
// ascending sort (ties by index), written to out[0..k) in that order.
// `scratch` is resized to the row length on demand.
void nearest_neighbours(std::span<const double> dist_row, std::size_t k, std::span<std::size_t> out,
                        std::vector<std::size_t>& scratch);

}  // namespace mh
