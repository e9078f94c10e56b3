#include "planning/pscm.hpp"

#include <algorithm>
#include <cmath>
#include <memory>
#include <set>
#include <stdexcept>

#include <fmt/format.h>

#include "optimizers/context.hpp"
#include "optimizers/optimizer.hpp"
#include "planning/streams.hpp"

namespace mh::uav {

std::string_view to_string(Status s) noexcept {
    switch (s) {
        case Status::Active: return "ACTIVE";
        case Status::Reached: return "REACHED";
        case Status::CollisionTerrain: return "COLLISION_TERRAIN";
        case Status::CollisionObstacle: return "COLLISION_OBSTACLE";
        case Status::CollisionUav: return "COLLISION_UAV";
        case Status::Timeout: return "TIMEOUT";
        case Status::OutOfBounds: return "OUT_OF_BOUNDS";
    }
    return "?";
}

Status parse_status(std::string_view s) {
    for (Status v : {Status::Active, Status::Reached, Status::CollisionTerrain, Status::CollisionObstacle,
                     Status::CollisionUav, Status::Timeout, Status::OutOfBounds})
        if (to_string(v) == s) return v;
    throw std::invalid_argument(fmt::format("unknown UAV status '{}'", s));
}

ScriptedAgent interference_agent(const InterferenceUav& u, int steps) {
    ScriptedAgent a;
    a.id = u.id;
    a.label = fmt::format("I.{}", u.id);
    a.group = "interference";
    a.radius = u.radius;
    ScriptState s{u.start, u.velocity};
    a.path.reserve(static_cast<std::size_t>(steps) + 1);
    a.path.push_back(s.position);
    for (int t = 0; t < steps; ++t) {
        s = script_step(u, s);
        a.path.push_back(s.position);
    }
    return a;
}

ScriptedAgent circle_evader(int id, Vec3 centre, double rho, double omega, double radius, int steps) {
    ScriptedAgent a;
    a.id = id;
    a.label = "evader";
    a.group = "target";
    a.radius = radius;
    for (int t = 0; t <= steps; ++t) {
        const double w = omega * t;
        a.path.push_back({centre.x + rho * std::cos(w), centre.y + rho * std::sin(w), centre.z});
    }
    return a;
}

double column_distance(Vec3 c, int i, int j, double h) noexcept {
    const double xlo = i - 1.0, xhi = i, ylo = j - 1.0, yhi = j;
    const double dx = std::max({xlo - c.x, 0.0, c.x - xhi});
    const double dy = std::max({ylo - c.y, 0.0, c.y - yhi});
    const double dz = std::max(c.z - h, 0.0);
    return std::sqrt(dx * dx + dy * dy + dz * dz);
}

TerrainTest terrain_test(const Dgm& physical, Vec3 p, Vec3 q, double r) noexcept {
    TerrainTest out;
    const double l = norm(q - p);
    const int ns = static_cast<int>(std::ceil(l / 0.25)) + 1;
    const int w = static_cast<int>(std::ceil(r)) + 1;
    for (int s = 0; s < ns; ++s) {
        const Vec3 c = ns == 1 ? p : p + (static_cast<double>(s) / (ns - 1)) * (q - p);
        const int ci = static_cast<int>(std::ceil(c.x));
        const int cj = static_cast<int>(std::ceil(c.y));
        const int i0 = std::max(1, ci - w), i1 = std::min(physical.nx(), ci + w);
        const int j0 = std::max(1, cj - w), j1 = std::min(physical.ny(), cj + w);
        for (int i = i0; i <= i1; ++i)
            for (int j = j0; j <= j1; ++j) {
                const double d = column_distance(c, i, j, physical.at(i, j));
                out.min_distance = std::min(out.min_distance, d);
                if (!out.collides && d < r - kCollisionTolerance) {
                    out.collides = true;
                    out.i = i;
                    out.j = j;
                }
            }
    }
    return out;
}

double segment_axis_distance(Vec3 p, Vec3 q, double cx, double cy) noexcept {
    return point_segment_distance({cx, cy, 0}, {p.x, p.y, 0}, {q.x, q.y, 0});
}

double closest_approach(Vec3 p, Vec3 p2, Vec3 q, Vec3 q2) noexcept {
    const Vec3 w = p - q;
    const Vec3 d = (p2 - p) - (q2 - q);
    const double dd = dot(d, d);
    const double tau = dd == 0 ? 0.0 : std::clamp(-dot(w, d) / dd, 0.0, 1.0);
    return norm(w + tau * d);
}

Pscm::Pscm(const World& world, PscmOptions options) : world_(world), options_(std::move(options)) {
    Registry::instance().get(options_.optimizer);  // throws naming the registered algorithms
    options_.cost.validate();
    if (options_.population < 1) throw std::invalid_argument("PSCM: population must be >= 1");
    if (options_.evaluations < 1) throw std::invalid_argument("PSCM: evaluations must be >= 1");
    if (!world_.physical || !world_.planning) throw std::invalid_argument("PSCM: the world has no DGM");
}

namespace {

struct Temp {
    TempObstacle obstacle;
    const std::string* group;
};

bool sees(const PlannedAgent& u, const std::string& group) {
    return std::find(u.sees.begin(), u.sees.end(), group) != u.sees.end();
}

}  // namespace

SimulationResult Pscm::run(std::vector<ScriptedAgent> scripted, const std::vector<PlannedAgent>& planned) const {
    std::stable_sort(scripted.begin(), scripted.end(), [](const auto& a, const auto& b) { return a.id < b.id; });
    std::vector<std::size_t> order(planned.size());
    for (std::size_t k = 0; k < order.size(); ++k) order[k] = k;
    std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return planned[a].id < planned[b].id; });
    {
        std::set<int> ids;
        for (const auto& u : planned)
            if (!ids.insert(u.id).second) throw std::invalid_argument(fmt::format("PSCM: planned UAV id {} twice", u.id));
    }
    int horizon = 0;
    for (const auto& u : planned) {
        if (u.time_limit < 0) throw std::invalid_argument("PSCM: negative time limit");
        if (u.target_agent >= static_cast<int>(scripted.size()))
            throw std::invalid_argument(fmt::format("PSCM: UAV {} targets scripted agent {} of {}", u.id, u.target_agent,
                                                    scripted.size()));
        horizon = std::max(horizon, u.time_limit);
    }
    for (const auto& s : scripted)
        if (static_cast<int>(s.path.size()) < horizon + 1)
            throw std::invalid_argument(fmt::format("PSCM: scripted agent {} has {} path points, {} needed", s.label,
                                                    s.path.size(), horizon + 1));

    const Dgm& phys = *world_.physical;
    const auto& cyl = world_.cylinders;
    const Box& region = world_.params.region;
    const CostParams& cp = options_.cost;

    struct State {
        Vec3 pos, next;
        Status status = Status::Active;
        std::unique_ptr<Optimizer> opt;
        std::size_t progress = 0;  // guided: the route point nearest to the UAV
    };
    SimulationResult res;
    res.planned.resize(planned.size());
    std::vector<State> st(planned.size());

    auto target_at = [&](const PlannedAgent& u, int t) {
        return u.target_agent >= 0 ? scripted[static_cast<std::size_t>(u.target_agent)].path[static_cast<std::size_t>(t)]
                                   : u.target;
    };

    for (std::size_t k = 0; k < planned.size(); ++k) {
        const PlannedAgent& u = planned[k];
        FlightResult& r = res.planned[k];
        r.id = u.id;
        r.label = u.label;
        r.mission = u.mission;
        r.waypoints.push_back(u.start);
        st[k].pos = u.start;
        st[k].opt = Registry::instance().create(options_.optimizer, options_.optimizer_params);
        // A start that already collides or lies in the target region ends the flight with 0 steps.
        const TerrainTest tt = terrain_test(phys, u.start, u.start, u.radius);
        r.min_terrain_clearance = tt.min_distance - u.radius;
        if (tt.collides) {
            st[k].status = Status::CollisionTerrain;
            r.offender = fmt::format("cell:{},{}", tt.i, tt.j);
        }
        for (std::size_t m = 0; m < cyl.size() && st[k].status == Status::Active; ++m) {
            const double d = segment_axis_distance(u.start, u.start, cyl[m].cx, cyl[m].cy);
            r.min_obstacle_clearance = std::min(r.min_obstacle_clearance, d - cyl[m].r - u.radius);
            if (d < cyl[m].r + u.radius - kCollisionTolerance) {
                st[k].status = Status::CollisionObstacle;
                r.offender = fmt::format("obstacle:{}", m + 1);
            }
        }
        if (st[k].status == Status::Active) {
            const double d = norm(u.start - target_at(u, 0));
            if (u.target_inclusive ? d <= u.target_radius : d < u.target_radius) st[k].status = Status::Reached;
        }
        r.status = st[k].status;
    }

    const double margin = cp.profile == Profile::ReleasedCode ? 0.0 : 1.0;  // times R
    std::vector<Temp> temps;
    int t = 0;
    for (;; ++t) {
        bool any = false;
        for (const auto& s : st) any = any || s.status == Status::Active;
        if (!any) break;
        temps.clear();
        for (const auto& s : scripted)
            temps.push_back({{s.path[static_cast<std::size_t>(t)], s.path[static_cast<std::size_t>(t) + 1], s.radius, s.id},
                             &s.group});
        std::vector<std::pair<int, int>> contexts;
        for (std::size_t k : order) {
            if (st[k].status != Status::Active) continue;
            const PlannedAgent& u = planned[k];
            PlanContext c;
            c.position = st[k].pos;
            c.start = u.start;
            c.target = target_at(u, t + 1);
            if (u.target_agent >= 0) c.initial_target = target_at(u, 0);
            if (u.route) {
                c.initial_target = target_at(u, 0);  // D_ref of the mission
                c.target = u.route->local_target(c.position, st[k].progress);
                res.planned[k].aims.push_back(c.target);
            }
            c.radius = u.radius;
            for (const auto& e : temps)
                if (sees(u, *e.group)) c.temporary.push_back(e.obstacle);
            contexts.emplace_back(u.id, static_cast<int>(c.temporary.size()));
            const LocalPathCost f(u.label, *world_.planning, cyl, region, c, cp);
            EvalContext ctx(f, plan_seed(options_.base_seed, static_cast<std::uint64_t>(u.id), static_cast<std::uint64_t>(t)),
                            {.max_fes = options_.evaluations, .population = options_.population,
                             .checkpoints = {options_.evaluations}, .record_improvements = false});
            run_optimizer(*st[k].opt, ctx);
            if (ctx.best_point().size() != 3) {
                const double probe[3] = {5.0, kPi / 2, 0.0};
                throw std::runtime_error(fmt::format(
                    "PSCM: {} found no finite cost for UAV {} at step {} ({} evaluations; f(5, pi/2, 0) = {}, "
                    "P = ({}, {}, {}))", options_.optimizer, u.label, t, ctx.used(), f.evaluate(probe), c.position.x,
                    c.position.y, c.position.z));
            }
            const std::vector<double> x(ctx.best_point().begin(), ctx.best_point().end());
            StepLog log;
            const Decision dc = clamp_decision({x[0], x[1], x[2]}, cp.motion);
            log.decision = dc;
            log.terms = f.terms(x);
            log.fes = ctx.used();
            log.visible_obstacles = static_cast<int>(c.temporary.size());
            st[k].next = st[k].pos + f.displacement_of(x);
            res.planned[k].log.push_back(log);
            temps.push_back({{st[k].pos, st[k].next, u.radius, u.id}, &u.group});
        }
        res.contexts.push_back(std::move(contexts));

        // Termination checks on the step-t segments; statuses apply after all checks.
        std::vector<Status> status(st.size(), Status::Active);
        double pair_min = std::numeric_limits<double>::infinity();
        for (std::size_t k : order) {
            if (st[k].status != Status::Active) continue;
            const PlannedAgent& u = planned[k];
            FlightResult& r = res.planned[k];
            const Vec3 p = st[k].pos, q = st[k].next;
            Status s = Status::Active;
            const TerrainTest tt = terrain_test(phys, p, q, u.radius);
            r.min_terrain_clearance = std::min(r.min_terrain_clearance, tt.min_distance - u.radius);
            if (tt.collides) {
                s = Status::CollisionTerrain;
                r.offender = fmt::format("cell:{},{}", tt.i, tt.j);
            }
            for (std::size_t m = 0; m < cyl.size(); ++m) {
                const double d = segment_axis_distance(p, q, cyl[m].cx, cyl[m].cy);
                r.min_obstacle_clearance = std::min(r.min_obstacle_clearance, d - cyl[m].r - u.radius);
                if (s == Status::Active && d < cyl[m].r + u.radius - kCollisionTolerance) {
                    s = Status::CollisionObstacle;
                    r.offender = fmt::format("obstacle:{}", m + 1);
                }
            }
            for (const auto& v : scripted) {
                if (!sees(u, v.group)) continue;
                const double d = closest_approach(p, q, v.path[static_cast<std::size_t>(t)], v.path[static_cast<std::size_t>(t) + 1]);
                r.min_uav_clearance = std::min(r.min_uav_clearance, d - u.radius - v.radius);
                if (s == Status::Active && d < u.radius + v.radius - kCollisionTolerance) {
                    s = Status::CollisionUav;
                    r.offender = "uav:" + v.label;
                }
            }
            for (std::size_t kv : order) {
                if (kv == k || st[kv].status != Status::Active) continue;
                const PlannedAgent& v = planned[kv];
                if (!sees(u, v.group)) continue;
                const double d = closest_approach(p, q, st[kv].pos, st[kv].next);
                r.min_uav_clearance = std::min(r.min_uav_clearance, d - u.radius - v.radius);
                if (sees(v, u.group)) pair_min = std::min(pair_min, d);
                if (s == Status::Active && d < u.radius + v.radius - kCollisionTolerance) {
                    s = Status::CollisionUav;
                    r.offender = "uav:" + v.label;
                }
            }
            const bool oob = p.x < region.lo.x + margin * u.radius || q.x < region.lo.x + margin * u.radius ||
                             p.y < region.lo.y + margin * u.radius || q.y < region.lo.y + margin * u.radius ||
                             p.z < region.lo.z + margin * u.radius || q.z < region.lo.z + margin * u.radius ||
                             p.x > region.hi.x - margin * u.radius || q.x > region.hi.x - margin * u.radius ||
                             p.y > region.hi.y - margin * u.radius || q.y > region.hi.y - margin * u.radius ||
                             p.z > region.hi.z - margin * u.radius || q.z > region.hi.z - margin * u.radius;
            if (oob) {
                ++r.out_of_bounds_steps;
                if (options_.fail_out_of_bounds && s == Status::Active) s = Status::OutOfBounds;
            }
            const int steps = t + 1;
            if (s == Status::Active) {
                const double d = norm(q - target_at(u, t + 1));
                if (u.target_inclusive ? d <= u.target_radius : d < u.target_radius) s = Status::Reached;
            }
            if (s == Status::Active && steps >= u.time_limit) s = Status::Timeout;
            status[k] = s;
        }
        res.min_pair_distance.push_back(pair_min);
        for (std::size_t k = 0; k < st.size(); ++k) {
            if (st[k].status != Status::Active) continue;
            FlightResult& r = res.planned[k];
            const CostTerms& ct = r.log.back().terms;
            const double terms[5] = {ct.c2, ct.c3, ct.c4, ct.c5, ct.c6};
            for (int i = 0; i < 5; ++i)
                if (terms[i] > 0) ++r.penalised_steps[static_cast<std::size_t>(i)];
            r.length += norm(st[k].next - st[k].pos);
            st[k].pos = st[k].next;
            r.waypoints.push_back(st[k].pos);
            r.steps = t + 1;
            st[k].status = status[k];
            r.status = status[k];
        }
    }
    res.steps = t;
    for (std::size_t k = 0; k < planned.size(); ++k) {
        const PlannedAgent& u = planned[k];
        FlightResult& r = res.planned[k];
        r.final_distance = norm(r.waypoints.back() - target_at(u, r.steps));
    }
    for (auto& s : scripted) s.path.resize(static_cast<std::size_t>(t) + 1);
    res.scripted = std::move(scripted);
    return res;
}

}  // namespace mh::uav
