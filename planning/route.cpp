#include "planning/route.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <queue>
#include <utility>

#include <fmt/format.h>

namespace mh::uav {

namespace {

constexpr double kSqrt2 = 1.41421356237309504880;
constexpr double kInf = std::numeric_limits<double>::infinity();

double dist_h(Vec3 a, Vec3 b) { return std::hypot(a.x - b.x, a.y - b.y); }

}  // namespace

void RouteParams::validate() const {
    auto bad = [](const char* name, double v, const char* rule) {
        throw std::invalid_argument(fmt::format("guidance parameter {} = {}: {}", name, v, rule));
    };
    if (!std::isfinite(altitude)) bad("altitude", altitude, "must be finite");
    if (!(std::isfinite(h_safe) && h_safe >= 0)) bad("h_safe", h_safe, "must be finite and >= 0");
    if (!(std::isfinite(radius) && radius > 0)) bad("radius", radius, "must be finite and > 0");
    if (!std::isfinite(r_safe)) bad("r_safe", r_safe, "must be finite (< 0 means R)");
    if (clearance < 0 || clearance > 100) bad("clearance", clearance, "must be a whole number of cells in [0, 100]");
    if (!(std::isfinite(z_margin) && z_margin >= 0)) bad("z_margin", z_margin, "must be finite and >= 0");
    if (!(ceiling > altitude)) bad("ceiling", ceiling, "must be above the mission altitude");
    if (!(std::isfinite(climb_cost) && climb_cost >= 0)) bad("climb_cost", climb_cost, "must be finite and >= 0");
    if (!(std::isfinite(climb_slope) && climb_slope > 0)) bad("climb_slope", climb_slope, "must be finite and > 0");
    if (!(std::isfinite(look_ahead) && look_ahead > 0)) bad("look_ahead", look_ahead, "must be finite and > 0");
}

RouteParams route_params(const World& w, const CostParams& cost, RouteParams p) {
    const ScenarioParams& s = w.params;
    p.altitude = s.altitude;
    p.h_safe = cost.h_safe;
    p.radius = s.radius;
    p.r_safe = cost.r_safe;
    p.ceiling = s.region.hi.z - s.radius;
    if (p.clearance < 0) p.clearance = std::max(0, static_cast<int>(std::ceil(s.radius)) - s.dilation);
    return p;
}

std::shared_ptr<const RouteMap> route_map(const World& w, const RouteParams& p) {
    if (!w.planning) throw std::invalid_argument("guidance: the world has no planning DGM");
    return std::make_shared<const RouteMap>(*w.planning, w.cylinders, w.params.region.lo, w.params.region.hi, p);
}

RouteMap::RouteMap(const Dgm& planning, std::span<const Cylinder> cylinders, Vec3 region_lo, Vec3 region_hi,
                   const RouteParams& params)
    : params_(params), nx_(planning.nx()), ny_(planning.ny()) {
    params_.validate();
    if (planning.empty()) throw std::invalid_argument("guidance: the planning DGM is empty");
    const RouteParams& p = params_;
    const double R = p.radius;
    const double r_safe = p.r_safe < 0 ? R : p.r_safe;
    xlo_ = region_lo.x + R;
    xhi_ = region_hi.x - R;
    ylo_ = region_lo.y + R;
    yhi_ = region_hi.y - R;
    for (const auto& c : cylinders) {
        const double band = c.r + R + r_safe;
        bands_.push_back({c.cx, c.cy, band * band});
    }
    const Dgm inflated = dilate_square(planning, p.clearance);
    const std::size_t n = static_cast<std::size_t>(nx_) * static_cast<std::size_t>(ny_);
    floor_.resize(n);
    zreq_.resize(n);
    blocked_.assign(n, 0);
    for (int i = 1; i <= nx_; ++i)
        for (int j = 1; j <= ny_; ++j) {
            const std::size_t k = index(i, j);
            floor_[k] = planning.at(i, j) + p.h_safe;
            const double z = std::max(p.altitude, inflated.at(i, j) + p.h_safe + p.z_margin);
            zreq_[k] = z;
            const double cx = i - 0.5, cy = j - 0.5;
            bool b = (!p.climb && z > p.altitude) || z > p.ceiling;
            b = b || cx < xlo_ + 0.5 || cx > xhi_ - 0.5 || cy < ylo_ + 0.5 || cy > yhi_ - 0.5;
            for (const auto& c : cylinders) {
                const double band = c.r + R + r_safe + p.clearance + kSqrt2 / 2;
                if (std::hypot(cx - c.cx, cy - c.cy) <= band) b = true;
            }
            blocked_[k] = b ? 1 : 0;
        }
}

std::size_t RouteMap::free_cells() const noexcept {
    return static_cast<std::size_t>(std::count(blocked_.begin(), blocked_.end(), 0));
}

bool RouteMap::line_of_sight(Vec3 p, Vec3 q) const noexcept {
    for (const Vec3 e : {p, q})
        if (!(e.x >= xlo_ && e.x <= xhi_ && e.y >= ylo_ && e.y <= yhi_)) return false;
    for (const auto& b : bands_) {
        const double d2 = point_segment_distance2({b.cx, b.cy, 0}, {p.x, p.y, 0}, {q.x, q.y, 0});
        if (!(d2 > b.r2)) return false;
    }
    // Breakpoints: t in (0, 1) where x or y crosses a whole number (a cell
    // boundary), merged in increasing t from the two monotone sequences, with
    // t = 0 and t = 1. Each breakpoint's own cell and each open interval's cell
    // (the cells H(ceil x, ceil y) takes along the segment) must be clear.
    const double dx = q.x - p.x, dy = q.y - p.y;
    auto at = [&](double t) { return Vec3{p.x + t * dx, p.y + t * dy, p.z + t * (q.z - p.z)}; };
    auto clear = [&](Vec3 c, double z) {
        const int i = cell_index(c.x, nx_), j = cell_index(c.y, ny_);
        return z > floor_[index(i, j)];
    };
    // The crossings of one axis: c = first, first + step, ... while inside (0, 1).
    struct Axis {
        double a, d, c, step;
        double t() const { return d == 0 ? 2.0 : (c - a) / d; }
    };
    auto axis = [](double a, double d) {
        Axis ax{a, d, 0, d > 0 ? 1.0 : -1.0};
        if (d > 0) ax.c = std::floor(a) + 1;          // first whole number above a
        else if (d < 0) ax.c = std::ceil(a) - 1;      // first whole number below a
        return ax;
    };
    Axis ax = axis(p.x, dx), ay = axis(p.y, dy);
    double t0 = 0;
    Vec3 a = p;
    if (!clear(a, a.z)) return false;
    for (;;) {
        double t1 = std::min({ax.t(), ay.t(), 1.0});
        if (!(t1 > t0)) t1 = t0;  // a crossing at t0 itself (a corner): no open interval
        const Vec3 b = at(t1);
        if (t1 > t0 && !clear(at(0.5 * (t0 + t1)), std::min(a.z, b.z))) return false;
        if (!clear(b, b.z)) return false;
        if (t1 >= 1.0) return true;
        if (ax.t() <= t1) ax.c += ax.step;
        if (ay.t() <= t1) ay.c += ay.step;
        t0 = t1;
        a = b;
    }
}

Route::Route(std::shared_ptr<const RouteMap> map, Vec3 start, Vec3 target) : map_(std::move(map)) {
    if (!map_) throw std::invalid_argument("guidance: no route map");
    const RouteMap& m = *map_;
    const int nx = m.nx_, ny = m.ny_;
    const int si = cell_index(start.x, nx), sj = cell_index(start.y, ny);
    const int ti = cell_index(target.x, nx), tj = cell_index(target.y, ny);
    auto where = [&](Vec3 v) { return fmt::format("({}, {})", v.x, v.y); };
    if (m.blocked(si, sj))
        throw RouteError(fmt::format("guidance: the start {} lies in a blocked cell ({}, {}) at altitude {}",
                                     where(start), si, sj, m.params_.altitude));
    if (m.blocked(ti, tj))
        throw RouteError(fmt::format("guidance: the target {} lies in a blocked cell ({}, {}) at altitude {}",
                                     where(target), ti, tj, m.params_.altitude));
    const std::size_t n = static_cast<std::size_t>(nx) * static_cast<std::size_t>(ny);
    std::vector<double> g(n, kInf);
    std::vector<std::int32_t> parent(n, -1);
    std::vector<unsigned char> closed(n, 0);
    auto idx = [&](int i, int j) { return m.index(i, j); };
    auto heur = [&](int i, int j) {
        const double a = std::abs(i - ti), b = std::abs(j - tj);
        return std::max(a, b) + (kSqrt2 - 1.0) * std::min(a, b);
    };
    using Node = std::pair<double, std::int32_t>;  // (f, index): ties by index
    std::priority_queue<Node, std::vector<Node>, std::greater<>> open;
    const std::size_t s0 = idx(si, sj), goal = idx(ti, tj);
    g[s0] = 0;
    open.push({heur(si, sj), static_cast<std::int32_t>(s0)});
    const double climb = m.params_.climb_cost;
    while (!open.empty()) {
        const auto [f, kk] = open.top();
        open.pop();
        const auto k = static_cast<std::size_t>(kk);
        if (closed[k]) continue;
        closed[k] = 1;
        ++stats_.expanded;
        if (k == goal) break;
        const int i = static_cast<int>(k / static_cast<std::size_t>(ny)) + 1;
        const int j = static_cast<int>(k % static_cast<std::size_t>(ny)) + 1;
        for (int di = -1; di <= 1; ++di)
            for (int dj = -1; dj <= 1; ++dj) {
                if (di == 0 && dj == 0) continue;
                const int a = i + di, b = j + dj;
                if (a < 1 || a > nx || b < 1 || b > ny || m.blocked(a, b)) continue;
                if (di != 0 && dj != 0 && (m.blocked(i + di, j) || m.blocked(i, j + dj))) continue;  // no corner cutting
                const std::size_t nk = idx(a, b);
                if (closed[nk]) continue;
                const double step = (di != 0 && dj != 0) ? kSqrt2 : 1.0;
                const double cand = g[k] + step + climb * std::abs(m.zreq_[nk] - m.zreq_[k]);
                if (cand < g[nk]) {
                    g[nk] = cand;
                    parent[nk] = static_cast<std::int32_t>(k);
                    open.push({cand + heur(a, b), static_cast<std::int32_t>(nk)});
                }
            }
    }
    if (!closed[goal])
        throw RouteError(fmt::format(
            "guidance: no route from {} to {} at altitude {} (climbing {}): the target is unreachable; {} cells explored",
            where(start), where(target), m.params_.altitude, m.params_.climb ? "allowed" : "off", stats_.expanded));

    std::vector<std::size_t> cells;
    for (std::int64_t k = static_cast<std::int64_t>(goal); k >= 0; k = parent[static_cast<std::size_t>(k)])
        cells.push_back(static_cast<std::size_t>(k));
    std::reverse(cells.begin(), cells.end());
    stats_.cells = cells.size();

    // Altitudes: z_req per cell, then the cone envelope of slope climb_slope over the horizontal arc.
    const std::size_t c = cells.size();
    std::vector<Vec3> centres(c);
    std::vector<double> s(c, 0.0), z(c);
    for (std::size_t k = 0; k < c; ++k) {
        const double i = static_cast<double>(cells[k] / static_cast<std::size_t>(ny)) + 1;
        const double j = static_cast<double>(cells[k] % static_cast<std::size_t>(ny)) + 1;
        centres[k] = {i - 0.5, j - 0.5, 0};
        z[k] = m.zreq_[cells[k]];
        if (k > 0) s[k] = s[k - 1] + dist_h(centres[k], centres[k - 1]);
    }
    const double slope = m.params_.climb_slope;
    std::vector<double> up(z), down(z);
    for (std::size_t k = 1; k < c; ++k) up[k] = std::max(up[k], up[k - 1] - slope * (s[k] - s[k - 1]));
    for (std::size_t k = c - 1; k-- > 0;) down[k] = std::max(down[k], down[k + 1] - slope * (s[k + 1] - s[k]));
    points_.push_back(start);
    for (std::size_t k = 1; k + 1 < c; ++k) points_.push_back({centres[k].x, centres[k].y, std::max(up[k], down[k])});
    points_.push_back(target);
    arc_.assign(points_.size(), 0.0);
    for (std::size_t k = 1; k < points_.size(); ++k) {
        arc_[k] = arc_[k - 1] + norm(points_[k] - points_[k - 1]);
        horizontal_ += dist_h(points_[k], points_[k - 1]);
    }
}

Vec3 Route::local_target(Vec3 p, std::size_t& progress) const {
    const std::size_t n = points_.size();
    const double look = map_->params_.look_ahead;
    progress = std::min(progress, n - 1);
    // The nearest route point within the window (ties: the later one).
    std::size_t best = progress;
    double bd = dist_h(p, points_[progress]);
    const double limit0 = arc_[progress] + look + bd;
    for (std::size_t k = progress + 1; k < n && arc_[k] <= limit0; ++k) {
        const double d = dist_h(p, points_[k]);
        if (d <= bd) best = k, bd = d;
    }
    progress = best;
    const double limit = arc_[progress] + look + bd;
    std::size_t last = progress;
    while (last + 1 < n && arc_[last + 1] <= limit) ++last;
    for (std::size_t k = last + 1; k-- > progress;)
        if (dist_h(p, points_[k]) <= look && map_->line_of_sight(p, points_[k])) return points_[k];
    return points_[progress];
}

}  // namespace mh::uav
