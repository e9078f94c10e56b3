// The PSCM planner (Plan Separation and Consolidation Method) of
// ../shared/specs/uav.md section 5: discrete time steps in which the active
// UAVs plan one step each in a fixed order (scripted UAVs first, then planned
// UAVs, ascending id), every finished plan becoming a temporary obstacle
// (a capsule: segment plus radius) for the UAVs planned after it in the same
// step; then all UAVs move simultaneously, the termination conditions of
// section 5.4 are tested on the executed segments with exact physical tests,
// and the temporary obstacles are cleared.
//
// Visibility groups. Every UAV belongs to a group; a planned UAV lists the
// groups it `sees`. It sees a temporary obstacle if the owner's group is in
// its set, and it can physically collide only with UAVs of those groups.
//   swarm mode:      every planned UAV sees the swarm's own group (and the
//                    scripted groups it must avoid);
//   experiment mode: test UAVs see only the interference group (6.2), so they
//                    neither avoid nor collide with one another.
// In the pursuit the evader (group "target") is seen by no pursuer: it is
// their target, not an obstacle.
//
// Each local plan is one run of a registered optimizer on LocalPathCost (an
// mh::Problem, D = 3) in an mh::EvalContext seeded with plan_seed(base, u, t)
// (section 1.4), run by mh::run_optimizer. A UAV's flight therefore depends
// only on the world, its own id and what it sees, never on thread counts or on
// how many UAVs were planned before it.
#pragma once

#include <array>
#include <cstdint>
#include <limits>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "planning/cost.hpp"
#include "planning/dgm.hpp"
#include "planning/interference.hpp"
#include "planning/obstacles.hpp"
#include "planning/route.hpp"
#include "planning/scenario.hpp"
#include "planning/uav_model.hpp"

