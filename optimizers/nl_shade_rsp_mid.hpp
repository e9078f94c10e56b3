// NL-SHADE-RSP-MID (Biedrzycki, Arabas, Warchulski, CEC 2022), following
// ../shared/specs/algorithms/NL-SHADE-RSP-MID.md: NL-SHADE-RSP with the
// midpoint of the trials (a k-means split in two), restarts on stagnation of
// the midpoint or on trials stuck at the bound, and resampling of infeasible
// trials; the submitted C++ code, with the spec's section-7 alternatives as
// parameters.
#pragma once

#include <span>

#include "optimizers/nl_shade_common.hpp"
#include "optimizers/optimizer.hpp"

namespace mh {

namespace rspmid {

// Restart-cycle size (M §3): the homographic curve through P at tau = 0 and
// m at tau = 1, evaluated at tau; P <= m gives m. Not clipped.
int homographic_size(int p, int m, double c, double tau);

// Two-means of n points (rows of `data`, dimension d) as M §6.5 (mlpack's
// defaults): initial centroids two points drawn with replacement, Lloyd
// iterations with the max-variance empty-cluster repair, stop when the
// centroid shift norm <= tol or after max_iter iterations. Writes the
// centroids (2 x d) and the final labels (nearest centroid, ties to 0).
// `scratch` needs 2 d doubles.
void two_means(Rng& rng, std::span<const double> data, int n, int d, double tol, int max_iter,
               std::span<double> centroids, std::span<int> labels, std::span<double> scratch);

// The binomial crossover rate for a trial built after nfe evaluations (M §3):
// 0 up to t_b max_fes, then (nfe / max_fes - t_b) / (1 - t_b).
double binomial_rate(double nfe, long long max_fes, double t_b);

// The archive-use probability after a selection (M §6.2): gain_a over the n_a
// successful archive users, gain_p over the other n - n_a slots.
double archive_probability(double gain_a, int n_a, double gain_p, int n, double p_min, double p_max);

// The first row of rows[0..n) (dimension d) nearest to `point` (squared
// Euclidean distance, first minimum).
std::size_t nearest_row(std::span<const double> rows, int n, std::span<const double> point);

// Mean silhouette score of a two-cluster labelling (M §6.5); 0 if a cluster is empty.
double silhouette(std::span<const double> data, int n, int d, std::span<const int> labels);

}  // namespace rspmid

class NlShadeRspMid final : public Optimizer {
public:
    static AlgorithmInfo info();
    explicit NlShadeRspMid(const Params& p);
    void minimise(EvalContext& ctx) override;

    // Tests only: a record per generation (allocates).
    void set_trace(nlshade::GenerationTrace* trace) { trace_ = trace; }

private:
    std::string init_population_;
    int n_min_, restart_pop_, restart_min_pop_, memory_per_dim_, retry_cap_, resample_keep_, resample_max_;
    int bound_gens_, stag_gens_, kmeans_min_pop_, kmeans_max_iter_;
    double restart_shape_, mf0_, mcr0_, f_scale_, cr_sd_, reset_value_, eps_mean_, mean_fallback_, r_arc_;
    double pa0_, pa_min_, pa_max_, p_b0_, p_b1_, k_rank_, p_exp_, t_b_, stag_tol_, silhouette_factor_, kmeans_tol_;
    bool kmeans_split_, mid_of_population_, mid_target_parent_, stag_lag_, bound_on_individual_, closed_form_;
    bool worst_exact_, side_effects_code_, gain_abs_;
    nlshade::GenerationTrace* trace_ = nullptr;
};

}  // namespace mh
