#include "experiments/study/competition_protocol.hpp"

#include <cmath>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include <fmt/format.h>

#include "experiments/study/number_text.hpp"

namespace mh::competition {

namespace {

// Spec 1.4, columns 3-5 (floor of D^(k/5 - 3) maxFES, hard-coded, pitfall 7.4).
constexpr std::array<long long, 16> kPoints10{200,   316,   502,   796,   1261,  2000,   3169,   5023,
                                              7962,  12619, 20000, 31697, 50237, 79621, 126191, 200000};
constexpr std::array<long long, 16> kPoints20{125,   227,   414,    754,    1373,   2500,   4551,   8286,
                                              15085, 27464, 50000, 91028, 165722, 301708, 549280, 1000000};
constexpr std::array<long long, 16> kPoints20Base10{1000,   1584,   2511,   3981,   6309,   10000,  15848,  25118,
                                                    39810,  63095,  100000, 158489, 251188, 398107, 630957, 1000000};

constexpr std::array<SubmittedEntry, 13> kSubmitted{{
    {"Co-PPSO", "CEC0969"},
    {"EA4eigN100_10", "CEC2080"},
    {"IMPML-SHADE", "Report2"},
    {"IUMOEAII", "CEC3764"},
    {"jSObinexpEig", "CEC3591"},
    {"MTT_SHADE", "CEC0971"},
    {"NL-SHADE-LBC", "CEC1230"},
    {"NL-SHADE-RSP-MID", "CEC2251"},
    {"OMCSOMA", "com103"},
    {"S_LSHADE_DP", "GECCO1"},
    {"SPHH_Ensemble", "Report1"},
    {"ZOCMAES", "com104"},
    {"NLSOMACLP", "com102"},
}};

}  // namespace

long long max_fes(int dim) { return dim_index(dim) == 0 ? 200000 : 1000000; }

int dim_index(int dim) {
    if (dim == 10) return 0;
    if (dim == 20) return 1;
    throw std::invalid_argument(fmt::format("the CEC 2022 competition has D = 10 and 20 only (got {})", dim));
}

double optimum(int function) {
    static constexpr std::array<double, 12> f{300, 400, 600, 800, 900, 1800, 2000, 2200, 2300, 2400, 2600, 2700};
    if (function < 1 || function > kFunctions)
        throw std::invalid_argument(fmt::format("the CEC 2022 competition has F1-F12 (got F{})", function));
    return f[static_cast<std::size_t>(function - 1)];
}

std::span<const long long> recording_points(int dim, int base) {
    if (base != 0 && base != 10 && base != dim)
        throw std::invalid_argument(fmt::format("checkpoint base must be 10 or D (got {})", base));
    if (dim_index(dim) == 0) return kPoints10;
    return base == 10 ? std::span<const long long>(kPoints20Base10) : std::span<const long long>(kPoints20);
}

long long organizers_count(int row, long long max_fes) {
    return static_cast<long long>(std::ceil(std::pow(10.0, (row - 1) / 5.0 - 3.0) * static_cast<double>(max_fes)));
}

std::vector<std::uint64_t> read_rand_seeds(const std::filesystem::path& file) {
    std::ifstream in(file, std::ios::binary);
    if (!in) throw std::runtime_error(fmt::format("cannot read the seed table {}", file.string()));
    std::vector<std::uint64_t> seeds;
    std::string token;
    int line = 1;
    std::ostringstream all;
    all << in.rdbuf();
    const std::string text = all.str();
    std::size_t i = 0;
    while (i < text.size()) {
        if (text[i] == '\n') ++line;
        if (std::isspace(static_cast<unsigned char>(text[i]))) {
            ++i;
            continue;
        }
        std::size_t j = i;
        while (j < text.size() && !std::isspace(static_cast<unsigned char>(text[j]))) ++j;
        const std::string_view tok(text.data() + i, j - i);
        const auto v = parse_number(tok);
        if (!v || !(*v >= 1 && *v <= 1e9) || *v != std::floor(*v))
            throw std::runtime_error(
                fmt::format("{}:{}: seed {}: '{}' is not a positive integer", file.string(), line, seeds.size() + 1, tok));
        seeds.push_back(static_cast<std::uint64_t>(*v));
        i = j;
    }
    if (seeds.size() != 1000)
        throw std::runtime_error(fmt::format("{}: {} seeds, the CEC 2022 table has 1000", file.string(), seeds.size()));
    return seeds;
}

int seed_position(int dim, int function, int run) {
    dim_index(dim);
    optimum(function);
    if (run < 1 || run > kRuns) throw std::invalid_argument(fmt::format("run {} outside 1..{}", run, kRuns));
    return ((dim / 10) * function * kRuns + run - kRuns) % 1000;
}

std::uint64_t competition_seed(std::span<const std::uint64_t> table, int dim, int function, int run) {
    if (table.size() != 1000) throw std::invalid_argument("the seed table must hold 1000 seeds");
    return table[static_cast<std::size_t>(seed_position(dim, function, run))];
}

std::span<const SubmittedEntry> submitted_entries() { return kSubmitted; }

bool is_submitted_name(std::string_view name) {
    for (const auto& e : kSubmitted)
        if (e.name == name) return true;
    return false;
}

std::string_view submitted_entry_of(std::string_view registry_name) {
    if (registry_name == "EA4eig") return "EA4eigN100_10";
    if (registry_name == "NL-SHADE-LBC") return "NL-SHADE-LBC";
    if (registry_name == "NL-SHADE-RSP-MID") return "NL-SHADE-RSP-MID";
    if (registry_name == "S-LSHADE-DP") return "S_LSHADE_DP";
    return {};
}

}  // namespace mh::competition
