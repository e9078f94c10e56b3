// The attraction-repulsion operator; see attraction_repulsion.hpp.
#include "optimizers/attraction_repulsion.hpp"

#include <algorithm>
#include <cstring>
#include <numeric>

namespace mh {

double kth_smallest(std::span<double> a, std::size_t k) {
    // Quickselect with a branch-free Lomuto partition (always swap, advance on
    // the comparison): no mispredicted branch per element, which is what makes
    // std::nth_element slow on short rows. Equal keys are split off by a
    // second pass, so every round makes progress. Small ranges: insertion sort.
    std::size_t lo = 0, hi = a.size();
    while (hi - lo > 16) {
        const std::size_t mid = lo + (hi - lo) / 2;
        const double x = a[lo], y = a[mid], z = a[hi - 1];
        const double pivot = std::max(std::min(x, y), std::min(std::max(x, y), z));  // median of three
        std::size_t store = lo;
        for (std::size_t i = lo; i < hi; ++i) {
            const double v = a[i];
            a[i] = a[store];
            a[store] = v;
            store += v < pivot;
        }
        if (k < store) {
            hi = store;
            continue;
        }
        std::size_t equal_end = store;  // [store, equal_end) == pivot
        for (std::size_t i = store; i < hi; ++i) {
            const double v = a[i];
            a[i] = a[equal_end];
            a[equal_end] = v;
            equal_end += v <= pivot;
        }
        if (k < equal_end) return pivot;
        lo = equal_end;
    }
    for (std::size_t i = lo + 1; i < hi; ++i) {
        const double v = a[i];
        std::size_t j = i;
        for (; j > lo && a[j - 1] > v; --j) a[j] = a[j - 1];
        a[j] = v;
    }
    return a[k];
}

namespace {

// ||a - b||^2 summed in coordinate order: the one expression of every entry.
double squared_distance(const double* a, const double* b, std::size_t d) {
    double s = 0.0;
    for (std::size_t c = 0; c < d; ++c) {
        const double t = a[c] - b[c];
        s += t * t;
    }
    return s;
}

}  // namespace

void squared_distance_matrix(std::span<const double> X, std::size_t n, std::size_t d, std::span<double> S) {
    for (std::size_t i = 0; i < n; ++i) {
        S[i * n + i] = 0.0;
        const double* xi = X.data() + i * d;
        for (std::size_t j = i + 1; j < n; ++j) {
            const double s = squared_distance(xi, X.data() + j * d, d);
            S[i * n + j] = s;
            S[j * n + i] = s;
        }
    }
}

std::size_t update_squared_distance_matrix(std::span<const double> X, std::span<const double> prev_X,
                                           std::span<const double> prev_S, std::span<const std::size_t> map,
                                           std::size_t n, std::size_t d, std::span<double> S,
                                           std::vector<unsigned char>& same) {
    same.resize(n);  // no allocation once sized
    std::size_t recomputed = 0;
    for (std::size_t r = 0; r < n; ++r) {
        const std::size_t src = map.empty() ? r : map[r];
        same[r] = std::memcmp(X.data() + r * d, prev_X.data() + src * d, d * sizeof(double)) == 0 ? 1 : 0;
        recomputed += same[r] ? 0 : 1;
    }
    for (std::size_t r = 0; r < n; ++r) {
        S[r * n + r] = 0.0;
        const double* xr = X.data() + r * d;
        const std::size_t src_r = map.empty() ? r : map[r];
        for (std::size_t s = r + 1; s < n; ++s) {
            // Bitwise equal rows give the same value; (a - b)^2 == (b - a)^2
            // exactly, so the pair's orientation in prev_S does not matter.
            const double v = same[r] && same[s] ? prev_S[src_r * n + (map.empty() ? s : map[s])]
                                                : squared_distance(xr, X.data() + s * d, d);
            S[r * n + s] = v;
            S[s * n + r] = v;
        }
    }
    return recomputed;
}

void attraction_repulsion(std::span<const double> P, std::size_t d, std::span<const double> F, std::size_t i,
                          std::size_t k, std::span<const double> dist_row, double scale, std::span<double> out,
                          std::vector<double>& scratch) {
    const std::size_t n = F.size();
    std::fill(out.begin(), out.end(), 0.0);
    const double dmax = *std::max_element(dist_row.begin(), dist_row.end());
    if (!(dmax > 0.0) || k <= 1) return;  // degenerate row (AROA.md 5.1), or only i itself
    // Membership in the first k of a stable ascending sort: every entry below
    // the k-th smallest value, and of the entries equal to it the lowest-index
    // ones, as many as fit. One selection on the plain values finds it.
    const bool everyone = k >= n;
    double threshold = dmax;
    std::size_t ties_left = n;
    if (!everyone) {
        scratch.assign(dist_row.begin(), dist_row.end());  // no allocation once sized
        threshold = kth_smallest(scratch, k - 1);
        std::size_t below = 0;
        for (double v : dist_row) below += v < threshold;
        ties_left = k - below;
    }
    // Pass 1: the scalar weight of every j (0 outside the neighbourhood), into
    // scratch (the selection copy is no longer needed). Nearly branch-free.
    scratch.resize(n);
    const double fi = F[i];
    for (std::size_t j = 0; j < n; ++j) {
        const double dj = dist_row[j];
        bool in = everyone || dj < threshold;
        if (!everyone && dj == threshold && ties_left > 0) {  // rare: ties at the threshold
            in = true;
            --ties_left;
        }
        const double s = static_cast<double>(F[j] > fi) - static_cast<double>(F[j] < fi);
        scratch[j] = in ? scale * s * (1.0 - dj / dmax) : 0.0;
    }
    // Pass 2: out = sum_j (p_i - p_j) w_j in index order; j = i adds exactly 0.
    const double* pi = P.data() + i * d;
    for (std::size_t j = 0; j < n; ++j) {
        const double w = scratch[j];
        const double* pj = P.data() + j * d;
        for (std::size_t c = 0; c < d; ++c) out[c] += (pi[c] - pj[c]) * w;
    }
}

void nearest_neighbours(std::span<const double> dist_row, std::size_t k, std::span<std::size_t> out,
                        std::vector<std::size_t>& scratch) {
    const std::size_t n = dist_row.size();
    k = std::min(k, n);
    scratch.resize(n);
    std::iota(scratch.begin(), scratch.end(), std::size_t{0});
    auto less = [&](std::size_t a, std::size_t b) {
        return dist_row[a] < dist_row[b] || (dist_row[a] == dist_row[b] && a < b);
    };
    std::partial_sort(scratch.begin(), scratch.begin() + static_cast<std::ptrdiff_t>(k), scratch.end(), less);
    std::copy_n(scratch.begin(), k, out.begin());
}

}  // namespace mh
