// Pieces shared by the writers of a scenario study's outputs
// (uav_report.cpp, uav_comparison.cpp); not part of the public interface.
#pragma once

#include <map>
#include <string>
#include <vector>

#include "experiments/uav/uav_experiment.hpp"

namespace mh::uav {

// One (algorithm, mission) of a scenario study: its UAVs, metrics, outcome
// counts by status and the straight-line bound per UAV.
struct MissionRow {
    int uavs = 0;
    PathMetrics pm;
    std::map<std::string, int> counts;
    LowerBound bound;
};

// The "Comparison with the paper" section of tables.md: rows[a][m - 1] per
// algorithm a (study order) and mission m; our_pn / our_l the algorithms'
// Pn_a and L_a. Needs the paper's tables (study.paper_tables); says so when
// they are not found.
std::string paper_comparison_md(const UavStudy& study, const World& w, const std::vector<FlightRecord>& flights,
                                const std::vector<std::vector<MissionRow>>& rows, const std::vector<double>& our_pn,
                                const std::vector<double>& our_l);

}  // namespace mh::uav
