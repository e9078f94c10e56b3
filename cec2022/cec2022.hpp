// The CEC2022 single-objective bound-constrained suite (F1-F12), faithful to
// the official C code (P-N-Suganthan/2022-SO-BO, CEC2022/C-Code), quirks
// included. See docs/cec2022.md.
#pragma once

#include <array>
#include <filesystem>
#include <memory>
#include <optional>
#include <utility>

#include "optimizers/problem.hpp"

namespace mh::cec2022 {

inline constexpr int kFunctions = 12;
inline constexpr std::array<double, kFunctions> kBias = {300, 400, 600, 800, 900, 1800,
                                                        2000, 2200, 2300, 2400, 2600, 2700};
inline constexpr std::array<int, 3> kDimensions = {2, 10, 20};

// The data directory: `option` if given, else $MHBENCH_CEC2022_DATA, else the
// default the set-up step installs ($XDG_DATA_HOME or ~/.local/share, then
// mhbench/cec2022). Throws std::runtime_error naming every place looked at if
// the chosen directory does not exist.
std::filesystem::path resolve_data_dir(const std::optional<std::filesystem::path>& option = std::nullopt);

// Function `function` (1..12) at dimension `dim` (2, 10 or 20; F6-F8 are not
// defined at 2), with data read from `data_dir`. `bounds` overrides the
// official [-100, 100]^D box (the optimum value stays the bias). Throws
// std::invalid_argument for an undefined function or dimension and
// std::runtime_error, naming the file, for missing or malformed data.
std::unique_ptr<Problem> make_problem(int function, int dim, const std::filesystem::path& data_dir,
                                      std::optional<std::pair<double, double>> bounds = std::nullopt);

}  // namespace mh::cec2022
