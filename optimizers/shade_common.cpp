#include "optimizers/shade_common.hpp"

#include <algorithm>
#include <cstring>
#include <numeric>
#include <stdexcept>

#include <fmt/format.h>

namespace mh::shade {

ParamSpec population_rule_param() {
    return ParamSpec::choice("init_population", "framework", {"framework", "18D"},
                             "N_init: framework = the population the caller passes (the seed paper's comparison "
                             "used N = 100), 18D = round(18 D) as in the reference programs");
}

ParamSpec schedule_budget_param() {
    return ParamSpec::integer("schedule_max_fes", 0, 0, 1000000000000000LL,
                              "budget the LPSR plan and the half-budget switch are scheduled for; 0 = the run's "
                              "budget (spec); > 0 = this many evaluations while the run stops at its own budget "
                              "(spec section 8 variant: 100000 = 10,000 D of an unadapted CEC 2017 wrapper at D = 10)");
}

int initial_population(const std::string& rule, int framework_population, int dim) {
    // "<k>D" (18D, 23D, 5D, ...): round(k D); anything else: the framework's N.
    if (rule.size() >= 2 && rule.back() == 'D') return round_int(std::stod(rule.substr(0, rule.size() - 1)) * dim);
    return framework_population;
}

int checked_initial_population(const char* algorithm, const std::string& rule, int framework_population, int dim,
                               int n_min) {
    const int n_init = initial_population(rule, framework_population, dim);
    if (n_init < std::max(4, n_min))
        throw std::invalid_argument(fmt::format("{}: initial population {} is below N_min = {} (at least 4)", algorithm,
                                                n_init, std::max(4, n_min)));
    return n_init;
}

int lpsr_planned_size(int n_init, int n_min, long long max_fes, long long nfes) {
    const double slope = static_cast<double>(n_min - n_init) / static_cast<double>(max_fes);
    return round_int(slope * static_cast<double>(nfes) + n_init);
}

int lpsr_next_size(int n_g, int n_init, int n_min, long long max_fes, long long nfes) {
    const int plan = lpsr_planned_size(n_init, n_min, max_fes, nfes);
    if (n_g <= plan) return n_g;
    return std::min(n_g, std::max(plan, n_min));  // n_red at most N_g - N_min
}

std::vector<int> lpsr_generation_sizes(int n_init, int n_min, long long max_fes) {
    std::vector<int> sizes;
    long long nfes = n_init;
    int n = n_init;
    while (nfes < max_fes) {
        sizes.push_back(n);
        nfes += n;
        n = lpsr_next_size(n, n_init, n_min, max_fes, nfes);
    }
    return sizes;
}

long long lpsr_generation_count(int n_init, int n_min, long long max_fes) {
    long long g = 0;
    long long nfes = n_init;
    int n = n_init;
    while (nfes < max_fes) {
        ++g;
        nfes += n;
        n = lpsr_next_size(n, n_init, n_min, max_fes, nfes);
    }
    return g;
}

int remove_worst(std::span<double> x, std::span<double> fit, int n, int dim, int count, WorstTie tie,
                 std::span<int> carry) {
    const auto d = static_cast<std::size_t>(dim);
    for (int c = 0; c < count && n > 0; ++c) {
        int w = 0;
        for (int i = 1; i < n; ++i) {
            const double fi = fit[static_cast<std::size_t>(i)];
            const double fw = fit[static_cast<std::size_t>(w)];
            // LowestIndex: fi strictly worse; HighestIndex: fi at least as bad.
            const bool take = tie == WorstTie::LowestIndex ? fitness_less(fw, fi) : !fitness_less(fi, fw);
            if (take) w = i;
        }
        const auto uw = static_cast<std::size_t>(w);
        const auto un = static_cast<std::size_t>(n);
        std::memmove(x.data() + uw * d, x.data() + (uw + 1) * d, (un - uw - 1) * d * sizeof(double));
        std::memmove(fit.data() + uw, fit.data() + uw + 1, (un - uw - 1) * sizeof(double));
        if (!carry.empty()) std::memmove(carry.data() + uw, carry.data() + uw + 1, (un - uw - 1) * sizeof(int));
        --n;
    }
    return n;
}

int remove_worst_stale_scan(std::span<double> x, std::span<double> fit, int n, int dim, int count) {
    const auto d = static_cast<std::size_t>(dim);
    const auto un = static_cast<std::size_t>(n);
    for (int c = 0; c < count; ++c) {
        std::size_t w = 0;
        for (std::size_t i = 1; i < un; ++i)
            if (fitness_less(fit[w], fit[i])) w = i;
        std::memmove(x.data() + w * d, x.data() + (w + 1) * d, (un - w - 1) * d * sizeof(double));
        std::memmove(fit.data() + w, fit.data() + w + 1, (un - w - 1) * sizeof(double));
    }
    return std::max(n - count, 0);
}

void sort_by_fitness(std::span<const double> fit, std::span<int> order) {
    std::iota(order.begin(), order.end(), 0);
    std::sort(order.begin(), order.end(), [&](int a, int b) {
        const double fa = fit[static_cast<std::size_t>(a)], fb = fit[static_cast<std::size_t>(b)];
        if (fitness_less(fa, fb)) return true;
        if (fitness_less(fb, fa)) return false;
        return a < b;
    });
}

int pbest_count(double p, int n) { return std::min(n, std::max(2, round_int(p * n))); }

double weighted_lehmer_mean(std::span<const double> values, std::span<const double> delta) {
    const std::size_t n = values.size();
    double total = 0;
    for (double v : delta) total += v;
    const bool usable = total > 0 && std::isfinite(total);
    double num = 0, den = 0;
    for (std::size_t k = 0; k < n; ++k) {
        const double w = usable ? delta[k] / total : 1.0 / static_cast<double>(n);
        num += w * values[k] * values[k];
        den += w * values[k];
    }
    if (den == 0) return std::numeric_limits<double>::quiet_NaN();
    return num / den;
}

double generalized_lehmer_mean(std::span<const double> values, std::span<const double> delta, double p, double m,
                               double eps, double fallback) {
    double total = 0;
    for (double v : delta) total += v;
    const bool usable = total > 0 && std::isfinite(total);
    const std::size_t n = values.size();
    double num = 0, den = 0;
    for (std::size_t k = 0; k < n; ++k) {
        const double w = usable ? delta[k] / total : 1.0 / static_cast<double>(n);
        num += w * std::pow(values[k], p);
        den += w * std::pow(values[k], p - m);
    }
    if (!(std::fabs(den) > eps)) return fallback;
    return num / den;
}

double updated_slot_with_terminal(double old, std::span<const double> values, std::span<const double> delta,
                                  TerminalRule rule) {
    if (rule != TerminalRule::Reset) {  // Sticky, and Averaged before its averaging
        if (old == kTerminal) return kTerminal;
        if (*std::max_element(values.begin(), values.end()) == 0) return kTerminal;
        return weighted_lehmer_mean(values, delta);
    }
    const double m = weighted_lehmer_mean(values, delta);  // NaN iff Sum w v == 0
    return std::isnan(m) ? kTerminal : m;
}

int SuccessMemory::update(std::span<const double> s_f, std::span<const double> s_cr, std::span<const double> delta) {
    if (s_f.empty()) return -1;
    const auto k = static_cast<std::size_t>(k_);
    const double old_f = mf_[k], old_cr = mcr_[k];
    mf_[k] = weighted_lehmer_mean(s_f, delta);
    mcr_[k] = updated_slot_with_terminal(old_cr, s_cr, delta, rule_);
    if (rules_.average_with_old) {
        mf_[k] = (mf_[k] + old_f) / 2;
        if (rule_ == TerminalRule::Averaged || mcr_[k] != kTerminal) mcr_[k] = (mcr_[k] + old_cr) / 2;
    }
    const int written = k_;
    k_ = (k_ + 1) % (size() - rules_.fixed_tail);
    return written;
}

void Archive::insert_lshade(Rng& rng, std::span<const double> x) {
    if (capacity_ <= 1) return;  // the reference inserts only when A_max > 1
    std::size_t slot;
    if (size_ < capacity_) {
        slot = static_cast<std::size_t>(size_++);
    } else {
        slot = rng.below(static_cast<std::size_t>(capacity_));
    }
    std::copy(x.begin(), x.end(), rows_.begin() + static_cast<std::ptrdiff_t>(slot * static_cast<std::size_t>(dim_)));
}

void Archive::insert_fitness_aware(Rng& rng, std::span<const double> x, double fx) {
    std::size_t slot;
    if (size_ < capacity_) {
        slot = static_cast<std::size_t>(size_++);
    } else {
        if (capacity_ <= 0) return;
        const auto cap = static_cast<std::size_t>(capacity_);
        slot = rng.below(cap);
        for (int probe = 0; probe < capacity_ && fit_[slot] < fx; ++probe) slot = rng.below(cap);
    }
    fit_[slot] = fx;
    std::copy(x.begin(), x.end(), rows_.begin() + static_cast<std::ptrdiff_t>(slot * static_cast<std::size_t>(dim_)));
}

void Archive::append_unique(std::span<const double> x) {
    const auto d = static_cast<std::size_t>(dim_);
    for (int a = 0; a < size_; ++a) {
        const double* r = rows_.data() + static_cast<std::size_t>(a) * d;
        std::size_t j = 0;
        while (j < d && r[j] == x[j]) ++j;
        if (j == d) return;  // an exact duplicate: keep the copy already there
    }
    if (size_ >= storage_rows()) throw std::logic_error("shade::Archive: storage too small for append_unique");
    std::copy(x.begin(), x.end(), rows_.begin() + static_cast<std::ptrdiff_t>(static_cast<std::size_t>(size_) * d));
    ++size_;
}

void Archive::shrink_remove_random(Rng& rng, int a_max) {
    capacity_ = std::clamp(a_max, 0, storage_rows());
    const auto d = static_cast<std::size_t>(dim_);
    while (size_ > capacity_) {
        const std::size_t a = rng.below(static_cast<std::size_t>(size_));
        std::memmove(rows_.data() + a * d, rows_.data() + (a + 1) * d,
                     (static_cast<std::size_t>(size_) - a - 1) * d * sizeof(double));
        --size_;
    }
}

void Archive::shrink_truncate(int a_max) {
    capacity_ = std::clamp(a_max, 0, storage_rows());
    if (size_ > capacity_) size_ = capacity_;
}

void Archive::shrink_random(Rng& rng, int a_max) {
    capacity_ = std::clamp(a_max, 0, storage_rows());
    if (size_ <= capacity_) return;
    const auto d = static_cast<std::ptrdiff_t>(dim_);
    for (int i = 0; i < capacity_; ++i) {
        const int j = i + static_cast<int>(rng.below(static_cast<std::size_t>(size_ - i)));
        if (j != i) {
            std::swap_ranges(rows_.begin() + i * d, rows_.begin() + (i + 1) * d, rows_.begin() + j * d);
            std::swap(fit_[static_cast<std::size_t>(i)], fit_[static_cast<std::size_t>(j)]);
        }
    }
    size_ = capacity_;
}

ParamSpec archive_start_rounding_param() {
    return ParamSpec::choice("archive_start_rounding", "round", {"round", "floor"},
                             "archive capacity at the start: round(r_arc N_init) (spec recommendation) or the "
                             "reference's unrounded product, i.e. its floor (spec A8/B9; equal for N_init = 100)");
}

int archive_start_capacity(const std::string& rounding, double r_arc, int n_init) {
    const double a = r_arc * n_init;
    return rounding == "floor" ? static_cast<int>(std::floor(a)) : round_int(a);
}

}  // namespace mh::shade
