// What the leaderboard writes (spec 5.3): leaderboard.md / .csv / .tex /
// .json and the two full score matrices matrix_10.csv / matrix_20.csv.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "experiments/competition/leaderboard.hpp"

namespace mh::competition {

nlohmann::json leaderboard_json(const Leaderboard& lb);
std::string leaderboard_markdown(const Leaderboard& lb);
std::string leaderboard_csv(const Leaderboard& lb);
std::string leaderboard_tex(const Leaderboard& lb);
std::string matrix_csv(const Leaderboard& lb, int dim);

// The entries in the order of the main table: final score descending, then
// the organizers' order / the order given.
std::vector<std::size_t> table_order(const Leaderboard& lb);

// Writes every file above into `dir` (atomically, each); returns their paths.
std::vector<std::filesystem::path> write_leaderboard(const Leaderboard& lb, const std::filesystem::path& dir);

}  // namespace mh::competition
