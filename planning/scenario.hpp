// Scenario parameters (../shared/specs/uav.md section 3.9, Table P), the
// missions of Table 6 (section 6.1) and the worlds built from them.
#pragma once

#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "planning/cost.hpp"
#include "planning/dgm.hpp"
#include "planning/interference.hpp"
#include "planning/obstacles.hpp"
#include "planning/uav_model.hpp"

namespace mh::uav {

enum class ScenarioId { Field = 1, Urban = 2, Pursuit = 3 };

// The window of the planning-DGM dilation (section 1.6): the square of side
// 2 w_d + 1 (the spec's default) or the optional disc
// {(di, dj) : di^2 + dj^2 <= (w_d + 0.5)^2}.
enum class DilationWindow { Square, Disc };
// "square", "disc"; parse throws std::invalid_argument.
DilationWindow parse_dilation_window(std::string_view s);
std::string_view to_string(DilationWindow w) noexcept;

struct ScenarioParams {
    ScenarioId id = ScenarioId::Field;
    std::string name;           // "scenario1", "scenario2", "pursuit"
    int grid = 513;             // DGM size, n_x = n_y
    int dilation = 0;           // planning-DGM dilation half-width w_d
    DilationWindow dilation_window = DilationWindow::Square;
    Box region;                 // [LBx, UBx] x [LBy, UBy] x [LBh, UBh]
    double radius = 3;          // UAV radius R (all UAVs)
    double target_radius = 10;  // r_target (pursuit: capture distance 30)
    int time_limit = 100;       // T_lim, steps
    double altitude = 100;      // mission altitude
    int population = 30;        // optimizer population
    long long evaluations = 900;  // optimizer budget per local plan
    CostParams cost;            // evaluator constants (Table 7 / Table P)
};

ScenarioParams scenario_params(ScenarioId id);

struct Mission {
    int index = 0;  // 1..4
    Vec3 start, end;
};
// Table 6 (the four missions of Scenario 1 or 2; none for the pursuit).
std::vector<Mission> missions(ScenarioId id);

// Everything static of a world: both DGMs (identical in Scenario 1), the
// static cylinders and the region.
struct World {
    ScenarioParams params;
    std::shared_ptr<const Dgm> physical;
    std::shared_ptr<const Dgm> planning;
    std::vector<Cylinder> cylinders;
    std::vector<InterferenceUav> interference;
};

// Builds the default world of a scenario (generates the terrain: ~0.1-1 s),
// its planning DGM dilated with `window` (Scenario 2; the others have w_d = 0).
World build_world(ScenarioId id, DilationWindow window = DilationWindow::Square);

}  // namespace mh::uav
