// Figures of the CEC 2022 leaderboard through the project's gnuplot code
// (experiments/analysis/figures.hpp): the final scores as bars (submitted entries
// grey, ours coloured), per new entry a 12 x 2 heat map of its function ranks,
// and per (F, D) the mean error at the 16 recording points of our entries
// beside the submitted top three (from the entries' runs/ files).
#pragma once

#include <filesystem>
#include <vector>

#include "experiments/competition/leaderboard.hpp"
#include "experiments/analysis/figures.hpp"

namespace mh::competition {

analysis::FigureFiles totals_figure(const Leaderboard& lb);
analysis::FigureFiles function_rank_figure(const Leaderboard& lb, std::size_t entry);
// `runs_dir`: the submitted entries' per-run files (DIR/runs); entries without
// files there are left out.
std::vector<analysis::FigureFiles> convergence_figures(const Leaderboard& lb, const std::filesystem::path& runs_dir);

analysis::FigureResult write_leaderboard_figures(const Leaderboard& lb, const std::filesystem::path& runs_dir,
                                                 const std::filesystem::path& dir,
                                                 const analysis::FigureOptions& options = {});

}  // namespace mh::competition
