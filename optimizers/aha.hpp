// AHA, the Artificial Hummingbird Algorithm (Zhao, Wang and Mirjalili 2022):
// the pieces of optimizers/aha.cpp that the tests call directly. Section
// numbers (§) refer to ../shared/specs/algorithms/AHA.md.
#pragma once

#include <cstdint>
#include <span>
#include <vector>

#include "optimizers/context.hpp"
#include "optimizers/rng.hpp"

namespace mh::aha {

// The visit table of §4 step 3: an N x N matrix of non-negative integers whose
// diagonal is excluded ("null" in the reference) from every read and write.
// Row i belongs to hummingbird i; VT[i][j] counts the iterations since i last
// visited food source j. The row maxima over the off-diagonal entries are
// cached, so every operation is O(N) (the reference recomputes them, O(N^2)).
class VisitTable {
public:
    explicit VisitTable(int n);

    int size() const noexcept { return n_; }
    std::int64_t at(int i, int j) const;  // i != j
    void set(int i, int j, std::int64_t v);  // i != j (for tests)
    // max over j != i of VT[i][j].
    std::int64_t row_max(int i) const { return rowmax_[static_cast<std::size_t>(i)]; }

    // §5.1(c) step 1: the entries of row i with the row maximum; among several
    // the one with the smallest fit (strict <, so the smallest index on ties).
    int target(int i, std::span<const double> fit) const;

    // §5.1(c) steps 5-6: after guided foraging of i towards tar.
    void after_guided(int i, int tar, bool improved);
    // §5.1(d) steps 3-4: after territorial foraging of i.
    void after_territorial(int i, bool improved);
    // §5.2 step 4: after migration replaced source w.
    void after_migration(int w);

private:
    void increment_row(int i);             // VT[i][j] += 1 for all j != i
    void recompute_row_max(int i);
    void make_most_attractive(int i);      // VT[k][i] = max_l!=k VT[k][l] + 1 for all k != i
    std::size_t idx(int i, int j) const { return static_cast<std::size_t>(i) * static_cast<std::size_t>(n_) + static_cast<std::size_t>(j); }

    int n_;
    std::vector<std::int64_t> v_;
    std::vector<std::int64_t> rowmax_;
};

// T_max: the largest T >= 0 with N + N T + floor(T / (2N)) <= max_fes (§3).
long long iterations(long long max_fes, long long n);

// Whether 1-based iteration it ends with migration foraging: it mod 2N == 0 (§5.2).
bool is_migration_iteration(long long it, long long n);

// Evaluations after T iterations: N + N T + floor(T / (2N)) (§2).
long long evaluations(long long t, long long n);

// The flight kind of §5.1(a), in the reference's order of tests.
enum class Flight { Diagonal, Axial, Omnidirectional };

// Draws the flight direction vector Dv (0/1 entries, size D) as in §5.1(a):
// r, then for diagonal flight a permutation and u, for axial flight u.
Flight direction(Rng& rng, std::span<double> dv);

// "SpaceBound" (§6): draws D uniforms (always, as the reference does) and
// re-samples every component of v outside [lb, ub] from them.
void space_bound(Rng& rng, std::span<double> v, std::span<const double> lb, std::span<const double> ub);

// What one hummingbird did in a foraging sweep (for tests).
struct Step {
    int i = 0;
    bool guided = false;
    int target = -1;  // guided foraging only
    Flight flight = Flight::Axial;
    std::vector<double> dv, x_before, candidate;  // candidate after SpaceBound
    double f = 0;
    bool improved = false;
};

// One run of AHA on a context, split so tests can drive it: initialise(),
// then iterate(It) for It = 1, 2, ... (sweep, then migration when due).
class Engine {
public:
    Engine(EvalContext& ctx, double p_guided);

    bool initialise();               // §4: N evaluations, visit table
    bool sweep();                    // §5.1: N evaluations, sequential and in place
    int migrate();                   // §5.2: 1 evaluation; returns the replaced index (-1: budget gone)
    bool iterate(long long it);      // sweep, then migrate if It mod 2N = 0; false if the budget ran out

    std::span<const double> x(std::size_t i) const { return std::span<const double>(x_).subspan(i * d_, d_); }
    double fit(std::size_t i) const { return fit_[i]; }
    std::span<const double> fitness() const { return fit_; }
    const VisitTable& table() const { return vt_; }
    VisitTable& table() { return vt_; }

    std::vector<Step>* steps = nullptr;  // if set, receives every foraging step
    std::vector<long long>* migrations = nullptr;  // if set, receives the iterations that migrated

private:
    EvalContext& ctx_;
    double p_guided_;
    std::size_t n_, d_;
    std::vector<double> x_, fit_, dv_, v_;
    VisitTable vt_;
};

}  // namespace mh::aha
