#include "optimizers/nl_shade_common.hpp"

#include <algorithm>
#include <cmath>

namespace mh::nlshade {

int nl_size(int n_init, int n_min, long long max_fes, long long nfes) {
    const double t = std::min(1.0, static_cast<double>(nfes) / static_cast<double>(max_fes));
    const int n = shade::round_int(static_cast<double>(n_min - n_init) * std::pow(t, 1.0 - t) + n_init);
    return std::clamp(n, n_min, n_init);
}

std::vector<int> nl_generation_sizes(int n_init, int n_min, long long max_fes, int extra, int split_min) {
    std::vector<int> sizes;
    long long nfes = n_init;
    int n = n_init;
    while (nfes < max_fes) {
        sizes.push_back(n);
        nfes += n + (split_min > 0 && n < split_min ? 1 : extra);
        n = std::min(n, nl_size(n_init, n_min, max_fes, nfes));
    }
    return sizes;
}

int pbest_pool(int n, double p0, double p1, long long max_fes, long long nfes) {
    const double p = p0 + p1 * static_cast<double>(nfes) / static_cast<double>(max_fes);
    const double v = std::max(2.0, static_cast<double>(n) * p);
    return std::clamp(static_cast<int>(std::floor(v)), 1, n);
}

void RankWeights::set(int n, double k) {
    n_ = n;
    double s = 0;
    for (int r = 0; r < n; ++r) {
        s += std::exp(-k * r / n);
        cum_[static_cast<std::size_t>(r)] = s;
    }
}

double RankWeights::probability(int rho) const {
    const auto r = static_cast<std::size_t>(rho);
    const double total = cum_[static_cast<std::size_t>(n_ - 1)];
    return (cum_[r] - (rho > 0 ? cum_[r - 1] : 0.0)) / total;
}

int RankWeights::draw(Rng& rng) const {
    const double u = rng.uniform() * cum_[static_cast<std::size_t>(n_ - 1)];
    const auto end = cum_.begin() + n_;
    const auto it = std::upper_bound(cum_.begin(), end, u);
    return it == end ? n_ - 1 : static_cast<int>(it - cum_.begin());
}

void deal_sorted_cr(std::span<const double> raw, std::span<const int> order, std::span<double> sorted,
                    std::span<double> cr_of) {
    const std::size_t n = raw.size();
    std::copy(raw.begin(), raw.end(), sorted.begin());
    std::sort(sorted.begin(), sorted.begin() + static_cast<std::ptrdiff_t>(n));
    for (std::size_t r = 0; r < n; ++r) cr_of[static_cast<std::size_t>(order[r])] = sorted[r];
}

Donors draw_donors(Rng& rng, int i, int n, std::span<const int> order, int p_num, const RankWeights& weights,
                   int archive_size, double p_archive, const DonorRule& rule) {
    Donors d;
    const auto up = static_cast<std::size_t>(p_num);
    const auto un = static_cast<std::size_t>(n);
    d.pbest = order[rng.below(up)];
    if (rule.strict) {
        while (d.pbest == i) d.pbest = order[rng.below(up)];
        do d.r1 = static_cast<int>(rng.below(un));
        while (d.r1 == i || d.r1 == d.pbest);
    } else {
        for (int k = 0; k < rule.retry_cap && d.pbest == i; ++k) d.pbest = order[rng.below(up)];
        d.r1 = static_cast<int>(rng.below(un));
        for (int k = 0; k < rule.r1_redraws && d.r1 == d.pbest; ++k) d.r1 = static_cast<int>(rng.below(un));
    }
    const double coin = rng.uniform();
    if (coin > p_archive || archive_size == 0) {
        auto bad = [&](int r) { return r == i || r == d.pbest || r == d.r1; };
        d.r2 = order[static_cast<std::size_t>(weights.draw(rng))];
        if (rule.strict) {
            while (bad(d.r2)) d.r2 = order[static_cast<std::size_t>(weights.draw(rng))];
        } else {
            for (int k = 0; k < rule.retry_cap && bad(d.r2); ++k)
                d.r2 = order[static_cast<std::size_t>(weights.draw(rng))];
        }
        d.from_archive = false;
    } else {
        d.r2 = static_cast<int>(rng.below(static_cast<std::size_t>(archive_size)));
        d.from_archive = true;
    }
    return d;
}

void Memory::fill(double mf0, double mcr0) {
    std::fill(mf_.begin(), mf_.end(), mf0);
    std::fill(mcr_.begin(), mcr_.end(), mcr0);
    k_ = 0;
}

int Memory::update(std::span<const double> s_f, std::span<const double> s_cr, std::span<const double> delta,
                   const MeanRule& f_rule, const MeanRule& cr_rule, bool reset, double reset_value) {
    const auto k = static_cast<std::size_t>(k_);
    if (s_f.empty()) {
        if (!reset) return -1;
        mf_[k] = reset_value;
        mcr_[k] = reset_value;
        return k_;
    }
    const double lf = shade::generalized_lehmer_mean(s_f, delta, f_rule.p, f_rule.m, f_rule.eps, f_rule.fallback);
    const double lc = shade::generalized_lehmer_mean(s_cr, delta, cr_rule.p, cr_rule.m, cr_rule.eps, cr_rule.fallback);
    mf_[k] = f_rule.smoothing * mf_[k] + (1 - f_rule.smoothing) * lf;
    mcr_[k] = cr_rule.smoothing * mcr_[k] + (1 - cr_rule.smoothing) * lc;
    const int written = k_;
    k_ = (k_ + 1) % size();
    return written;
}

}  // namespace mh::nlshade
