// Differential-evolution pieces of the EA4eig family (Bujok's cooperative
// models; ../shared/specs/algorithms/EA4eig.md section 5.0), usable by any DE
// that follows that MATLAB code: distinct indices drawn from a shrinking list
// (nahvyb_expt), the "fallback" crossover mask, reflection into the box
// (zrcad), and the Eigen crossover (the coordinate exchange in the basis of
// the covariance of the best individuals).
//
// All randomness comes from the caller's Rng; nothing here allocates after
// construction.
#pragma once

#include <algorithm>
#include <cassert>
#include <cmath>
#include <cstddef>
#include <span>

#include <Eigen/Dense>

#include "optimizers/rng.hpp"

namespace mh::de {

// Distinct indices from {0..n-1} minus an exclusion set, drawn like
// nahvyb_expt: the allowed values in increasing order form a list L; each pick
// takes L[below(|L|)] and erases it. `Picker` holds the exclusions sorted
// (at most kMax of them, the previous picks included).
class Picker {
public:
    static constexpr int kMax = 8;
    explicit Picker(int n) : n_(n) {}
    void exclude(int v) {
        int k = count_;
        assert(k < kMax);
        while (k > 0 && excl_[k - 1] > v) {
            excl_[k] = excl_[k - 1];
            --k;
        }
        excl_[k] = v;
        ++count_;
    }
    // The next pick (it joins the exclusions). Needs n > number of exclusions.
    int pick(Rng& rng) {
        int v = static_cast<int>(rng.below(static_cast<std::size_t>(n_ - count_)));
        for (int k = 0; k < count_; ++k)
            if (v >= excl_[k]) ++v;  // the v-th allowed value, exclusions ascending
        exclude(v);
        return v;
    }

private:
    int n_;
    int excl_[kMax] = {};
    int count_ = 0;
};

// The crossover mask (spec 5.0 "mask"): J = {j : U_j < cr}, one uniform per
// coordinate; if J is empty, J = {below(D)} (code: "fallback"). With
// force_jrand, jrand = below(D) is drawn first and always in J (the classical
// binomial rule). mask[j] = 1: take the donor.
inline void draw_mask(Rng& rng, double cr, bool force_jrand, std::span<unsigned char> mask) {
    const std::size_t d = mask.size();
    if (force_jrand) {
        const std::size_t jrand = rng.below(d);
        for (std::size_t j = 0; j < d; ++j) mask[j] = (rng.uniform() < cr || j == jrand) ? 1 : 0;
        return;
    }
    bool any = false;
    for (std::size_t j = 0; j < d; ++j) {
        mask[j] = rng.uniform() < cr ? 1 : 0;
        any = any || mask[j];
    }
    if (!any) mask[rng.below(d)] = 1;
}

// Reflection into [lb, ub] per coordinate (zrcad): while outside, y > ub ->
// 2 ub - y, y < lb -> 2 lb - y; values on a bound are inside. Guards (not in
// the code, whose loop never ends for huge or infinite values): a non-finite
// coordinate becomes lb + U (ub - lb) (one draw); an excess beyond two widths
// uses the closed form of the same reflection, y = lb + (s <= w ? s : 2w - s)
// with s = (y - lb) mod 2w, w = ub - lb. reflect() returns whether anything
// changed.
inline double reflect_coordinate(Rng& rng, double y, double lb, double ub) {
    if (y >= lb && y <= ub) return y;
    if (!std::isfinite(y)) return rng.uniform(lb, ub);
    const double w = ub - lb;
    if (y > ub + 2 * w || y < lb - 2 * w) {
        double s = std::fmod(y - lb, 2 * w);
        if (s < 0) s += 2 * w;
        return lb + (s <= w ? s : 2 * w - s);
    }
    while (y < lb || y > ub) y = y > ub ? 2 * ub - y : 2 * lb - y;
    return y;
}

inline bool reflect(Rng& rng, std::span<double> y, std::span<const double> lb, std::span<const double> ub) {
    bool changed = false;
    for (std::size_t j = 0; j < y.size(); ++j) {
        const double r = reflect_coordinate(rng, y[j], lb[j], ub[j]);
        changed = changed || r != y[j];
        y[j] = r;
    }
    return changed;
}

// The eigenbasis of the m best individuals (spec 5.0 "eigbasis"): their
// sample covariance S = (X - mean)^T (X - mean) / (m - 1) and its orthonormal
// eigenvectors E (columns, ascending eigenvalues). Storage sized once.
class EigenBasis {
public:
    EigenBasis(int dim, int max_rows)
        : rows_(max_rows, dim), cov_(dim, dim), e_(Eigen::MatrixXd::Identity(dim, dim)), mean_(dim), xp_(dim),
          vp_(dim), solver_(dim) {}

    // rows: the population (n x dim, row-major); order: slot indices sorted by
    // fitness (best first); m >= 2 rows are used.
    void compute(std::span<const double> rows, std::span<const int> order, int m) {
        const auto d = cov_.rows();
        for (int k = 0; k < m; ++k)
            rows_.row(k) = Eigen::Map<const Eigen::RowVectorXd>(
                rows.data() + static_cast<std::size_t>(order[static_cast<std::size_t>(k)]) * static_cast<std::size_t>(d), d);
        auto x = rows_.topRows(m);
        mean_ = x.colwise().mean();
        x.rowwise() -= mean_;
        cov_.noalias() = x.transpose() * x;
        cov_ /= static_cast<double>(m - 1);
        solver_.compute(cov_);
        e_ = solver_.eigenvectors();
    }
    // Tests: set the basis directly.
    void set_basis(const Eigen::MatrixXd& e) { e_ = e; }
    const Eigen::MatrixXd& basis() const { return e_; }
    const Eigen::MatrixXd& covariance() const { return cov_; }

    // y = E y' with y'_j = (E^T v)_j where mask_j, else (E^T x)_j.
    void crossover(std::span<const double> x, std::span<const double> v, std::span<const unsigned char> mask,
                   std::span<double> y) {
        const auto d = e_.rows();
        xp_.noalias() = e_.transpose() * Eigen::Map<const Eigen::VectorXd>(x.data(), d);
        vp_.noalias() = e_.transpose() * Eigen::Map<const Eigen::VectorXd>(v.data(), d);
        for (Eigen::Index j = 0; j < d; ++j)
            if (mask[static_cast<std::size_t>(j)]) xp_(j) = vp_(j);
        Eigen::Map<Eigen::VectorXd>(y.data(), d).noalias() = e_ * xp_;
    }

private:
    Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor> rows_;
    Eigen::MatrixXd cov_, e_;
    Eigen::RowVectorXd mean_;
    Eigen::VectorXd xp_, vp_;
    Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> solver_;
};

}  // namespace mh::de
