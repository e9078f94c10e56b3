// EEFO, Electric Eel Foraging Optimization (../shared/specs/algorithms/EEFO.md),
// split into pieces that tests can drive one at a time. The registered
// optimizer (eefo.cpp) is eefo::run() with the Settings read from its Params.
//
// Section numbers (§) refer to EEFO.md. Eels and dimensions are 0-based, the
// iteration counter It is 1-based (§3), as in the reference.
#pragma once

#include <array>
#include <cstddef>
#include <span>
#include <vector>

#include "optimizers/context.hpp"
#include "optimizers/levy.hpp"
#include "optimizers/rng.hpp"

namespace mh::eefo {

// §7 item 1: choosing resting / migrating / hunting when E <= 1.
enum class PhaseChoice {
    TwoDraw,     // s1 < 1/3 resting, else s2 > 2/3 migrating, else hunting: 1/3, 2/9, 4/9 (reference)
    SingleDraw,  // one r: r < 1/3 resting, r > 2/3 migrating, else hunting: 1/3 each
};
// §7 item 2.
enum class Update {
    Sequential,   // in place: mean, replacement and prey updated eel by eel (reference)
    Synchronous,  // all N candidates from the iteration's start, then greedy selection
};
// §7 item 3: the Z vector of resting and migrating.
enum class ZForm {
    Direct,       // Z_d = x[rn][rd] where dimension d has the bounds of rd, else normalised (default)
    Normalising,  // always Z_d = lb_d + (x[rn][rd] - lb_rd) / (ub_rd - lb_rd) (ub_d - lb_d)
};
// §7 item 5: the random point xr of the interacting phase.
enum class RandomPoint {
    PerDimension,  // xr_d = lb_d + u_d (ub_d - lb_d), one u per dimension (reference)
    Scalar,        // one u for all dimensions (the paper's x_r = Low + r (Up - Low))
};

struct Settings {
    PhaseChoice phase_choice = PhaseChoice::TwoDraw;
    Update update = Update::Sequential;
    ZForm z_form = ZForm::Direct;
    RandomPoint random_point = RandomPoint::PerDimension;
    double levy_beta = 1.5;    // §3 Lévy exponent
    double levy_scale = 0.01;  // §3 Lévy scale (Eq. 26)
};

enum class Phase : int { Interacting, Resting, Migrating, Hunting };
inline constexpr int kPhaseCount = 4;

// §3 T_max = floor((max_fes - N) / N); 0 when max_fes < 2N.
long long iterations(long long max_fes, int n);
// §3 E0(It) = 4 sin(1 - It/T).
double energy_amplitude(double it, double T);
// §5(a) E = E0 ln(1/u), u = 1 - Rng::uniform() in (0, 1]: one draw.
double energy_factor(double E0, Rng& rng);
// §3 α0 = β0 = 2 (e - e^(It/T)).
double scale_amplitude(double it, double T);
// §5(e) hunting: η = exp(r4 (1 - It)/T) cos(2 π r4).
double curling_factor(double r4, double it, double T);
// §5(b) k = ceil(((T - It)/T) u (D - 2) + 2), in {2, .., D}; D >= 2.
int direction_count(double it, double T, int D, double u);
// §5(d) the exploitation phase for E <= 1: one or two uniform draws.
Phase choose_exploitation(PhaseChoice c, Rng& rng);

// §6 "SpaceBound": components outside [lb_d, ub_d] (or NaN) become
// lb_d + u (ub_d - lb_d), one fresh u per such component in index order.
void resample_out_of_range(std::span<double> x, std::span<const double> lb, std::span<const double> ub, Rng& rng);

// The state of one run: eels, their values, the prey (best-so-far), It, T_max.
// The bounds lb, ub are viewed, not copied: they must outlive the Search.
class Search {
public:
    Search(const Settings& s, std::span<const double> lb, std::span<const double> ub, int n, long long t_max);

    int size() const noexcept { return n_; }
    int dim() const noexcept { return d_; }
    std::span<double> row(int i) { return {x_.data() + static_cast<std::size_t>(i) * d_, static_cast<std::size_t>(d_)}; }
    std::span<const double> row(int i) const {
        return {x_.data() + static_cast<std::size_t>(i) * d_, static_cast<std::size_t>(d_)};
    }
    std::span<const double> positions() const noexcept { return x_; }
    double fitness(int i) const { return fit_[static_cast<std::size_t>(i)]; }
    std::span<const double> prey() const noexcept { return prey_; }
    double best_value() const noexcept { return best_f_; }
    const std::vector<unsigned char>& direction() const noexcept { return b_; }  // B of the last candidate
    double energy() const noexcept { return e_; }                                // E of the last candidate

    // §4.1 x_id = lb_d + u (ub_d - lb_d), row by row.
    void initialise_positions(Rng& rng);
    // §4.2 values of the initial eels; prey = last index among the minima (<=).
    void set_initial_values(std::span<const double> f);
    // Marks the positions as changed from outside (tests that edit rows).
    void positions_changed() noexcept { mean_dirty_ = true; }

    // §5: It for the following candidates, and E0 = 4 sin(1 - It/T_max).
    void begin_iteration(long long it);
    // §5(a)-(f) up to the evaluation: eel i's candidate, written to cand.
    Phase candidate(int i, Rng& rng, std::span<double> cand);
    // §5(g) strict greedy replacement, then the prey update (<=) inside it.
    bool select(int i, std::span<const double> cand, double f);
    // §5(c) the mean of the current population (recomputed after any change).
    std::span<const double> mean();
    // §5(e) the Z vector of resting and migrating: draws rn, then rd.
    std::span<const double> make_z(Rng& rng);

private:
    void draw_direction(Rng& rng);
    void area(std::span<const double> centre, double scale,  // centre + scale |other - prey|
              std::span<const double> other, std::span<double> out) const;

    Settings s_;
    std::span<const double> lb_, ub_;
    int n_, d_;
    double t_max_;
    double it_ = 1;
    double e0_ = 0;
    double e_ = 0;
    std::vector<double> x_;  // N x D, row-major
    std::vector<double> fit_;
    std::vector<double> prey_;
    double best_f_;
    std::vector<double> mean_;
    bool mean_dirty_ = true;
    LevyStep levy_;
    std::vector<unsigned char> b_;
    std::vector<int> perm_;
    std::vector<double> z_, r_, h_;  // scratch: Z, resting area, hunting area
};

// Counters of a run, for tests: per phase, and interacting moves per iteration.
struct Stats {
    long long iterations = 0;
    std::array<long long, kPhaseCount> phases{};
    std::vector<long long> interacting_per_iteration;  // index It - 1
};

// A whole run on ctx (§4, §5). Throws std::invalid_argument for N < 2.
void run(const Settings& s, EvalContext& ctx, Stats* stats = nullptr);

}  // namespace mh::eefo
