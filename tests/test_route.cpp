// Global guidance (planning/route.hpp): A* routes on small hand-made grids (a
// wall with a gap, a U-shaped pocket, an unreachable target, a wall to climb
// over), the line-of-sight test, the local target, and guided PSCM flights
// out of the pocket the unguided planner stalls in.
#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <set>

#include "planning/pscm.hpp"
#include "planning/route.hpp"
#include "planning/scenario.hpp"

namespace mh::uav {
namespace {

constexpr double kAlt = 40;

RouteParams level(double look_ahead = 50) {
    RouteParams p;
    p.altitude = kAlt;
    p.radius = 1;
    p.look_ahead = look_ahead;
    return p;
}

// A flat n x n DGM with walls of height h on the cells (i, j) where wall(i, j).
template <class F>
Dgm walls(int n, double h, F wall) {
    Dgm d(n, n, 0.0);
    for (int i = 1; i <= n; ++i)
        for (int j = 1; j <= n; ++j)
            if (wall(i, j)) d.at(i, j) = h;
    return d;
}

std::shared_ptr<const RouteMap> map_of(const Dgm& d, const RouteParams& p) {
    return std::make_shared<const RouteMap>(d, std::span<const Cylinder>{}, Vec3{0, 0, 0},
                                            Vec3{static_cast<double>(d.nx()), static_cast<double>(d.ny()), 120}, p);
}

// Every interior route point is a free cell centre, 8-adjacent to the next.
void expect_valid(const Route& r, const RouteMap& m) {
    const auto& pts = r.points();
    ASSERT_GE(pts.size(), 2u);
    for (std::size_t k = 1; k + 1 < pts.size(); ++k) {
        const int i = cell_index(pts[k].x, m.nx()), j = cell_index(pts[k].y, m.ny());
        EXPECT_DOUBLE_EQ(pts[k].x, i - 0.5);
        EXPECT_DOUBLE_EQ(pts[k].y, j - 0.5);
        EXPECT_FALSE(m.blocked(i, j)) << "route point " << k << " in blocked cell " << i << "," << j;
        if (k + 2 < pts.size()) {
            EXPECT_LE(std::abs(pts[k + 1].x - pts[k].x), 1.0 + 1e-12);
            EXPECT_LE(std::abs(pts[k + 1].y - pts[k].y), 1.0 + 1e-12);
            EXPECT_TRUE(m.line_of_sight(pts[k], pts[k + 1])) << k;
        }
    }
}

TEST(Route, WallWithAGap) {
    // Wall x in (29, 30] (cells i = 30), gap j = 41..44.
    const Dgm d = walls(60, 50, [](int i, int j) { return i == 30 && (j < 41 || j > 44); });
    const auto m = map_of(d, level());
    EXPECT_TRUE(m->blocked(30, 10));
    EXPECT_FALSE(m->blocked(30, 42));
    const Vec3 s{10.5, 10.5, kAlt}, e{50.5, 10.5, kAlt};
    const Route r(m, s, e);
    expect_valid(r, *m);
    bool through_gap = false;
    for (const auto& p : r.points())
        if (cell_index(p.x, 60) == 30) through_gap = through_gap || (p.y > 40 && p.y < 44);
    EXPECT_TRUE(through_gap);
    // Lower bound: S to the nearest gap cell centre (29.5, 40.5) and back down to E; the
    // grid path is at most a few cell diagonals longer.
    const double via_gap = std::hypot(29.5 - 10.5, 40.5 - 10.5) + std::hypot(50.5 - 29.5, 40.5 - 10.5);
    EXPECT_GE(r.horizontal_length(), via_gap);
    EXPECT_LE(r.horizontal_length(), 1.09 * via_gap);  // octile vs Euclidean: at most 8.3 % longer
    EXPECT_DOUBLE_EQ(r.length(), r.horizontal_length());  // level route
    for (const auto& p : r.points()) EXPECT_EQ(p.z, kAlt);
    // The straight line to E crosses the wall; from S the farthest visible route
    // point within 100 m lies before the gap, within 100 m, and the segment to it is clear.
    EXPECT_FALSE(m->line_of_sight(s, e));
    const auto m100 = map_of(d, level(100));
    const Route r100(m100, s, e);
    std::size_t progress = 0;
    const Vec3 aim = r100.local_target(s, progress);
    EXPECT_EQ(progress, 0u);
    EXPECT_TRUE(m100->line_of_sight(s, aim));
    EXPECT_LE(std::hypot(aim.x - s.x, aim.y - s.y), 100.0);
    EXPECT_GT(std::hypot(aim.x - s.x, aim.y - s.y), 20.0);
    EXPECT_LT(aim.x, 30.0);
    // Near E the local target is E itself.
    progress = 0;
    EXPECT_EQ(r100.local_target({48, 14, kAlt}, progress), e);
    EXPECT_GT(progress, r100.points().size() / 2);
}

TEST(Route, LineOfSightFollowsTheEvaluatorsCellLookup) {
    const Dgm d = walls(20, 30, [](int i, int j) { return i == 10 && j == 10; });  // cell (9, 10] x (9, 10]
    const auto m = map_of(d, level());
    EXPECT_FALSE(m->line_of_sight({5, 9.5, kAlt}, {15, 9.5, kAlt}));   // through the cell
    EXPECT_TRUE(m->line_of_sight({5, 10.5, kAlt}, {15, 10.5, kAlt}));  // beside it
    // Through the cell's corner point (9, 9): the lookup ceil() gives cell (9, 9), free;
    // a hair above the corner the segment enters (10, 10).
    EXPECT_TRUE(m->line_of_sight({8, 8, kAlt}, {10, 10 - 2e-9, kAlt}) == false);
    EXPECT_TRUE(m->line_of_sight({5, 9, kAlt}, {9, 9, kAlt}));
    // Above H + H_safe = 50 the wall is no obstacle.
    EXPECT_TRUE(m->line_of_sight({5, 9.5, 50.5}, {15, 9.5, 50.5}));
    EXPECT_FALSE(m->line_of_sight({5, 9.5, 50.0}, {15, 9.5, 50.0}));
    // The region margin (R = 1 here).
    EXPECT_FALSE(m->line_of_sight({0.5, 5, kAlt}, {5, 5, kAlt}));
}

TEST(Route, UnreachableTargetIsAClearError) {
    // A closed ring of walls around the target.
    const Dgm d = walls(60, 50, [](int i, int j) {
        const int a = std::abs(i - 45), b = std::abs(j - 45);
        return std::max(a, b) == 8;
    });
    const auto m = map_of(d, level());
    try {
        const Route r(m, {10.5, 10.5, kAlt}, {45.5, 45.5, kAlt});
        FAIL() << "a route into a closed ring";
    } catch (const RouteError& e) {
        const std::string what = e.what();
        EXPECT_NE(what.find("unreachable"), std::string::npos) << what;
        EXPECT_NE(what.find("(45.5, 45.5)"), std::string::npos) << what;
        EXPECT_NE(what.find("altitude 40"), std::string::npos) << what;
    }
    // A target inside a wall is named as such.
    EXPECT_THROW(Route(m, {10.5, 10.5, kAlt}, {52.5, 45.5, kAlt}), RouteError);
}

TEST(Route, ClimbingOverAWall) {
    // A wall across the whole map: level flight cannot pass, climbing can.
    const Dgm d = walls(60, 30, [](int i, int) { return i >= 30 && i <= 32; });
    EXPECT_THROW(Route(map_of(d, level()), {10.5, 20.5, kAlt}, {50.5, 20.5, kAlt}), RouteError);
    RouteParams p = level();
    p.climb = true;
    p.climb_slope = 0.5;
    const auto m = map_of(d, p);
    const Route r(m, {10.5, 20.5, kAlt}, {50.5, 20.5, kAlt});
    expect_valid(r, *m);
    const auto& pts = r.points();
    double top = 0;
    for (std::size_t k = 1; k + 1 < pts.size(); ++k) {
        const int i = cell_index(pts[k].x, 60);
        EXPECT_GE(pts[k].z, m->required_altitude(i, cell_index(pts[k].y, 60)));
        if (i >= 30 && i <= 32) {
            EXPECT_DOUBLE_EQ(pts[k].z, 30 + 20 + 2);
        }
        top = std::max(top, pts[k].z);
        if (k + 2 < pts.size()) {
            EXPECT_LE(std::abs(pts[k + 1].z - pts[k].z), 0.5 * std::hypot(pts[k + 1].x - pts[k].x, pts[k + 1].y - pts[k].y) + 1e-12);
        }
    }
    EXPECT_DOUBLE_EQ(top, 52.0);
    // The straight line across at the route's crest altitude is clear; at 40 it is not.
    EXPECT_TRUE(m->line_of_sight({20, 20.5, 52}, {40, 20.5, 52}));
    EXPECT_FALSE(m->line_of_sight({20, 20.5, kAlt}, {40, 20.5, kAlt}));
    // Ceiling below the crest: unreachable again.
    p.ceiling = 50;
    EXPECT_THROW(Route(map_of(d, p), {10.5, 20.5, kAlt}, {50.5, 20.5, kAlt}), RouteError);
}

TEST(Route, ParametersAreChecked) {
    RouteParams p = level();
    p.look_ahead = 0;
    EXPECT_THROW(p.validate(), std::invalid_argument);
    p = level();
    p.clearance = -1;
    EXPECT_THROW(p.validate(), std::invalid_argument);
}

// A U-shaped pocket between the start and the target, open toward the start:
// buildings 60 m high (mission altitude 40, H_safe 20), R = 5, the planning DGM
// dilated by 5 as in Scenario 2.
World pocket_world() {
    World w;
    w.params = scenario_params(ScenarioId::Urban);
    w.params.region = {{0, 0, 0}, {200, 200, 120}};
    const Dgm phys = walls(200, 60, [](int i, int j) {
        const bool bottom = j >= 121 && j <= 126 && i >= 61 && i <= 140;
        const bool arms = j >= 71 && j <= 126 && ((i >= 61 && i <= 66) || (i >= 135 && i <= 140));
        return bottom || arms;
    });
    w.physical = std::make_shared<const Dgm>(phys);
    w.planning = std::make_shared<const Dgm>(dilate_square(phys, 5));
    return w;
}

TEST(Route, GuidedFlightLeavesThePocketTheUnguidedPlannerStallsIn) {
    const World w = pocket_world();
    PlannedAgent a;
    a.id = 1;
    a.label = "T.1";
    a.radius = 5;
    a.start = {100, 20, kAlt};
    a.target = {100, 180, kAlt};
    a.time_limit = 120;
    PscmOptions o;
    o.optimizer = "RandomSearch";  // the spec's stand-in
    o.base_seed = 12345;
    o.cost = w.params.cost;
    const Pscm pscm(w, o);
    const FlightResult plain = pscm.run({}, {a}).planned[0];
    EXPECT_EQ(plain.status, Status::Timeout);
    // It stalls at the bottom of the pocket: between the arms, below the bottom wall's dilation.
    const Vec3 last = plain.waypoints.back();
    EXPECT_GT(last.x, 66 + 5);
    EXPECT_LT(last.x, 134 - 5);
    EXPECT_GT(last.y, 100);
    EXPECT_LT(last.y, 121 - 5);
    EXPECT_TRUE(plain.aims.empty());

    RouteParams p;
    p.altitude = kAlt;
    p.radius = 5;
    p.ceiling = 115;
    const auto map = std::make_shared<const RouteMap>(*w.planning, std::span<const Cylinder>{}, w.params.region.lo,
                                                      w.params.region.hi, p);
    a.route = std::make_shared<const Route>(map, a.start, a.target);
    expect_valid(*a.route, *map);
    const FlightResult guided = pscm.run({}, {a}).planned[0];
    EXPECT_EQ(guided.status, Status::Reached);
    ASSERT_EQ(guided.aims.size(), static_cast<std::size_t>(guided.steps));
    EXPECT_EQ(guided.aims.back(), a.target);
    // Never inside the planning DGM's H_safe band: every waypoint at least H_safe above it.
    for (const auto& q : guided.waypoints) EXPECT_GT(q.z - w.planning->height(q.x, q.y), 20.0);
    // Around an arm (x <= 66 + 5 + 5 or >= 134 - 10): much longer than the straight 160 m.
    EXPECT_GT(a.route->horizontal_length(), 190.0);
    EXPECT_GE(guided.length, a.route->horizontal_length() * 0.8);
}

}  // namespace
}  // namespace mh::uav
