#include "planning/cost.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include <fmt/format.h>

// `#pragma omp simd` needs -fopenmp-simd, which the bit-portable build
// (MHBENCH_PORTABLE) leaves out; there the loops rely on -O3 alone.
#if defined(MHBENCH_PORTABLE)
#define MH_SIMD
#define MH_SIMD_MIN_MIND2
#else
#define MH_SIMD _Pragma("omp simd")
#define MH_SIMD_MIN_MIND2 _Pragma("omp simd reduction(min : mind2)")
#endif

namespace mh::uav {

Profile parse_profile(std::string_view s) {
    if (s == "paper") return Profile::Paper;
    if (s == "released_code") return Profile::ReleasedCode;
    if (s == "paper_literal") return Profile::PaperLiteral;
    throw std::invalid_argument(
        fmt::format("evaluator profile '{}': expected paper, released_code or paper_literal", s));
}

std::string_view to_string(Profile p) noexcept {
    switch (p) {
        case Profile::Paper: return "paper";
        case Profile::ReleasedCode: return "released_code";
        case Profile::PaperLiteral: return "paper_literal";
    }
    return "?";
}

void CostParams::validate() const {
    auto bad = [](std::string_view name, auto value, std::string_view rule) {
        throw std::invalid_argument(fmt::format("UAV cost parameter {} = {}: {}", name, value, rule));
    };
    auto finite_pos = [&](std::string_view name, double v) {
        if (!(std::isfinite(v) && v > 0)) bad(name, v, "must be finite and > 0");
    };
    auto finite_nonneg = [&](std::string_view name, double v) {
        if (!(std::isfinite(v) && v >= 0)) bad(name, v, "must be finite and >= 0");
    };
    finite_pos("punish", punish);
    finite_nonneg("h_safe", h_safe);
    finite_nonneg("ground_factor", ground_factor);
    finite_pos("alpha", alpha);
    if (!std::isfinite(r_safe)) bad("r_safe", r_safe, "must be finite (< 0 means R)");
    finite_nonneg("l_safe", l_safe);
    if (balls < 2 || balls > kMaxBalls) bad("balls", balls, fmt::format("must be in [2, {}]", kMaxBalls));
    if (probes < 0 || probes > kMaxProbes) bad("probes", probes, fmt::format("must be in [0, {}]", kMaxProbes));
    finite_nonneg("pal", pal);
    for (int q = 0; q < probes; ++q)
        if (!std::isfinite(paw[static_cast<std::size_t>(q)]))
            bad(fmt::format("paw[{}]", q + 1), paw[static_cast<std::size_t>(q)], "must be finite");
    finite_pos("l_min", motion.l_min);
    if (!(std::isfinite(motion.l_max) && motion.l_max >= motion.l_min))
        bad("l_max", motion.l_max, "must be finite and >= l_min");
    finite_pos("inside_guard", inside_guard);
    finite_pos("dref_min", dref_min);
    finite_nonneg("rc_gain", rc_gain);
}

namespace {

bool finite(Vec3 v) { return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z); }

double horizontal_distance(Vec3 a, double x, double y) { return std::hypot(a.x - x, a.y - y); }

}  // namespace

