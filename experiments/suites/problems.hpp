// Problem suites behind one name space: "cec2022:F6", "uav:s1-step40", ...
// A suite registers itself in experiments/suite_<name>.cpp with
// MH_REGISTER_SUITE; the harness and the command line create problems only
// through make_problem().
#pragma once

#include <deque>
#include <filesystem>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "optimizers/problem.hpp"

namespace mh {

struct ProblemOptions {
    std::optional<std::filesystem::path> data_dir;          // suite data (e.g. CEC2022 files)
    std::optional<std::pair<double, double>> bounds;        // override the box, same for every coordinate
};

struct SuiteInfo {
    std::string name;                     // "cec2022"
    std::string description;              // one line
    std::vector<std::string> functions;   // "F1", ..., in order
    std::vector<int> dimensions;          // the dimensions offered (empty: fixed by the function)
    // Throws std::invalid_argument for an unknown function or dimension.
    std::function<std::unique_ptr<Problem>(const std::string& function, int dim, const ProblemOptions&)> make;
    // Whether `function` exists at `dim` (for listings and validation).
    std::function<bool(const std::string& function, int dim)> defined;
};

class SuiteRegistry {
public:
    static SuiteRegistry& instance();
    bool add(SuiteInfo info);
    const SuiteInfo& get(std::string_view name) const;  // throws, listing the suites
    std::vector<const SuiteInfo*> all() const;

private:
    std::deque<SuiteInfo> suites_;
};

// "suite:function" -> the problem. Throws std::invalid_argument naming what is wrong.
std::unique_ptr<Problem> make_problem(std::string_view id, int dim, const ProblemOptions& options = {});
// Splits "suite:function"; throws std::invalid_argument if there is no colon.
std::pair<std::string, std::string> split_problem_id(std::string_view id);

}  // namespace mh

#define MH_REGISTER_SUITE(tag, ...)                                                                 \
    namespace {                                                                                     \
    [[maybe_unused]] const bool mh_suite_registered_##tag = ::mh::SuiteRegistry::instance().add(__VA_ARGS__); \
    }
