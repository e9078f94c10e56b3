#include "planning/scenario.hpp"

#include <stdexcept>

#include "planning/terrain_field.hpp"
#include "planning/terrain_urban.hpp"

namespace mh::uav {

DilationWindow parse_dilation_window(std::string_view s) {
    if (s == "square") return DilationWindow::Square;
    if (s == "disc") return DilationWindow::Disc;
    throw std::invalid_argument("'" + std::string(s) + "' is not one of square, disc");
}

std::string_view to_string(DilationWindow w) noexcept { return w == DilationWindow::Disc ? "disc" : "square"; }

ScenarioParams scenario_params(ScenarioId id) {
    ScenarioParams p;
    p.id = id;
    switch (id) {
        case ScenarioId::Field:
            p.name = "scenario1";
            p.grid = 513;
            p.dilation = 0;
            p.region = {{1, 1, 0}, {513, 513, 256}};
            p.radius = 3;
            p.target_radius = 10;
            p.time_limit = 100;
            p.altitude = 100;
            break;
        case ScenarioId::Urban:
            p.name = "scenario2";
            p.grid = 1000;
            p.dilation = 5;  // ceil(R)
            p.region = {{0, 0, 0}, {1000, 1000, 120}};
            p.radius = 5;
            p.target_radius = 10;
            p.time_limit = 200;
            p.altitude = 40;
            break;
        case ScenarioId::Pursuit:
            p.name = "pursuit";
            p.grid = 513;
            p.dilation = 0;
            p.region = {{1, 1, 0}, {513, 513, 256}};
            p.radius = 15;
            p.target_radius = 30;
            p.time_limit = 150;
            p.altitude = 100;
            break;
        default:
            throw std::invalid_argument("unknown scenario id");
    }
    return p;
}

std::vector<Mission> missions(ScenarioId id) {
    switch (id) {
        case ScenarioId::Field:
            return {{1, {102.6, 51.3, 100}, {307.8, 461.7, 100}},
                    {2, {205.2, 51.3, 100}, {410.4, 461.7, 100}},
                    {3, {307.8, 51.3, 100}, {205.2, 461.7, 100}},
                    {4, {410.4, 51.3, 100}, {102.6, 461.7, 100}}};
        case ScenarioId::Urban:
            return {{1, {50, 950, 40}, {560, 130, 40}},
                    {2, {950, 850, 40}, {350, 150, 40}},
                    {3, {750, 100, 40}, {200, 950, 40}},
                    {4, {950, 50, 40}, {450, 950, 40}}};
        default:
            return {};
    }
}

World build_world(ScenarioId id, DilationWindow window) {
    World w;
    w.params = scenario_params(id);
    w.params.dilation_window = window;
    switch (id) {
        case ScenarioId::Field: {
            auto d = std::make_shared<const Dgm>(generate_field().dgm);
            w.physical = d;
            w.planning = d;
            w.cylinders = scenario1_cylinders();
            w.interference = scenario1_interference();
            break;
        }
        case ScenarioId::Urban: {
            auto phys = std::make_shared<const Dgm>(generate_urban().physical);
            w.physical = phys;
            w.planning = std::make_shared<const Dgm>(window == DilationWindow::Disc
                                                         ? dilate_disc(*phys, w.params.dilation)
                                                         : dilate_square(*phys, w.params.dilation));
            w.interference = scenario2_interference();
            break;
        }
        case ScenarioId::Pursuit: {
            auto d = std::make_shared<const Dgm>(Dgm(513, 513, 0.0));
            w.physical = d;
            w.planning = d;
            break;
        }
    }
    return w;
}

}  // namespace mh::uav
