// The PSCM planner (../shared/specs/uav.md section 5): the physical tests of
// section 5.4 with the values of section 9.1, every status code in a
// constructed situation, and the integration tests of section 9.3.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <memory>

#include "planning/pscm.hpp"
#include "planning/scenario.hpp"

namespace mh::uav {
namespace {

World flat_world(int n = 600) {
    World w;
    w.params = scenario_params(ScenarioId::Field);
    auto d = std::make_shared<const Dgm>(Dgm(n, n, 0.0));
    w.physical = d;
    w.planning = d;
    return w;
}

PlannedAgent agent(int id, Vec3 s, Vec3 e, double r = 3, int tlim = 100) {
    PlannedAgent a;
    a.id = id;
    a.label = "U" + std::to_string(id);
    a.start = s;
    a.target = e;
    a.radius = r;
    a.time_limit = tlim;
    a.group = "swarm";
    a.sees = {"swarm", "interference"};
    return a;
}

PscmOptions stand_in(Profile p = Profile::Paper) {
    PscmOptions o;
    o.optimizer = "RandomSearch";
    o.base_seed = 12345;
    o.cost.profile = p;
    return o;
}

ScriptedAgent still(int id, Vec3 p, double r, int steps, const std::string& group = "interference") {
    ScriptedAgent a;
    a.id = id;
    a.label = "S" + std::to_string(id);
    a.group = group;
    a.radius = r;
    a.path.assign(static_cast<std::size_t>(steps) + 1, p);
    return a;
}

// --- section 9.1 collision tests ---

TEST(PscmPhysical, ClosestApproach) {
    const Vec3 p{0, 0, 100}, p2{10, 0, 100};
    EXPECT_NEAR(closest_approach(p, p2, {10, -5, 100}, {0, 5, 100}), 0.0, 1e-12);  // tau* = 0.5
    EXPECT_NEAR(closest_approach(p, p2, {0, 10, 100}, {10, 10, 100}), 10.0, 1e-12);
    EXPECT_NEAR(closest_approach(p, p2, {5, 5, 100}, {5, 15, 100}), std::sqrt(50.0), 1e-12);
    // the segment-to-segment distance of that case is 5 < 9: C5 penalises it, the physical test does not fail it
    EXPECT_NEAR(point_segment_distance({5, 5, 100}, p, p2), 5.0, 1e-12);
    // identical motion: delta = 0, tau* = 0
    EXPECT_NEAR(closest_approach(p, p2, {0, 3, 100}, {10, 3, 100}), 3.0, 1e-12);
}

TEST(PscmPhysical, BallAgainstColumn) {
    EXPECT_NEAR(column_distance({8.5, 5.5, 51}, 11, 6, 50), std::sqrt(1.5 * 1.5 + 1.0), 1e-12);
    EXPECT_NEAR(column_distance({8.5, 5.5, 53}, 11, 6, 50), std::sqrt(1.5 * 1.5 + 9.0), 1e-12);
    Dgm h(600, 600, 0.0);
    h.at(11, 6) = 50;
    const TerrainTest hit = terrain_test(h, {8.5, 5.5, 51}, {8.5, 5.5, 51}, 3);
    EXPECT_TRUE(hit.collides);
    EXPECT_EQ(hit.i, 11);
    EXPECT_EQ(hit.j, 6);
    EXPECT_NEAR(hit.min_distance, 1.8027756377319946, 1e-12);
    EXPECT_FALSE(terrain_test(h, {8.5, 5.5, 53}, {8.5, 5.5, 53}, 3).collides);
    EXPECT_EQ(h.height(8.5, 5.5), 0.0);  // the centre lookup sees nothing there
    // a swept segment passing over the column low enough collides somewhere along it
    EXPECT_TRUE(terrain_test(h, {2.5, 5.5, 52}, {20.5, 5.5, 52}, 3).collides);
    EXPECT_FALSE(terrain_test(h, {2.5, 5.5, 53.5}, {20.5, 5.5, 53.5}, 3).collides);
    // ground level 0 is a cell top like any other
    EXPECT_TRUE(terrain_test(Dgm(50, 50, 0.0), {20, 20, 2.9}, {20, 20, 2.9}, 3).collides);
}

TEST(PscmPhysical, CylinderDistance) {
    EXPECT_NEAR(segment_axis_distance({80, 82, 0}, {90, 82, 50}, 100, 100), std::sqrt(100.0 + 324.0), 1e-9);
    EXPECT_GT(segment_axis_distance({80, 82, 0}, {90, 82, 0}, 100, 100), 15.39 + 3);
    EXPECT_NEAR(segment_axis_distance({85, 85, 0}, {95, 85, 0}, 100, 100), std::sqrt(25.0 + 225.0), 1e-9);
    EXPECT_LT(segment_axis_distance({85, 85, 0}, {95, 85, 0}, 100, 100), 15.39 + 3);
}

// --- every status code in a constructed situation ---

TEST(PscmStatus, ReachedAtStartAndTimeout) {
    const World w = flat_world();
    const Pscm pscm(w, stand_in());
    auto r = pscm.run({}, {agent(1, {100, 100, 100}, {105, 100, 100}), agent(2, {100, 300, 100}, {500, 300, 100}, 3, 3)});
    EXPECT_EQ(r.planned[0].status, Status::Reached);
    EXPECT_EQ(r.planned[0].steps, 0);
    EXPECT_EQ(r.planned[0].waypoints.size(), 1u);
    EXPECT_EQ(r.planned[1].status, Status::Timeout);
    EXPECT_EQ(r.planned[1].steps, 3);
    EXPECT_EQ(r.planned[1].waypoints.size(), 4u);
    EXPECT_EQ(r.steps, 3);
}

TEST(PscmStatus, TerrainAndObstacleAtStart) {
    World w = flat_world();
    auto d = std::make_shared<Dgm>(600, 600, 0.0);
    d->at(101, 101) = 120;
    w.physical = d;
    w.planning = d;
    w.cylinders = {{300, 300, 15.39}};
    const Pscm pscm(w, stand_in());
    auto r = pscm.run({}, {agent(1, {100.5, 100.5, 100}, {400, 100, 100}), agent(2, {310, 300, 100}, {500, 300, 100})});
    EXPECT_EQ(r.planned[0].status, Status::CollisionTerrain);
    EXPECT_EQ(r.planned[0].offender, "cell:101,101");
    EXPECT_EQ(r.planned[0].steps, 0);
    EXPECT_EQ(r.planned[1].status, Status::CollisionObstacle);
    EXPECT_EQ(r.planned[1].offender, "obstacle:1");
    EXPECT_EQ(r.planned[1].steps, 0);
    EXPECT_EQ(r.steps, 0);
}

TEST(PscmStatus, TerrainInFlight) {
    // The planning DGM is flat, the physical one has a 200 m wall across x in
    // (104, 107]: the planner flies straight into it and the physical test
    // fails the first step (the ball reaches x = 104 - 3 = 101 at once).
    World w = flat_world();
    auto phys = std::make_shared<Dgm>(600, 600, 0.0);
    for (int i = 105; i <= 107; ++i)
        for (int j = 1; j <= 600; ++j) phys->at(i, j) = 200;
    w.physical = phys;
    auto r = Pscm(w, stand_in()).run({}, {agent(1, {100, 100, 100}, {300, 100, 100})});
    const FlightResult& f = r.planned[0];
    EXPECT_EQ(f.status, Status::CollisionTerrain);
    EXPECT_EQ(f.steps, 1);
    EXPECT_EQ(f.waypoints.size(), 2u);
    EXPECT_EQ(f.offender.rfind("cell:105,", 0), 0u) << f.offender;
    EXPECT_LT(f.min_terrain_clearance, 0.0);
}

TEST(PscmStatus, UavCollisionWithScriptedAndBothPlanned) {
    const World w = flat_world();
    const Pscm pscm(w, stand_in());
    // a scripted ball of radius 50 whose centre is 30 m away: every step of <= 10 ends within 40 < 53
    auto r = pscm.run({still(7, {130, 100, 100}, 50, 100)}, {agent(1, {100, 100, 100}, {400, 100, 100})});
    EXPECT_EQ(r.planned[0].status, Status::CollisionUav);
    EXPECT_EQ(r.planned[0].offender, "uav:S7");
    EXPECT_EQ(r.planned[0].steps, 1);
    // two planned UAVs of radius 40, 20 m apart, mutually visible: both fail with each other as offender
    auto r2 = pscm.run({}, {agent(1, {100, 100, 100}, {400, 100, 100}, 40), agent(2, {100, 120, 100}, {400, 120, 100}, 40)});
    EXPECT_EQ(r2.planned[0].status, Status::CollisionUav);
    EXPECT_EQ(r2.planned[0].offender, "uav:U2");
    EXPECT_EQ(r2.planned[1].status, Status::CollisionUav);
    EXPECT_EQ(r2.planned[1].offender, "uav:U1");
    // the same pair in experiment mode (they do not see each other): no collision
    auto a1 = agent(1, {100, 100, 100}, {110, 100, 100}, 40), a2 = agent(2, {100, 120, 100}, {110, 120, 100}, 40);
    a1.group = a2.group = "test";
    a1.sees = a2.sees = {"interference"};
    auto r3 = pscm.run({}, {a1, a2});
    EXPECT_EQ(r3.planned[0].status, Status::Reached);
    EXPECT_EQ(r3.planned[1].status, Status::Reached);
}

TEST(PscmStatus, OutOfBounds) {
    const World w = flat_world();
    // x = 2 is below LBx + R = 4: the executed segment starts outside the margin
    PscmOptions o = stand_in();
    o.fail_out_of_bounds = true;
    auto r = Pscm(w, o).run({}, {agent(1, {2, 100, 100}, {300, 100, 100})});
    EXPECT_EQ(r.planned[0].status, Status::OutOfBounds);
    EXPECT_EQ(r.planned[0].steps, 1);
    EXPECT_EQ(r.planned[0].out_of_bounds_steps, 1);
    // by default it is only counted
    auto r2 = Pscm(w, stand_in()).run({}, {agent(1, {2, 100, 100}, {300, 100, 100})});
    EXPECT_EQ(r2.planned[0].status, Status::Reached);
    EXPECT_GE(r2.planned[0].out_of_bounds_steps, 1);
}

TEST(PscmStatus, Names) {
    for (Status s : {Status::Active, Status::Reached, Status::CollisionTerrain, Status::CollisionObstacle,
                     Status::CollisionUav, Status::Timeout, Status::OutOfBounds})
        EXPECT_EQ(parse_status(to_string(s)), s);
    EXPECT_THROW(parse_status("CRASHED"), std::invalid_argument);
}

TEST(PscmStatus, UnknownOptimizer) {
    const World w = flat_world();
    PscmOptions o;
    o.optimizer = "NoSuchOptimizer";
    EXPECT_THROW(Pscm(w, o), std::invalid_argument);
}

// --- section 9.3 integration tests ---

void expect_straight(const FlightResult& f, double y, double z, double tol) {
    for (const auto& p : f.waypoints) {
        EXPECT_LT(std::abs(p.y - y), tol);
        EXPECT_LT(std::abs(p.z - z), tol);
    }
}

TEST(PscmIntegration, EmptyWorld) {
    const World w = flat_world();
    for (Profile prof : {Profile::Paper, Profile::ReleasedCode}) {
        auto r = Pscm(w, stand_in(prof)).run({}, {agent(1, {100, 100, 100}, {300, 100, 100})});
        const FlightResult& f = r.planned[0];
        std::printf("empty world, %s: %d steps, L = %.3f\n", std::string(to_string(prof)).c_str(), f.steps, f.length);
        EXPECT_EQ(f.status, Status::Reached);
        EXPECT_GE(f.steps, 19);  // n_min = floor(190 / 10) + 1 = 20; about 21 expected
        EXPECT_LE(f.steps, 24);
        EXPECT_GE(f.length, 190.0);
        EXPECT_LE(f.length, 210.0);
        expect_straight(f, 100, 100, 4.0);
        for (int c : f.penalised_steps) EXPECT_EQ(c, 0);
        for (std::size_t k = 0; k < f.log.size(); ++k) {
            EXPECT_EQ(f.log[k].fes, 900);
            const double l = norm(f.waypoints[k + 1] - f.waypoints[k]);
            EXPECT_GE(l, 2 - 1e-9);
            EXPECT_LE(l, 10 + 1e-9);
        }
    }
}

TEST(PscmIntegration, SingleCylinder) {
    World w = flat_world();
    w.cylinders = {{200, 100, 15.39}};
    auto r = Pscm(w, stand_in()).run({}, {agent(1, {100, 100, 100}, {300, 100, 100})});
    const FlightResult& f = r.planned[0];
    std::printf("single cylinder, paper: %d steps, L = %.3f\n", f.steps, f.length);
    EXPECT_EQ(f.status, Status::Reached);
    EXPECT_GE(f.steps, 21);
    EXPECT_LE(f.steps, 35);  // about 27 expected
    double max_dev = 0;
    for (const auto& p : f.waypoints) {
        EXPECT_GE(std::hypot(p.x - 200, p.y - 100), 21.39 - 1e-9);
        max_dev = std::max(max_dev, std::abs(p.y - 100) + std::abs(p.z - 100));
    }
    EXPECT_GT(max_dev, 15.0);  // it bends round the obstacle
    EXPECT_GE(f.min_obstacle_clearance, 0.0);
    // paper_literal stalls in front of the band (section 3.1)
    auto lit = Pscm(w, stand_in(Profile::PaperLiteral)).run({}, {agent(1, {100, 100, 100}, {300, 100, 100}, 3, 60)});
    EXPECT_EQ(lit.planned[0].status, Status::Timeout);
    EXPECT_EQ(lit.planned[0].steps, 60);
}

TEST(PscmIntegration, HeadOnPairSwarmMode) {
    const World w = flat_world();
    auto r = Pscm(w, stand_in()).run({}, {agent(1, {100, 250, 100}, {400, 250, 100}), agent(2, {400, 250, 100}, {100, 250, 100})});
    EXPECT_EQ(r.planned[0].status, Status::Reached);
    EXPECT_EQ(r.planned[1].status, Status::Reached);
    double dmin = 1e300;
    for (double d : r.min_pair_distance) dmin = std::min(dmin, d);
    EXPECT_GE(dmin, 6.0);
    ASSERT_EQ(r.contexts.size(), static_cast<std::size_t>(r.steps));
    bool b_saw_a = false;
    for (const auto& step : r.contexts)
        for (auto [id, n] : step) {
            if (id == 1) {
                EXPECT_EQ(n, 0);  // A plans first: an empty C5 context every step
            }
            if (id == 2) b_saw_a = b_saw_a || n == 1;
        }
    EXPECT_TRUE(b_saw_a);
    std::printf("head-on pair: A %d steps, B %d steps, min centre distance %.3f\n", r.planned[0].steps,
                r.planned[1].steps, dmin);
}

TEST(PscmIntegration, TemporaryObstaclesClearedAndRemovedUavs) {
    const World w = flat_world();
    // U1 reaches its near target quickly; afterwards U2 must see no obstacle from it
    auto r = Pscm(w, stand_in()).run({}, {agent(1, {100, 250, 100}, {130, 250, 100}), agent(2, {100, 300, 100}, {400, 300, 100})});
    const int s1 = r.planned[0].steps;
    ASSERT_EQ(r.planned[0].status, Status::Reached);
    EXPECT_EQ(r.planned[0].waypoints.size(), static_cast<std::size_t>(s1) + 1);
    for (std::size_t t = 0; t < r.contexts.size(); ++t)
        for (auto [id, n] : r.contexts[t]) {
            if (id == 1) {
                EXPECT_LT(static_cast<int>(t), s1);  // a removed UAV never plans again
            }
            if (id == 2) {
                EXPECT_EQ(n, static_cast<int>(t) < s1 ? 1 : 0);
            }
        }
}

TEST(PscmIntegration, Scenario1StandIn) {
    const World w = build_world(ScenarioId::Field);
    std::vector<ScriptedAgent> inter;
    for (const auto& u : w.interference) inter.push_back(interference_agent(u, 100));
    const auto ms = missions(ScenarioId::Field);
    for (const auto& m : ms) {
        PlannedAgent a = agent(1, m.start, m.end);
        a.group = "test";
        a.sees = {"interference"};
        auto r = Pscm(w, stand_in()).run(inter, {a});
 const FlightResult& f = r.planned[0];
        std::printf("scenario 1 stand-in, mission %d: %d steps, L = %.3f\n", m.index, f.steps, f.length);
        EXPECT_EQ(f.status, Status::Reached) << "mission " << m.index << " " << f.offender;
        EXPECT_GE(f.steps, 42);  // n_min of mission 3
        EXPECT_LE(f.steps, 70);  // 50-61 expected
        for (const auto& p : f.waypoints) {
            for (const auto& c : w.cylinders) EXPECT_GE(std::hypot(p.x - c.cx, p.y - c.cy), 21.39 - 1e-9);
            EXPECT_GE(p.z - w.planning->height(p.x, p.y), 20.0) << "mission " << m.index;
        }
    }
    // paper_literal stalls on mission 3 in front of obstacle 9
    PlannedAgent a = agent(1, ms[2].start, ms[2].end);
    a.group = "test";
    a.sees = {"interference"};
    auto lit = Pscm(w, stand_in(Profile::PaperLiteral)).run(inter, {a});
    EXPECT_EQ(lit.planned[0].status, Status::Timeout);
    EXPECT_EQ(lit.planned[0].steps, 100);
}

TEST(PscmIntegration, InterferenceObstaclesVisible) {
    const World w = build_world(ScenarioId::Field);
    std::vector<ScriptedAgent> inter;
    for (const auto& u : w.interference) inter.push_back(interference_agent(u, 100));
    PlannedAgent a = agent(1, missions(ScenarioId::Field)[0].start, missions(ScenarioId::Field)[0].end, 3, 5);
    a.group = "test";
    a.sees = {"interference"};
    auto r = Pscm(w, stand_in()).run(inter, {a});
    for (const auto& step : r.contexts)
        for (auto [id, n] : step) EXPECT_EQ(n, 15);
    // the scripted paths are returned cut to the simulated steps
    EXPECT_EQ(r.scripted.size(), 15u);
    EXPECT_EQ(r.scripted[0].path.size(), static_cast<std::size_t>(r.steps) + 1);
    for (std::size_t t = 0; t + 1 < r.scripted[0].path.size(); ++t)
        EXPECT_NEAR(norm(r.scripted[0].path[t + 1] - r.scripted[0].path[t]), 5.0, 1e-9);
}

}  // namespace
}  // namespace mh::uav
