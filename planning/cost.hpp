// The local path evaluator of ../shared/specs/uav.md section 3 (Eqs. 10-24):
// Cost(P, Delta) = C1 + C2 + C3 + C4 + C5 + C6 for one candidate step of one
// UAV, as an mh::Problem in the decision (l, theta, phi) so that every
// registered optimizer can minimise it (section 4).
//
//   C1 path length (Eqs. 12-14, typos fixed)     C4 region bounds (Eqs. 19-20)
//   C2 terrain (Eqs. 15-16, first case fixed)    C5 other UAVs' segments (Def. 1, Eqs. 21-22)
//   C3 static cylinders (Eqs. 17-18)             C6 pre-avoidance probes (Eqs. 23-24)
//
// Profiles (section 3.7): `paper` (default), `released_code` (the authors'
// mycost.m: l_max-long corridor and probes, k = 1 + 3 |P - E|_h / D_ref,h, no
// C4 margin) and `paper_literal` (Eq. 13 as printed, reference only: stalls).
//
// Hot-loop design. The constructor freezes the per-plan context: a patch of
// the planning DGM covering every cell a ball can reach (l_max (1 + Pal) from
// P, plus 2 cells), the cylinders and temporary segments that can reach a ball
// (all others contribute exactly 0 and are dropped), and the derived
// constants. An evaluation allocates nothing: it lays the main corridor and
// the Q probes out as a 21 x 12 array of ball centres (lane 0 the corridor,
// lanes 1..Q the probes, spare lanes parked at P'), computes every per-ball
// term with vectorisable branch-free loops (squared distances decide; a square
// root only for C3 balls inside a cylinder, which take a scalar second pass)
// and sums each lane's balls in order n = 1..N. evaluate_batch() runs the same
// kernel per point, so it is bit-identical to evaluate(). On x86-64 CPUs with
// AVX2 the same kernel compiled for AVX2 runs (4-wide vectors, no FMA, no
// reassociation: the same bits; see kernel_isa()).
//
// Numerical rules (section 3.8): l, theta clamped, phi wrapped; D in C3 guarded
// by max(D, 1e-6); D_ref >= 1. Summation order, which fixes the bits: per ball
// C3 adds the cylinders in index order; each of C2, C3, C4 is the sum over the
// balls n = 1..N; C4 per ball is (LBx + UBx) + (LBy + UBy) + (LBh + UBh); C5
// is (number of ball-segment pairs closer than the threshold) * Punish^2
// (exact: a sum of equal terms); C6 = sum over q = 1..Q of Paw_q (C2_q + C3_q +
// C4_q); the total is ((((C1 + C2) + C3) + C4) + C5) + C6. The band tests
// D > T compare D^2 with T^2 (equivalent up to the last bit at the boundary).
#pragma once

#include <array>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "optimizers/problem.hpp"
#include "planning/dgm.hpp"
#include "planning/obstacles.hpp"
#include "planning/uav_model.hpp"

namespace mh::uav {

enum class Profile { Paper, ReleasedCode, PaperLiteral };
// "paper", "released_code", "paper_literal"; parse throws std::invalid_argument.
Profile parse_profile(std::string_view s);
std::string_view to_string(Profile p) noexcept;

inline constexpr int kMaxBalls = 32;            // corridor balls N <= 32
inline constexpr int kLanes = 12;               // the main corridor + up to 11 probes
inline constexpr int kMaxProbes = kLanes - 1;

// Every constant of the evaluator (Table 7 decoded, Table P).
struct CostParams {
    Profile profile = Profile::Paper;
    double punish = 5000;        // Pi, the penalty unit
    double h_safe = 20;          // H_safe: safe height above the planning DGM (C2)
    double ground_factor = 100;  // C2 factor at or below ground level: factor (H_safe + |dH|) Pi
    double alpha = 1;            // alpha of C3
    double r_safe = -1;          // R_safe, the C3 warning band; < 0 means R_safe = R (the UAV radius)
    double l_safe = 3;           // L_safe of C5: threshold L_safe + R + R_k
    int balls = 21;              // N, balls per corridor (both end points included)
    int probes = 10;             // Q, pre-avoidance probes (0 turns C6 off)
    double pal = 0.5;            // Pal, maximum detection ratio of the probes
    // Paw_q, q = 1..Q (5 x 0.02 and 5 x 0.002; the tenth, missing in Table 7, from RC).
    std::array<double, kMaxProbes> paw = {0.02, 0.02, 0.02, 0.02, 0.02, 0.002, 0.002, 0.002, 0.002, 0.002, 0.0};
    MotionLimits motion;         // l in [l_min, l_max] = [2, 10]
    double inside_guard = 1e-6;  // C3 inside case uses max(D, inside_guard)
    double dref_min = 1;         // D_ref = max(|S - E0|, dref_min)
    double rc_gain = 3;          // released_code: k = 1 + rc_gain |P - E|_h / D_ref,h

