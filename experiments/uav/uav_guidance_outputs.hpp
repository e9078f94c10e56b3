// The outputs a guided UAV study adds to those of uav_report.hpp
// (docs/uav-planner.md, "Guidance"); unguided studies write none of them.
#pragma once

#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "experiments/uav/uav_experiment.hpp"

namespace mh::uav {

// routes.csv: scenario, mission, k, x, y, z, s (arc length from the start).
std::string routes_csv(const std::string& scenario, const StudyRoutes& routes);

// The manifest's "guidance" block: the method, the resolved route parameters
// and per mission the route's length, cells and search effort.
nlohmann::json guidance_manifest(const UavStudy& study, const World& w, const StudyRoutes& routes);

// The tables.md sections "Guidance" (the routes) and "Significance" (Friedman
// over the test UAVs as blocks, on steps and on flown length, with the
// Nemenyi critical difference). `flights`: every flight of the study.
std::string guidance_tables(const UavStudy& study, const World& w, const StudyRoutes& routes,
                            const std::vector<FlightRecord>& flights);

}  // namespace mh::uav
