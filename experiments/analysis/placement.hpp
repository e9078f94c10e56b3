// Our algorithms placed among the rows of a published table, as a paper
// shows a new method: per function the means of every published algorithm
// and of ours in one table, each row's rank per function (1 = lowest mean,
// ties share the average rank), its mean rank, and the Friedman test over
// the combined table. The published rows are other people's runs, taken as
// printed; the caption says so. Written by `mhbench compare-published` (and
// a study's "published" comparisons) as NAME_placement.{md,csv,tex} for our
// algorithms that have no row of their own in the table.
#pragma once

#include <string>
#include <vector>

#include "experiments/analysis/published_table.hpp"
#include "experiments/analysis/report_reader.hpp"
#include "experiments/analysis/statistics.hpp"

namespace mh::analysis {

struct Placement {
    std::string report_source, table_source, table_description;
    std::string values;  // "objective" (the table has a bias) or "error"
    int dim = 0;
    int published_runs = 0, our_runs = 0;
    std::string study_settings;      // population, budget, runs, seed of our rows
    std::vector<std::string> functions;
    std::vector<std::string> rows;   // published algorithms (table order), then ours
    std::vector<bool> ours;          // per row
    std::vector<std::vector<double>> mean;  // [row][function]
    std::vector<std::vector<double>> rank;  // [row][function]
    std::vector<double> mean_rank;          // per row
    stats::FriedmanResult friedman;
};

// `ours`: labels of our algorithms to place (each needs a result on every
// function of the table at its dimension). Throws std::invalid_argument
// naming a missing label or cell.
Placement place_among_published(const Report& report, const PublishedTable& table, int dim,
                                const std::vector<std::string>& ours, const std::string& study_settings);

std::string placement_markdown(const Placement& p);
std::string placement_csv(const Placement& p);
std::string placement_latex(const Placement& p, const std::string& label);

}  // namespace mh::analysis