namespace mh::uav {

enum class Status { Active, Reached, CollisionTerrain, CollisionObstacle, CollisionUav, Timeout, OutOfBounds };
// "ACTIVE", "REACHED", "COLLISION_TERRAIN", "COLLISION_OBSTACLE", "COLLISION_UAV", "TIMEOUT", "OUT_OF_BOUNDS".
std::string_view to_string(Status s) noexcept;
// The inverse of to_string; throws std::invalid_argument.
Status parse_status(std::string_view s);

// A scripted UAV (interference UAV, pursuit evader): it follows a fixed
// position list, never terminates and ignores terrain.
struct ScriptedAgent {
    int id = 0;
    std::string label;        // "I.3", "evader"
    std::string group;        // "interference", "target"
    double radius = 0;
    std::vector<Vec3> path;   // path[t]: position at the start of step t (t = 0..)
};
// Interference UAV u scripted for `steps` steps (path of steps + 1 points),
// group "interference", label "I.<id>".
ScriptedAgent interference_agent(const InterferenceUav& u, int steps);
// The pursuit evader of section 7: C + rho (cos w t, sin w t, 0), group "target".
ScriptedAgent circle_evader(int id, Vec3 centre, double rho, double omega, double radius, int steps);

// A planned UAV (test UAV, swarm member, pursuer).
struct PlannedAgent {
    int id = 0;                      // the u of plan_seed(base, u, t); the ordering key
    std::string label;               // "T.17", "P.3"
    int mission = 0;                 // Table 6 mission (0: none)
    std::string group = "test";
    std::vector<std::string> sees = {"interference"};
    double radius = 3;
    Vec3 start;
    Vec3 target;                     // static target E
    // If >= 0: the target at step t is scripted agent [target_agent]'s
    // position at t + 1 (the pursuit, section 7), and D_ref uses its position at 0.
    int target_agent = -1;
    double target_radius = 10;
    bool target_inclusive = false;   // REACHED when distance < r (false) or <= r (true, the capture)
    int time_limit = 100;            // T_lim
    // Global guidance (planning/route.hpp): if set, every local plan aims at
    // route->local_target(P) instead of the target (C1 against it, D_ref still
    // from the target); the target and the REACHED test stay the target's.
    // Shared read-only: one route per (mission, start).
    std::shared_ptr<const Route> route;
};

struct PscmOptions {
    std::string optimizer = "SiMIDCS";
    std::map<std::string, std::string> optimizer_params;
    int population = 30;
    long long evaluations = 900;
    std::uint64_t base_seed = 0;
    bool fail_out_of_bounds = false;  // OUT_OF_BOUNDS as a failure (section 5.4); default: only counted
    CostParams cost;
};

// One executed step of a planned UAV (the plan that ended at waypoint t + 1).
struct StepLog {
    Decision decision;       // the optimizer's best (l, theta, phi) after the clamping of section 3.8
    CostTerms terms;         // the chosen plan's C1..C6 and cost
    long long fes = 0;       // evaluations used
    int visible_obstacles = 0;  // temporary obstacles in the plan's C5 context
};

inline constexpr double kNoClearance = std::numeric_limits<double>::infinity();

struct FlightResult {
    int id = 0;
    std::string label;
    int mission = 0;
    Status status = Status::Active;
    int steps = 0;                   // steps executed (waypoints after the start)
    std::string offender;            // "obstacle:9", "uav:I.3", "cell:235,154"; empty otherwise
    std::vector<Vec3> waypoints;     // waypoint 0 = start
    std::vector<StepLog> log;        // log[k]: the step that ended at waypoint k + 1
    std::vector<Vec3> aims;          // guided flights: aims[k] = the local target of step k (empty otherwise)
    double length = 0;               // flown length
    double final_distance = 0;       // |last waypoint - target|
    // Minimum clearances over the flight (kNoClearance where nothing was near):
    double min_terrain_clearance = kNoClearance;   // ball centre to the nearest terrain column (window of
                                                    // ceil(R) + 1 cells) minus R, over the sampled centres
    double min_obstacle_clearance = kNoClearance;  // horizontal segment-to-axis distance minus r_m minus R
    double min_uav_clearance = kNoClearance;       // closest approach to a present UAV minus both radii
    int out_of_bounds_steps = 0;
    std::array<int, 5> penalised_steps{};          // steps whose chosen plan had C2, C3, C4, C5, C6 > 0
};

struct SimulationResult {
    std::vector<FlightResult> planned;   // in the order given
    std::vector<ScriptedAgent> scripted; // paths cut to steps + 1 points
    int steps = 0;                       // steps simulated
    // Per step t = 0..steps-1: the minimum closest approach (centre distance)
    // over pairs of planned UAVs that see each other and are both present; +inf if none.
    std::vector<double> min_pair_distance;
    // Per step: the C5 context size of each planned UAV that planned in that step (tests).
    std::vector<std::vector<std::pair<int, int>>> contexts;  // (uav id, visible obstacles)
};

// The physical world the planner needs (a World of scenario.hpp fits).
class Pscm {
public:
    // Throws std::invalid_argument for an unknown optimizer or invalid parameters.
    Pscm(const World& world, PscmOptions options);

    // Runs PSCM until no planned UAV is active. Planned ids must be unique;
    // scripted paths must be long enough (max T_lim + 1 points).
    SimulationResult run(std::vector<ScriptedAgent> scripted, const std::vector<PlannedAgent>& planned) const;

    const PscmOptions& options() const noexcept { return options_; }

private:
    const World& world_;
    PscmOptions options_;
};

// --- The physical tests of section 5.4 (exposed for tests) ---

inline constexpr double kCollisionTolerance = 1e-9;

// Distance from c to the terrain column box [i-1, i] x [j-1, j] x (-inf, H(i, j)].
double column_distance(Vec3 c, int i, int j, double h) noexcept;

struct TerrainTest {
    bool collides = false;
    int i = 0, j = 0;                   // the first colliding cell (1-based)
    double min_distance = kNoClearance; // min centre-to-column distance over samples and window
};
// The swept ball (segment [p, q], radius r) against the physical DGM:
// ceil(|q - p| / 0.25) + 1 samples, window |i - ceil(cx)| <= ceil(r) + 1 inside the grid.
TerrainTest terrain_test(const Dgm& physical, Vec3 p, Vec3 q, double r) noexcept;

// 2-D distance from (cx, cy) to the horizontal projection of [p, q].
double segment_axis_distance(Vec3 p, Vec3 q, double cx, double cy) noexcept;

// Closest approach of two UAVs moving linearly and synchronously from p to p2
// and from q to q2 over one step.
double closest_approach(Vec3 p, Vec3 p2, Vec3 q, Vec3 q2) noexcept;

}  // namespace mh::uav
