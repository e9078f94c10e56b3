// EO, the Equilibrium Optimizer (Faramarzi et al. 2020): the pieces of
// optimizers/eo.cpp that the tests call directly. Section numbers (§) refer to
// ../shared/specs/algorithms/EO.md.
#pragma once

#include <array>
#include <span>
#include <vector>

#include "optimizers/rng.hpp"

namespace mh::eo {

// How the four equilibrium candidates are kept (§7.1 item 1).
enum class SlotRule {
    Cascade,  // the authors' code: non-shifting if/else-if cascade, ties ignored (default)
    Top4,     // paper-literal: a sorted list of the 4 best distinct fitness values, with demotion
};

// The four candidate slots of §4 step 2: zero vectors with fitness +inf.
struct Slots {
    explicit Slots(std::size_t dim);

    // Offers one evaluated particle (§5 step 1.3). Returns the slot index
    // (0..3) that took a copy of x, or -1 if none did.
    int offer(std::span<const double> x, double f, SlotRule rule = SlotRule::Cascade);

    // The pool of §5 step 3: the four slots and their componentwise mean,
    // zero slots included. pool[k] has dim entries.
    std::array<std::vector<double>, 5> pool() const;

    std::array<std::vector<double>, 4> pos;
    std::array<double, 4> fit;
};

// The memory-saving step of §5 step 2 on a population C (N x D row-major)
// with fitness fit; first = (it == 0). Afterwards each particle holds the
// better (strictly) of its current and remembered position, and the memory
// holds the result.
void memory_save(std::vector<double>& c, std::vector<double>& fit, std::vector<double>& c_old,
                 std::vector<double>& fit_old, std::size_t dim, bool first);

// t = (1 - it/T)^(a2 * it / T), with the 0-based iteration it (§5 step 4, Eq. 9).
double time_term(long long it, long long t_max, double a2);

// Iteration count T_max = floor(max_fes / N) (§3).
long long iterations(long long max_fes, long long n);

// The constants of the update (§3).
struct Constants {
    double a1 = 2.0;
    double a2 = 1.0;
    double gp = 0.5;
    double v = 1.0;
    bool divide_by_v = false;  // paper's G/(lambda V) instead of the code's (G/lambda) V (§7.1 item 2)
};

// The random numbers one particle draws in §5 step 5.1, in the reference
// order: lambda (D values, open interval), r (D values), the pool index k,
// then r1 and r2.
struct Draws {
    std::vector<double> lambda, r;
    std::size_t k = 0;
    double r1 = 0, r2 = 0;
};
Draws draw(Rng& rng, std::size_t dim);
void draw(Rng& rng, std::size_t dim, Draws& out);  // the same, into reused storage

// The exponential term F (Eq. 11) and the generation rate G (Eqs. 13-15) of
// one particle at position c with equilibrium candidate ceq and time t.
struct Terms {
    std::vector<double> f, g;
};
Terms terms(const Draws& d, std::span<const double> ceq, std::span<const double> c, double t,
            const Constants& k);
void terms(const Draws& d, std::span<const double> ceq, std::span<const double> c, double t, const Constants& k,
           Terms& out);

// The whole update of one particle (§5 steps 5.1-5.6): draws, then
// c <- ceq + (c - ceq) F + (G / lambda) V (1 - F). Not clipped here.
// scratch_d and scratch_t are reused storage.
void update_particle(Rng& rng, std::span<double> c, const std::array<std::vector<double>, 5>& pool, double t,
                     const Constants& k, Draws& scratch_d, Terms& scratch_t);

}  // namespace mh::eo
