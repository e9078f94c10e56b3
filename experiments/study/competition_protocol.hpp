// The CEC 2022 competition protocol (spec cec2022_competition.md section 1):
// functions F1-F12, D = 10 and 20, the budgets, the 1e-8 threshold, the 16
// recording points, the seed rule, and the 13 submitted entries in the
// organizers' order (spec 4.1). Facts only; no I/O beyond the seed table.
#pragma once

#include <array>
#include <cstdint>
#include <filesystem>
#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace mh::competition {

inline constexpr std::string_view kProtocolName = "cec2022_competition";
inline constexpr int kFunctions = 12;
inline constexpr int kRuns = 30;
inline constexpr int kRows = 17;  // 16 recording points and FEterm
inline constexpr std::array<int, 2> kDims{10, 20};
// One predicate everywhere (spec 1.3, 7.7): an error counts as reached when <= 1e-8.
inline constexpr double kThreshold = 1e-8;
inline constexpr bool reached(double error) noexcept { return error <= kThreshold; }
// The scoring input's final error: values <= 1e-8 (NaN too) become 0.
inline constexpr double thresholded(double error) noexcept { return error > kThreshold ? error : 0.0; }

// 200,000 at D = 10, 1,000,000 at D = 20; throws std::invalid_argument for another D.
long long max_fes(int dim);
// Index 0 for D = 10, 1 for D = 20; throws std::invalid_argument for another D.
int dim_index(int dim);
// F_i* = the suite's bias: 300, 400, 600, 800, 900, 1800, 2000, 2200, 2300, 2400, 2600, 2700.
double optimum(int function);

// The 16 recording points (spec 1.4): base D (the report's rule, the default)
// or base 10 (the organizers' load_data.m at D = 20; at D = 10 both agree).
// Hard-coded; tests check them against floor(pow(base, k/5 - 3) * maxFES).
std::span<const long long> recording_points(int dim, int base = 0);  // base 0: D
// The organizers' conversion of a row index j (1..17) to evaluations:
// ceil(10^((j - 1)/5 - 3) * maxFES) (spec 1.5 step 2), in double as MATLAB.
long long organizers_count(int row, long long max_fes);

// The seed table (input_data/Rand_Seeds.txt of the suite data): 1000 numbers.
// Throws std::runtime_error naming the file and the value on bad input.
std::vector<std::uint64_t> read_rand_seeds(const std::filesystem::path& file);
// 0-based position i = ((D/10) F R + r - R) mod 1000 with R = 30, r = 1..30 (spec 1.2).
int seed_position(int dim, int function, int run);
std::uint64_t competition_seed(std::span<const std::uint64_t> table, int dim, int function, int run);

// The 13 submitted entries, in the organizers' order M1..M13 (spec 4.1).
struct SubmittedEntry {
    std::string_view name;      // as the organizers spell it
    std::string_view paper_id;  // e.g. CEC2080
};
std::span<const SubmittedEntry> submitted_entries();
bool is_submitted_name(std::string_view name);

// Our registry names of CEC 2022 entries -> the submitted entry they reimplement.
// Empty when the name is no such entry.
std::string_view submitted_entry_of(std::string_view registry_name);

}  // namespace mh::competition
