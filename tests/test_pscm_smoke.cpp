// The scenario smoke test of ../shared/specs/uav.md section 9.3-6: SiMIDCS,
// one test UAV per mission, both scenarios, against the lower bounds of 6.6.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <vector>

#include "experiments/uav/uav_experiment.hpp"
#include "experiments/uav/uav_report.hpp"

namespace mh::uav {
namespace {

// A TIMEOUT flight that ended in the one-step planner's stall: its last
// `n` steps are vertical hops of minimum length whose chosen plans carry no
// penalty (C2..C6 = 0). Every move with a horizontal component costs more,
// because the UAV sits at the closed end of a pocket between buildings
// (docs/uav-planner.md, "Failures").
bool ends_in_vertical_stall(const FlightResult& f, int n) {
    if (f.steps < n) return false;
    for (int k = f.steps - n; k < f.steps; ++k) {
        const StepLog& s = f.log[static_cast<std::size_t>(k)];
        const Vec3 d = f.waypoints[static_cast<std::size_t>(k) + 1] - f.waypoints[static_cast<std::size_t>(k)];
        if (norm_h(d) > 1e-3 || std::abs(s.decision.l - 2.0) > 1e-6) return false;
        if (s.terms.c2 + s.terms.c3 + s.terms.c4 + s.terms.c5 + s.terms.c6 != 0) return false;
    }
    return true;
}

struct SmokeFlight {
    FlightResult flight;
    LowerBound bound;
};

// SiMIDCS, `paper` profile, one UAV per mission (spec 9.3-6).
std::vector<SmokeFlight> smoke_flights(ScenarioId id, World& w) {
    w = build_world(id);
    const auto inter = interference_agents(w);
    PscmOptions o;
    o.optimizer = "SiMIDCS";
    o.base_seed = uav_base_seed("SiMIDCS", w.params.name, 0);
    o.cost = w.params.cost;
    std::vector<SmokeFlight> out;
    for (int uav = 1; uav <= 4; ++uav) {
        const Mission m = missions(id)[static_cast<std::size_t>(uav - 1)];
        out.push_back({run_test_uav(w, inter, o, uav), straight_line_bound(m.start, m.end, 10, 10)});
        const auto& f = out.back().flight;
        std::printf("%s mission %d: %s, %d steps (n_min %lld), L = %.2f (L_min %.2f)\n", w.params.name.c_str(), uav,
                    std::string(to_string(f.status)).c_str(), f.steps, out.back().bound.n_min, f.length,
                    out.back().bound.l_min);
    }
    return out;
}

// The spec's expectation: all REACHED, no collision, N and L in [bound, 1.5 bound].
void expect_spec_smoke(const World& w, const std::vector<SmokeFlight>& flights) {
    for (std::size_t i = 0; i < flights.size(); ++i) {
        const auto& [f, b] = flights[i];
        EXPECT_GE(f.min_uav_clearance, 0.0);
        EXPECT_GE(f.min_terrain_clearance, 0.0);
        EXPECT_EQ(f.status, Status::Reached) << w.params.name << " mission " << i + 1 << " " << f.offender;
        EXPECT_GE(f.steps, b.n_min);
        EXPECT_LE(f.steps, 1.5 * static_cast<double>(b.n_min));
        EXPECT_GE(f.length, b.l_min);
        EXPECT_LE(f.length, 1.5 * b.l_min);
    }
}

TEST(UavSmoke, Scenario1AsTheSpecExpects) {
    World w;
    const auto flights = smoke_flights(ScenarioId::Field, w);
    expect_spec_smoke(w, flights);
}

// The spec's expectation for Scenario 2 does not hold in the spec's own
// world: our flights of missions 3 and 4 run into concave corners of the
// section 1.6 city that are fixed points of the section 3 cost (UavStall
// below proves one by exhaustive search; SiMIDCS reaches the target in 0 of
// 30 mission-3 flights; tools/crosscheck replays the flights independently;
// docs/uav-planner.md, "Failures"). Kept as written, not loosened, and
// disabled; run it with --gtest_also_run_disabled_tests.
TEST(UavSmoke, DISABLED_Scenario2AsTheSpecExpects) {
    World w;
    const auto flights = smoke_flights(ScenarioId::Urban, w);
    expect_spec_smoke(w, flights);
}

// What Scenario 2 does today, pinned so that a change is noticed: no
// collision; missions 1 and 2 REACHED within the bounds; the others TIMEOUT
// in the one-step planner's vertical stall.
TEST(UavSmoke, Scenario2TodayReachesTwoAndStallsInPockets) {
    World w;
    const auto flights = smoke_flights(ScenarioId::Urban, w);
    int reached = 0;
    for (std::size_t i = 0; i < flights.size(); ++i) {
        const auto& [f, b] = flights[i];
        EXPECT_GE(f.min_uav_clearance, 0.0);
        EXPECT_GE(f.min_terrain_clearance, 0.0);
        if (f.status == Status::Reached) {
            EXPECT_LE(f.steps, 1.5 * static_cast<double>(b.n_min));
            EXPECT_LE(f.length, 1.5 * b.l_min);
            ++reached;
        } else {
            EXPECT_EQ(f.status, Status::Timeout) << "mission " << i + 1 << " " << f.offender;
            EXPECT_EQ(f.steps, w.params.time_limit);
            EXPECT_TRUE(ends_in_vertical_stall(f, 20)) << "mission " << i + 1;
        }
    }
    EXPECT_GE(reached, 2);
}

// Why Scenario 2 flights TIMEOUT: the corner where every mission-3 flight of
// the good optimizers ends (143 of the 306 TIMEOUTs of results/uav_scenario2,
// and the spec's stand-in random search too). The UAV has slid along the
// dilated wall of a 39 m building (planning cells i <= 549) into the wall of a
// 41 m building (j >= 432); the target lies at (-0.54, +0.84), into the
// corner. Exhaustive search over the decision box shows the corner is a fixed
// point of the spec's cost: the cheapest plan is a vertical hop of minimum
// length with no penalty, and every plan that makes progress toward the
// target puts balls less than H_safe above a roof (thousands of Punish). A
// one-step planner can leave only by climbing 20 m, which C1 never rewards.
TEST(UavStall, CornerOfScenario2Mission3IsAFixedPointOfTheCost) {
    const World w = build_world(ScenarioId::Urban);
    const Mission m = missions(ScenarioId::Urban)[2];
    // The waypoint of SiMIDCS T.3 at step 200 (bits from its run log).
    const Vec3 p{549.0000002260089, 430.9999958419444, 38.04331790614829};
    const Dgm& plan = *w.planning;
    EXPECT_EQ(plan.height(p.x, p.y), 0);             // the UAV's own cell (550, 431) is open
    EXPECT_NEAR(plan.at(549, 431), 39.0, 1.0);       // one cell to -x: the 39 m building, dilated
    EXPECT_NEAR(plan.at(550, 432), 41.0, 1.0);       // one cell to +y: the 41 m building, dilated
    EXPECT_EQ(w.physical->at(547, 431), 0);          // physically the street is still open ...
    EXPECT_GT(w.physical->at(544, 431), 38.0);       // ... up to the buildings themselves
    EXPECT_GT(w.physical->at(550, 437), 40.0);

    PlanContext c;
    c.position = p;
    c.start = m.start;
    c.target = m.end;
    c.radius = w.params.radius;
    const LocalPathCost f("stall", plan, w.cylinders, w.params.region, c, w.params.cost);
    const Vec3 to_target = m.end - p;
    const double dh = norm_h(to_target);
    double best = kNoClearance, best_progress = kNoClearance;
    std::array<double, 3> arg{};
    for (int il = 0; il <= 16; ++il)
        for (int it = 0; it <= 90; ++it)
            for (int ip = -90; ip <= 90; ++ip) {
                const std::array<double, 3> x{2.0 + 0.5 * il, it * kPi / 90, ip * kPi / 90};
                const double v = f.evaluate(x);
                const Vec3 d = f.displacement_of(x);
                const double progress = (d.x * to_target.x + d.y * to_target.y) / dh;
                if (v < best) best = v, arg = x;
                if (progress >= 0.05) best_progress = std::min(best_progress, v);
            }
    EXPECT_EQ(arg[0], 2.0);  // a hop of minimum length ...
    EXPECT_LT(norm_h(f.displacement_of(arg)), 1e-12) << arg[1] << " " << arg[2];  // ... straight up or down
    const CostTerms t = f.terms(arg);
    EXPECT_EQ(t.c2 + t.c3 + t.c4 + t.c5 + t.c6, 0.0);
    // C1 of the hop from the formula (spec 3.1): |Delta| + w_k(P' - E).
    const Vec3 e = f.displacement_of(arg) + p - m.end;
    const double k = 1 + std::sqrt(norm(e) / norm(m.end - m.start));
    EXPECT_NEAR(t.c1, 2.0 + std::sqrt(k * k * (e.x * e.x + e.y * e.y) + e.z * e.z), 1e-9);
    // Every plan with 5 cm of progress toward the target costs more than
    // 1000 Punish above the hop.
    EXPECT_GT(best_progress - best, 1000 * w.params.cost.punish) << best_progress << " vs " << best;

    // The same state evaluated by the independent Python implementation of
    // the spec in tools/crosscheck (uavlib.py): C1, C2, C6 and the total
    // (C3 = C4 = C5 = 0 in each).
    struct Ref {
        std::array<double, 3> x;
        double c1, c2, c6, total;
    };
    const Ref refs[] = {
        {{2, 0, -kPi}, 1119.0007708857788, 0, 0, 1119.0007708857788},                      // hop up
        {{2, kPi, 0}, 1119.0126955781536, 0, 0, 1119.0126955781536},                       // hop down
        {{10, 0.017453292519943295, -kPi}, 1126.8378782335678, 11536167.190608576, 113474.77789663841,
         11650768.806383448},                                                              // steep climb into the corner
        {{10, kPi / 2, 2.145}, 1105.2648604617771, 225491413.66861123, 25992108.180928573,
         251484627.11440027},                                                              // level toward the target
        {{5, kPi / 2, 0}, 1128.1167131494392, 0, 0, 1128.1167131494392},                   // level, away (+x)
    };
    for (const Ref& r : refs) {
        const CostTerms u = f.terms(r.x);
        const auto near = [](double a, double b) { return std::abs(a - b) <= 1e-12 * std::max(1.0, std::abs(b)); };
        EXPECT_TRUE(near(u.c1, r.c1)) << u.c1 << " vs " << r.c1;
        EXPECT_TRUE(near(u.c2, r.c2)) << u.c2 << " vs " << r.c2;
        EXPECT_EQ(u.c3 + u.c4 + u.c5, 0.0);
        EXPECT_TRUE(near(u.c6, r.c6)) << u.c6 << " vs " << r.c6;
        EXPECT_TRUE(near(u.total, r.total)) << u.total << " vs " << r.total;
    }
}

}  // namespace
}  // namespace mh::uav