LocalPathCost::LocalPathCost(std::string name, const Dgm& planning, std::span<const Cylinder> cylinders,
                             const Box& region, const PlanContext& c, const CostParams& params)
    : Problem(std::move(name), (params.validate(), lower_bounds(params)), upper_bounds(params), std::nullopt),
      params_(params), p_(c.position), e_(c.target), radius_(c.radius) {
    if (planning.empty()) throw std::invalid_argument("UAV cost: the planning DGM is empty");
    if (!finite(c.position) || !finite(c.start) || !finite(c.target) ||
        (c.initial_target && !finite(*c.initial_target)))
        throw std::invalid_argument("UAV cost: the plan context has a non-finite position, start or target");
    if (!(std::isfinite(c.radius) && c.radius > 0))
        throw std::invalid_argument(fmt::format("UAV cost: radius R = {} must be finite and > 0", c.radius));
    if (!finite(region.lo) || !finite(region.hi))
        throw std::invalid_argument("UAV cost: the region bounds must be finite");

    const Profile prof = params.profile;
    const double R = c.radius;
    const double r_safe = params.r_safe < 0 ? R : params.r_safe;
    const Vec3 e0 = c.initial_target.value_or(c.target);
    d_ref_ = std::max(norm(c.start - e0), params.dref_min);
    const double d_ref_h = std::max(norm_h(c.start - e0), params.dref_min);
    k_rc_ = 1.0 + params.rc_gain * norm_h(c.position - c.target) / d_ref_h;
    punish2_ = params.punish * params.punish;
    alpha2_ = params.alpha * params.alpha;
    c4_margin_ = prof == Profile::ReleasedCode ? 0.0 : R;
    box_lo_ = {region.lo.x + c4_margin_, region.lo.y + c4_margin_, region.lo.z + c4_margin_};
    box_hi_ = {region.hi.x - c4_margin_, region.hi.y - c4_margin_, region.hi.z - c4_margin_};
    box_ub_ = {region.hi.x, region.hi.y, region.hi.z};
    const int N = params.balls;
    for (int n = 0; n < N; ++n) frac_[static_cast<std::size_t>(n)] = static_cast<double>(n) / (N - 1);
    for (int q = 1; q <= params.probes; ++q)
        probe_scale_[static_cast<std::size_t>(q)] = params.pal * (static_cast<double>(q) / params.probes);

    // Every ball centre lies within reach_ of P: the main corridor within l_max,
    // a probe within l_max + Pal l_max.
    reach_ = params.motion.l_max * (1.0 + params.pal);
    constexpr double slack = 1.0;  // metres beyond any ball a dropped object is sure to be

    // The DGM patch.
    const int nx = planning.nx(), ny = planning.ny();
    i_lo_ = std::max(1, cell_index(c.position.x - reach_, nx) - 2);
    i_hi_ = std::min(nx, cell_index(c.position.x + reach_, nx) + 2);
    j_lo_ = std::max(1, cell_index(c.position.y - reach_, ny) - 2);
    j_hi_ = std::min(ny, cell_index(c.position.y + reach_, ny) + 2);
    patch_ny_ = j_hi_ - j_lo_ + 1;
    patch_.resize(static_cast<std::size_t>(i_hi_ - i_lo_ + 1) * static_cast<std::size_t>(patch_ny_));
    for (int i = i_lo_; i <= i_hi_; ++i)
        for (int j = j_lo_; j <= j_hi_; ++j)
            patch_[static_cast<std::size_t>(i - i_lo_) * static_cast<std::size_t>(patch_ny_) +
                   static_cast<std::size_t>(j - j_lo_)] = planning.at(i, j);
    patch_max_ = *std::max_element(patch_.begin(), patch_.end());

    // Cylinders that a ball can reach (band edge R + r + R_safe), in index order.
    for (const auto& cy : cylinders) {
        if (!(std::isfinite(cy.cx) && std::isfinite(cy.cy) && std::isfinite(cy.r) && cy.r >= 0))
            throw std::invalid_argument("UAV cost: a cylinder has a non-finite centre or a negative radius");
        const double tin = R + cy.r, tout = R + cy.r + r_safe;
        if (horizontal_distance(c.position, cy.cx, cy.cy) <= reach_ + tout + slack)
            cyl_.push_back({cy.cx, cy.cy, tin * tin, tout * tout});
    }
    // Temporary segments that a main-corridor ball can come within the C5 threshold of.
    for (const auto& t : c.temporary) {
        if (!finite(t.a) || !finite(t.b) || !(std::isfinite(t.radius) && t.radius >= 0))
            throw std::invalid_argument("UAV cost: a temporary obstacle is non-finite or has a negative radius");
        const double thr = params.l_safe + R + t.radius;
        if (point_segment_distance(c.position, t.a, t.b) < params.motion.l_max + thr + slack) {
            const Vec3 v = t.b - t.a;
            seg_.push_back({t.a, t.b, v, dot(v, v), thr * thr});
        }
    }
}

