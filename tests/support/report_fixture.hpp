// Small report.json documents (docs/report-format.md, version 1) built in the
// test itself, for the analysis tests (tables, statistics.json, figures,
// published comparisons, error paths). Header-only.
#pragma once

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <optional>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "tests/support/test_problems.hpp"

namespace mh::test {

struct FixtureResult {
    std::string algorithm, problem;
    int dim = 10;
    std::vector<double> errors;
    double optimum = 0;
    std::vector<double> convergence_fes, convergence_mean;
};

// The summary is written from the errors with the formulas of the format
// (mean, sample std, median, min, max; ci95 left at the mean: not used here).
inline nlohmann::json make_report_json(const std::vector<std::string>& algorithms, const std::vector<std::string>& problems,
                                       const std::vector<FixtureResult>& results,
                                       const std::optional<std::string>& reference = std::nullopt, int runs = 0) {
    nlohmann::json study{{"name", "fixture"}, {"runs", runs}, {"max_fes", 1000}, {"population", 10}, {"seed", 1},
                         {"checkpoints", nlohmann::json::array()}};
    for (const auto& a : algorithms) study["algorithms"].push_back({{"label", a}, {"name", a}, {"params", nlohmann::json::object()}});
    for (const auto& p : problems) study["problems"].push_back({{"label", p}, {"id", "test:" + p}, {"dims", {10}}, {"bounds", nullptr}});
    study["reference"] = reference ? nlohmann::json(*reference) : nlohmann::json(nullptr);
    nlohmann::json res = nlohmann::json::array();
    for (const auto& r : results) {
        nlohmann::json rr{{"algorithm", r.algorithm}, {"optimizer", r.algorithm}, {"params", nlohmann::json::object()},
                          {"problem", r.problem}, {"problem_id", "test:" + r.problem}, {"dim", r.dim},
                          {"bounds", nullptr}, {"optimum", r.optimum}};
        double sum = 0;
        for (std::size_t k = 0; k < r.errors.size(); ++k) {
            rr["runs"].push_back({{"run", k}, {"seed", "0x0000000000000001"}, {"best_value", r.optimum + r.errors[k]},
                                  {"error", r.errors[k]}, {"fes", 1000}, {"wall_seconds", 0.0}, {"best_point", {0.0}}});
            sum += r.errors[k];
        }
        const double n = static_cast<double>(r.errors.size());
        const double mean = sum / n;
        double ss = 0;
        for (double e : r.errors) ss += (e - mean) * (e - mean);
        std::vector<double> sorted = r.errors;
        std::sort(sorted.begin(), sorted.end());
        const std::size_t m = sorted.size();
        const double median = m % 2 ? sorted[m / 2] : 0.5 * (sorted[m / 2 - 1] + sorted[m / 2]);
        rr["summary"] = {{"n", m}, {"mean", mean}, {"std", m > 1 ? std::sqrt(ss / (n - 1)) : 0.0}, {"median", median},
                         {"min", sorted.front()}, {"max", sorted.back()}, {"ci95", {mean, mean}}};
        rr["convergence"] = {{"fes", r.convergence_fes}, {"mean", r.convergence_mean}, {"median", nlohmann::json::array()},
                             {"min", nlohmann::json::array()}, {"max", nlohmann::json::array()}};
        res.push_back(std::move(rr));
    }
    return {{"format", "mhbench-report"}, {"version", 1}, {"study", study},
            {"environment", {{"mhbench_version", "0.1.0"}, {"threads", 1}}}, {"results", res}};
}

// A fresh, empty directory for one test under the build tree.
inline std::filesystem::path fresh_test_dir(const std::string& name) {
    const std::filesystem::path root = std::filesystem::path(binary_dir()) / "test-output";
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    const std::filesystem::path dir = root / (std::string(info ? info->test_suite_name() : "test") + "." + name);
    std::filesystem::remove_all(dir);
    std::filesystem::create_directories(dir);
    return dir;
}

inline void write_text(const std::filesystem::path& file, const std::string& text) {
    std::filesystem::create_directories(file.parent_path());
    std::ofstream(file, std::ios::binary) << text;
}

inline std::string read_text(const std::filesystem::path& file) {
    std::ifstream in(file, std::ios::binary);
    return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

}  // namespace mh::test
