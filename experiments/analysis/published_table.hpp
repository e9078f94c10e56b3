// A published results table as JSON, e.g. ../shared/paper/cec2022_10d_table2_table3.json:
//   {"functions": ["F1", ...], "mean": {"ALG": [..per function..], ...},
//    "std": {"ALG": [...], ...}, "runs": 30,
//    optional "bias": [...per function...] (the values are then objective values,
//    error = value - bias), optional "dimension": 10, optional "description"}.
// Errors name the file and the field.
#pragma once

#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json_fwd.hpp>

namespace mh::analysis {

struct PublishedTable {
    std::string source;
    std::string description;
    std::vector<std::string> functions;
    std::optional<std::vector<double>> bias;       // per function
    std::optional<int> dimension;
    int runs = 0;
    std::map<std::string, std::vector<double>> mean, std;  // algorithm -> per function
    // Half of the last printed digit of the means (e.g. 0.0005 for values printed
    // with 3 decimals), inferred from the most decimals among the mean values.
    double mean_rounding = 0;
};

PublishedTable read_published_table(const std::filesystem::path& file);
PublishedTable parse_published_table(const nlohmann::json& j, const std::string& source);

}  // namespace mh::analysis