Vec3 LocalPathCost::displacement_of(std::span<const double> x) const noexcept {
    return displacement(clamp_decision({x[0], x[1], x[2]}, params_.motion));
}

double LocalPathCost::evaluate(std::span<const double> x) const {
    if (!(std::isfinite(x[0]) && std::isfinite(x[1]) && std::isfinite(x[2])))
        return std::numeric_limits<double>::infinity();
    return kernel(displacement_of(x), nullptr);
}

void LocalPathCost::evaluate_batch(std::span<const double> xs, std::span<double> out) const {
    // Decisions to displacements first (scalar libm sin/cos, as in evaluate()),
    // then the kernel per point; blocked so the displacements stay on the stack.
    constexpr std::size_t block = 64;
    Vec3 d[block];
    bool ok[block];
    for (std::size_t i0 = 0; i0 < out.size(); i0 += block) {
        const std::size_t m = std::min(block, out.size() - i0);
        for (std::size_t i = 0; i < m; ++i) {
            const auto x = xs.subspan((i0 + i) * 3, 3);
            ok[i] = std::isfinite(x[0]) && std::isfinite(x[1]) && std::isfinite(x[2]);
            d[i] = ok[i] ? displacement_of(x) : Vec3{};
        }
        for (std::size_t i = 0; i < m; ++i)
            out[i0 + i] = ok[i] ? kernel(d[i], nullptr) : std::numeric_limits<double>::infinity();
    }
}

CostTerms LocalPathCost::terms(std::span<const double> x) const {
    if (x.size() != 3 || !(std::isfinite(x[0]) && std::isfinite(x[1]) && std::isfinite(x[2])))
        throw std::invalid_argument("UAV cost terms: the decision must be 3 finite numbers (l, theta, phi)");
    CostTerms t;
    kernel(displacement_of(x), &t);
    return t;
}

CostTerms LocalPathCost::terms_for_displacement(Vec3 d) const {
    const double n = norm(d);
    if (!finite(d) || !(n > 0) || n > params_.motion.l_max * (1 + 1e-12))
        throw std::invalid_argument(
            fmt::format("UAV cost terms: |displacement| = {} must be in (0, l_max = {}]", n, params_.motion.l_max));
    CostTerms t;
    kernel(d, &t);
    return t;
}

#if defined(__x86_64__) && !defined(MHBENCH_PORTABLE)
#define MH_UAV_AVX2 1
namespace {
bool cpu_has_avx2() noexcept {
    __builtin_cpu_init();  // safe even if first called from a static initialiser
    return __builtin_cpu_supports("avx2");
}
}  // namespace
#endif

double LocalPathCost::kernel(Vec3 d, CostTerms* terms) const noexcept {
#if MH_UAV_AVX2
    // The same code compiled for AVX2 where the CPU has it: 4-wide instead of
    // 2-wide vectors. No FMA is enabled, every operation is IEEE-exact per
    // lane and no sum is reassociated, so the values are bit-identical.
    static const bool avx2 = cpu_has_avx2();
    if (avx2) return kernel_avx2(d, terms);
#endif
    return kernel_body(d, terms);
}

std::string_view LocalPathCost::kernel_isa() noexcept {
#if MH_UAV_AVX2
    if (cpu_has_avx2()) return "avx2";
#endif
    return "generic";
}

double LocalPathCost::evaluate_generic(std::span<const double> x) const {
    if (!(std::isfinite(x[0]) && std::isfinite(x[1]) && std::isfinite(x[2])))
        return std::numeric_limits<double>::infinity();
    return kernel_body(displacement_of(x), nullptr);
}

