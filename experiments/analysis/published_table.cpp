// Reading a published results table (see published_table.hpp).
#include "experiments/analysis/published_table.hpp"

#include <cmath>
#include <stdexcept>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "experiments/io/json_input.hpp"

namespace mh::analysis {
namespace {

// Decimals of the shortest text that reads back as v ("2529.284" -> 3, "600.0" -> 0).
int printed_decimals(double v) {
    std::string s = fmt::format("{}", v);
    if (s.find_first_of("eE") != std::string::npos) return 0;  // scientific: no fixed decimals to infer
    const std::size_t dot = s.find('.');
    if (dot == std::string::npos) return 0;
    while (!s.empty() && s.back() == '0') s.pop_back();
    return static_cast<int>(s.size() - dot - 1);
}

std::map<std::string, std::vector<double>> per_algorithm(const JsonField& field, std::size_t functions) {
    std::map<std::string, std::vector<double>> out;
    const nlohmann::json& o = field.object();
    if (o.empty()) field.fail("no algorithms");
    for (auto it = o.begin(); it != o.end(); ++it) {
        const JsonField values = field[it.key()];
        std::vector<double> v = values.numbers();
        if (v.size() != functions) values.fail(fmt::format("has {} values but there are {} functions", v.size(), functions));
        out[it.key()] = std::move(v);
    }
    return out;
}

}  // namespace

PublishedTable parse_published_table(const nlohmann::json& j, const std::string& source) {
    const JsonField top(j, source, "");
    top.only_fields({"description", "suite", "dimension", "max_fes", "population", "runs", "functions", "bias", "mean", "std"});
    PublishedTable t;
    t.source = source;
    if (top.has("description")) t.description = top["description"].string();
    t.functions = top["functions"].strings();
    if (t.functions.empty()) top["functions"].fail("no functions");
    if (top.has("bias")) {
        t.bias = top["bias"].numbers();
        if (t.bias->size() != t.functions.size())
            top["bias"].fail(fmt::format("has {} values but there are {} functions", t.bias->size(), t.functions.size()));
    }
    if (top.has("dimension")) t.dimension = top["dimension"].integer();
    t.runs = top["runs"].integer();
    if (t.runs < 2) top["runs"].fail(fmt::format("{} runs: Welch's test needs at least 2", t.runs));
    t.mean = per_algorithm(top["mean"], t.functions.size());
    t.std = per_algorithm(top["std"], t.functions.size());
    for (const auto& [alg, v] : t.mean)
        if (!t.std.count(alg)) top["std"].fail(fmt::format("no values for \"{}\" (which has means)", alg));
    for (const auto& [alg, v] : t.std) {
        if (!t.mean.count(alg)) top["mean"].fail(fmt::format("no values for \"{}\" (which has standard deviations)", alg));
        for (std::size_t i = 0; i < v.size(); ++i)
            if (v[i] < 0) top["std"][alg][i].fail("negative standard deviation");
    }
    int decimals = 0;
    for (const auto& [alg, v] : t.mean)
        for (double x : v) decimals = std::max(decimals, printed_decimals(x));
    t.mean_rounding = decimals > 0 ? 0.5 * std::pow(10.0, -decimals) : 0.0;
    return t;
}

PublishedTable read_published_table(const std::filesystem::path& file) {
    std::error_code ec;
    if (!std::filesystem::exists(file, ec)) throw std::runtime_error(fmt::format("{}: no such file", file.string()));
    return parse_published_table(load_json_file(file), file.string());
}

}  // namespace mh::analysis
