// L-SHADE (Tanabe and Fukunaga, CEC 2014), following
// ../shared/specs/algorithms/LSHADE.md: the C++ reference of the CEC 2022
// package (version 1.0), with the spec's section-7 alternatives as parameters.
#pragma once

#include "optimizers/optimizer.hpp"
#include "optimizers/shade_common.hpp"

namespace mh {

class Lshade final : public Optimizer {
public:
    static AlgorithmInfo info();
    explicit Lshade(const Params& p);
    void minimise(EvalContext& ctx) override;

    // Tests only: a record per completed generation (allocates).
    void set_trace(shade::GenerationTrace* trace) { trace_ = trace; }

private:
    std::string init_population_;
    int n_min_, h_;
    double r_arc_, p_, mf0_, mcr0_, f_scale_, cr_sd_;
    bool archive_stores_parent_, pbest_min2_at_start_;
    std::string archive_shrink_, terminal_rule_, archive_rounding_;
    shade::GenerationTrace* trace_ = nullptr;
};

}  // namespace mh
