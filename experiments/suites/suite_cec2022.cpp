// The "cec2022" problem suite: cec2022:F1 .. cec2022:F12 at D = 2, 10, 20
// (F6-F8 not at D = 2). Data from ProblemOptions::data_dir, else
// $MHBENCH_CEC2022_DATA, else the installed default (cec2022::resolve_data_dir).
#include <stdexcept>
#include <string>

#include <fmt/format.h>

#include "cec2022/cec2022.hpp"
#include "experiments/suites/problems.hpp"

namespace {

// "F7" -> 7; 0 for anything else.
int function_number(const std::string& f) {
    if (f.size() < 2 || f.size() > 3 || f[0] != 'F') return 0;
    int v = 0;
    for (std::size_t i = 1; i < f.size(); ++i) {
        if (f[i] < '0' || f[i] > '9') return 0;
        v = v * 10 + (f[i] - '0');
    }
    return (v >= 1 && v <= mh::cec2022::kFunctions && std::to_string(v) == f.substr(1)) ? v : 0;
}

bool defined(const std::string& f, int dim) {
    const int k = function_number(f);
    if (k == 0 || (dim != 2 && dim != 10 && dim != 20)) return false;
    return !(dim == 2 && k >= 6 && k <= 8);
}

mh::SuiteInfo info() {
    mh::SuiteInfo s;
    s.name = "cec2022";
    s.description = "CEC2022 single-objective bound-constrained suite, exact against the official C code";
    for (int k = 1; k <= mh::cec2022::kFunctions; ++k) s.functions.push_back(fmt::format("F{}", k));
    s.dimensions = {2, 10, 20};
    s.defined = defined;
    s.make = [](const std::string& f, int dim, const mh::ProblemOptions& o) -> std::unique_ptr<mh::Problem> {
        const int k = function_number(f);
        if (k == 0)
            throw std::invalid_argument(fmt::format("cec2022: no function '{}' (F1..F12)", f));
        // Dimension checks first, so that an undefined pair never depends on the data.
        if (!defined(f, dim)) return mh::cec2022::make_problem(k, dim, {}, o.bounds);
        return mh::cec2022::make_problem(k, dim, mh::cec2022::resolve_data_dir(o.data_dir), o.bounds);
    };
    return s;
}

}  // namespace

MH_REGISTER_SUITE(cec2022, info())