#if MH_UAV_AVX2
__attribute__((target("avx2"))) double LocalPathCost::kernel_avx2(Vec3 d, CostTerms* terms) const noexcept {
    return kernel_body(d, terms);
}
#else
double LocalPathCost::kernel_avx2(Vec3 d, CostTerms* terms) const noexcept { return kernel_body(d, terms); }
#endif

inline __attribute__((always_inline)) double LocalPathCost::kernel_body(Vec3 d, CostTerms* terms) const noexcept {
    const CostParams& pr = params_;
    const int N = pr.balls;
    const int Q = pr.probes;
    const double punish = pr.punish;
    const double dn = norm(d);
    const Vec3 p1 = p_ + d;
    const bool released = pr.profile == Profile::ReleasedCode;

    // C1.
    const Vec3 e = p1 - e_;
    const double k = released ? k_rc_ : 1.0 + std::sqrt(norm(e) / d_ref_);
    const double kk = k * k;
    const double to_target = std::sqrt(kk * e.x * e.x + kk * e.y * e.y + e.z * e.z);
    const double step =
        pr.profile == Profile::PaperLiteral ? std::sqrt(kk * d.x * d.x + kk * d.y * d.y + d.z * d.z) : dn;
    const double c1 = step + to_target;

    // Lane origins and directions.
    alignas(64) double ax[kLanes], ay[kLanes], az[kLanes], vx[kLanes], vy[kLanes], vz[kLanes];
    const Vec3 u = released ? Vec3{d.x / dn, d.y / dn, d.z / dn} : d;  // the direction the lanes scale
    const double main_scale = released ? pr.motion.l_max : 1.0;
    ax[0] = p_.x, ay[0] = p_.y, az[0] = p_.z;
    if (released) {
        vx[0] = main_scale * u.x, vy[0] = main_scale * u.y, vz[0] = main_scale * u.z;
    } else {
        vx[0] = d.x, vy[0] = d.y, vz[0] = d.z;
    }
    for (int q = 1; q < kLanes; ++q) {
        ax[q] = p1.x, ay[q] = p1.y, az[q] = p1.z;
        double s = 0;
        if (q <= Q) s = released ? probe_scale_[static_cast<std::size_t>(q)] * pr.motion.l_max : probe_scale_[static_cast<std::size_t>(q)];
        vx[q] = s * u.x, vy[q] = s * u.y, vz[q] = s * u.z;
    }

    // Ball centres, [n][lane].
    const int M = N * kLanes;
    alignas(64) double X[kMaxBalls * kLanes], Y[kMaxBalls * kLanes], Z[kMaxBalls * kLanes];
    for (int n = 0; n < N; ++n) {
        const double f = frac_[static_cast<std::size_t>(n)];
MH_SIMD
        for (int q = 0; q < kLanes; ++q) {
            X[n * kLanes + q] = ax[q] + f * vx[q];
            Y[n * kLanes + q] = ay[q] + f * vy[q];
            Z[n * kLanes + q] = az[q] + f * vz[q];
        }
    }

    // The bounding box of every ball centre: rounding is monotone, so each
    // a + f v (0 <= f <= 1) lies between the lane's end points a and a + 1 v,
    // which are rows 0 and N - 1.
    double bx0 = X[0], bx1 = X[0], by0 = Y[0], by1 = Y[0], bz0 = Z[0], bz1 = Z[0];
    for (int r : {0, N - 1})
        for (int q = 0; q < kLanes; ++q) {
            const int m = r * kLanes + q;
            bx0 = std::min(bx0, X[m]), bx1 = std::max(bx1, X[m]);
            by0 = std::min(by0, Y[m]), by1 = std::max(by1, Y[m]);
            bz0 = std::min(bz0, Z[m]), bz1 = std::max(bz1, Z[m]);
        }

    // C2 per ball. Skipped (all 0) when every ball is more than H_safe above
    // the highest cell of the patch. The cell index clamp(ceil(x), lo, hi) is
    // computed exactly by a truncation after clamping x into [lo - 1, hi].
    alignas(64) double hc[kMaxBalls * kLanes];
    const bool c2_zero = bz0 - patch_max_ > pr.h_safe;
    if (!c2_zero) {
        alignas(64) double hg[kMaxBalls * kLanes];
        const double ilo = i_lo_, ihi = i_hi_, jlo = j_lo_, jhi = j_hi_;
        const double* patch = patch_.data();
        const int pny = patch_ny_;
        // Cell indices in double arithmetic (exact: small integers), so the
        // loop vectorises; then the gather.
        alignas(64) int idx[kMaxBalls * kLanes];
        const double dny = pny;
MH_SIMD
        for (int m = 0; m < M; ++m) {
            const double xc = std::min(std::max(X[m], ilo - 1), ihi);
            const double yc = std::min(std::max(Y[m], jlo - 1), jhi);
            const double tx = static_cast<double>(static_cast<int>(xc));
            const double ty = static_cast<double>(static_cast<int>(yc));
            const double cx = std::max(tx + (std::isless(tx, xc) ? 1.0 : 0.0), ilo);
            const double cy = std::max(ty + (std::isless(ty, yc) ? 1.0 : 0.0), jlo);
            idx[m] = static_cast<int>((cx - ilo) * dny + (cy - jlo));
        }
        for (int m = 0; m < M; ++m) hg[m] = patch[idx[m]];
        const double hs = pr.h_safe, gf = pr.ground_factor;
MH_SIMD
        for (int m = 0; m < M; ++m) {
            const double dh = Z[m] - hg[m];
            const double mid = (hs - dh) * punish;
            const double low = gf * (hs + std::abs(dh)) * punish;
            const double v = dh > 0 ? mid : low;
            hc[m] = dh > hs ? 0.0 : v;
        }
    }

    // C4 per ball; skipped (all 0) when the bounding box is inside the margins.
    alignas(64) double bc[kMaxBalls * kLanes];
    const bool c4_zero = bx0 >= box_lo_[0] && bx1 <= box_hi_[0] && by0 >= box_lo_[1] && by1 <= box_hi_[1] &&
                         bz0 >= box_lo_[2] && bz1 <= box_hi_[2];
    if (!c4_zero) {
        const double lox = box_lo_[0], loy = box_lo_[1], loz = box_lo_[2];
        const double hix = box_hi_[0], hiy = box_hi_[1], hiz = box_hi_[2];
        const double ubx = box_ub_[0], uby = box_ub_[1], ubz = box_ub_[2];
        const double mg = c4_margin_;
MH_SIMD
        for (int m = 0; m < M; ++m) {
            const double x = X[m], y = Y[m], z = Z[m];
            const double lx = (x < lox ? 1.0 : 0.0) * (punish * (lox - x));
            const double ux = (x > hix ? 1.0 : 0.0) * (punish * ((x - ubx) + mg));
            const double ly = (y < loy ? 1.0 : 0.0) * (punish * (loy - y));
            const double uy = (y > hiy ? 1.0 : 0.0) * (punish * ((y - uby) + mg));
            const double lz = (z < loz ? 1.0 : 0.0) * (punish * (loz - z));
            const double uz = (z > hiz ? 1.0 : 0.0) * (punish * ((z - ubz) + mg));
            bc[m] = ((lx + ux) + (ly + uy)) + (lz + uz);
        }
    }

    // C3 per ball: the band value vectorised; balls inside a cylinder (rare)
    // get the Pi / (alpha max(D, guard)) value in a scalar second pass. A
    // cylinder whose band cannot reach the bounding box is skipped.
    alignas(64) double dc[kMaxBalls * kLanes];
    bool c3_zero = true;
    {
        const double pa2 = punish * alpha2_;
        for (const auto& c : cyl_) {
            const double gx = std::max({bx0 - c.cx, 0.0, c.cx - bx1}), gy = std::max({by0 - c.cy, 0.0, c.cy - by1});
            if (gx * gx + gy * gy > c.tout2 * (1 + 1e-9) + 1e-9) continue;
            if (c3_zero) {
                for (int m = 0; m < M; ++m) dc[m] = 0.0;
                c3_zero = false;
            }
            double mind2 = std::numeric_limits<double>::infinity();
MH_SIMD_MIN_MIND2
            for (int m = 0; m < M; ++m) {
                const double dx = X[m] - c.cx, dy = Y[m] - c.cy;
                const double d2 = dx * dx + dy * dy;
                mind2 = std::min(mind2, d2);
                const double in_band = (std::isgreater(d2, c.tout2) | std::islessequal(d2, c.tin2)) ? 0.0 : 1.0;
                dc[m] += in_band * (pa2 * d2);
            }
            if (mind2 <= c.tin2) {
                for (int m = 0; m < M; ++m) {
                    const double dx = X[m] - c.cx, dy = Y[m] - c.cy;
                    const double d2 = dx * dx + dy * dy;
                    if (d2 <= c.tin2) dc[m] += punish / (pr.alpha * std::max(std::sqrt(d2), pr.inside_guard));
                }
            }
        }
    }

    // C5 on the main corridor: count ball-segment pairs inside the threshold.
    long long hits = 0;
    for (const auto& s : seg_) {
        for (int n = 0; n < N; ++n) {
            const double ox = X[n * kLanes], oy = Y[n * kLanes], oz = Z[n * kLanes];
            const double wx = ox - s.a.x, wy = oy - s.a.y, wz = oz - s.a.z;
            double d2;
            if (s.vv == 0) {
                d2 = wx * wx + wy * wy + wz * wz;
            } else {
                const double t = (wx * s.v.x + wy * s.v.y + wz * s.v.z) / s.vv;
                if (t >= 0 && t <= 1) {
                    const double fx = ox - (s.a.x + t * s.v.x), fy = oy - (s.a.y + t * s.v.y),
                                 fz = oz - (s.a.z + t * s.v.z);
                    d2 = fx * fx + fy * fy + fz * fz;
                } else {
                    const double bx = ox - s.b.x, by = oy - s.b.y, bz = oz - s.b.z;
                    d2 = std::min(wx * wx + wy * wy + wz * wz, bx * bx + by * by + bz * bz);
                }
            }
            hits += d2 < s.thr2;
        }
    }
    const double c5 = static_cast<double>(hits) * punish2_;

    // Lane sums over the balls, n = 1..N in order (a skipped term is all +0).
    alignas(64) double s2[kLanes] = {}, s3[kLanes] = {}, s4[kLanes] = {};
    if (!c2_zero)
        for (int n = 0; n < N; ++n) {
MH_SIMD
            for (int q = 0; q < kLanes; ++q) s2[q] += hc[n * kLanes + q];
        }
    if (!c3_zero)
        for (int n = 0; n < N; ++n) {
MH_SIMD
            for (int q = 0; q < kLanes; ++q) s3[q] += dc[n * kLanes + q];
        }
    if (!c4_zero)
        for (int n = 0; n < N; ++n) {
MH_SIMD
            for (int q = 0; q < kLanes; ++q) s4[q] += bc[n * kLanes + q];
        }
    double c6 = 0;
    for (int q = 1; q <= Q; ++q) c6 += pr.paw[static_cast<std::size_t>(q - 1)] * ((s2[q] + s3[q]) + s4[q]);

    const double total = ((((c1 + s2[0]) + s3[0]) + s4[0]) + c5) + c6;
    if (terms) *terms = {c1, s2[0], s3[0], s4[0], c5, c6, total};
    return total;
}

}  // namespace mh::uav