    // Throws std::invalid_argument naming the offending parameter.
    void validate() const;
};

// The frozen context of one local plan.
struct PlanContext {
    Vec3 position;                       // P, the UAV at the start of the step
    Vec3 start;                          // S
    Vec3 target;                         // E
    std::optional<Vec3> initial_target;  // E0 for D_ref (moving targets); default E
    double radius = 3;                   // R
    std::vector<TempObstacle> temporary; // visible temporary obstacles of this step
};

struct CostTerms {
    double c1 = 0, c2 = 0, c3 = 0, c4 = 0, c5 = 0, c6 = 0;
    double total = 0;  // the value evaluate() returns, bit for bit
};

class LocalPathCost final : public Problem {
public:
    // Copies what it needs (the DGM patch, the nearby obstacles): the world
    // need not outlive the evaluator. Throws std::invalid_argument for invalid
    // parameters or a non-finite context.
    LocalPathCost(std::string name, const Dgm& planning, std::span<const Cylinder> cylinders, const Box& region,
                  const PlanContext& context, const CostParams& params = {});

    // f(l, theta, phi); a non-finite coordinate gives +infinity.
    double evaluate(std::span<const double> x) const override;
    void evaluate_batch(std::span<const double> xs, std::span<double> out) const override;

    // The six terms of f(x); throws std::invalid_argument for a non-finite x.
    CostTerms terms(std::span<const double> x) const;
    // The terms for a displacement given directly (tests); 0 < |d| <= l_max required.
    CostTerms terms_for_displacement(Vec3 d) const;
    // The displacement of a decision after the clamping of section 3.8.
    Vec3 displacement_of(std::span<const double> x) const noexcept;

    // The kernel evaluate() runs: "avx2" on x86-64 CPUs with AVX2 (not in the
    // MHBENCH_PORTABLE build), else "generic". Both give the same bits.
    static std::string_view kernel_isa() noexcept;
    // f(x) by the generic (baseline x86-64) kernel whatever the CPU, for the
    // test that both kernels agree bit for bit.
    double evaluate_generic(std::span<const double> x) const;

    const CostParams& params() const noexcept { return params_; }
    Vec3 position() const noexcept { return p_; }
    std::size_t nearby_cylinders() const noexcept { return cyl_.size(); }
    std::size_t nearby_segments() const noexcept { return seg_.size(); }

    static std::vector<double> lower_bounds(const CostParams& p) { return {p.motion.l_min, 0.0, -kPi}; }
    static std::vector<double> upper_bounds(const CostParams& p) { return {p.motion.l_max, kPi, kPi}; }

private:
    struct NearCylinder {
        double cx, cy, tin2, tout2;
    };
    struct NearSegment {
        Vec3 a, b, v;
        double vv, thr2;
    };
    double kernel(Vec3 d, CostTerms* terms) const noexcept;
    double kernel_avx2(Vec3 d, CostTerms* terms) const noexcept;
    double kernel_body(Vec3 d, CostTerms* terms) const noexcept;

    CostParams params_;
    Vec3 p_, e_;
    double radius_ = 0;
    double d_ref_ = 1;
    double k_rc_ = 1;
    double punish2_ = 0;
    double alpha2_ = 1;
    double c4_margin_ = 0;
    double reach_ = 0;
    std::array<double, 3> box_lo_{}, box_hi_{};  // LB + margin, UB - margin (the tests)
    std::array<double, 3> box_ub_{};             // UB (the value term (a - UB) + margin)
    std::array<double, kMaxBalls> frac_{};       // (n - 1) / (N - 1)
    std::array<double, kLanes> probe_scale_{};   // Pal q / Q
    // The DGM patch: cells [i_lo, i_hi] x [j_lo, j_hi] (1-based), x-major.
    std::vector<double> patch_;
    double patch_max_ = 0;
    int i_lo_ = 1, i_hi_ = 1, j_lo_ = 1, j_hi_ = 1, patch_ny_ = 1;
    std::vector<NearCylinder> cyl_;
    std::vector<NearSegment> seg_;
};

}  // namespace mh::uav
