// `mhbench eval` (any suite) and `mhbench check cec2022`.
#include <cmath>
#include <charconv>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "experiments/io/json_input.hpp"
#include "experiments/io/point_io.hpp"
#include "experiments/suites/problems.hpp"
#include "optimizers/printable.hpp"
#include "tools/command.hpp"

namespace mh::cli {
namespace {

struct EvalArgs {
    std::string problem;
    int dim = 0;
    std::string data_dir;
    std::string input = "-";
};

// Streaming: points are read, evaluated and printed in batches of at most
// 1024 (fewer when no more input is waiting), so an endless input prints as
// it goes in bounded memory.
void run_eval(const EvalArgs& a) {
    ProblemOptions opt;
    if (!a.data_dir.empty()) opt.data_dir = a.data_dir;
    const auto problem = make_problem(a.problem, a.dim, opt);
    std::ifstream file;
    if (a.input != "-") {
        std::error_code ec;
        if (std::filesystem::is_directory(a.input, ec))
            throw std::runtime_error(fmt::format("{}: is a directory, not a points file", a.input));
        file.open(a.input, std::ios::binary);
        if (!file) throw std::runtime_error(fmt::format("{}: cannot open the points file", a.input));
    } else {
        std::ios::sync_with_stdio(false);  // a buffered std::cin, whose in_avail() says what is waiting
    }
    PointReader reader(a.input == "-" ? std::cin : file, a.input == "-" ? "<stdin>" : a.input, a.dim);
    std::vector<double> xs, f;
    std::string out;
    for (;;) {
        xs.clear();
        const std::size_t n = reader.read(xs, 1024);
        if (n == 0) break;
        f.resize(n);
        problem->evaluate_batch(xs, f);
        out.clear();
        for (double v : f) out += fmt::format("{:.17g}\n", v);
        if (std::fwrite(out.data(), 1, out.size(), stdout) != out.size() || std::fflush(stdout) != 0)
            return;  // the reader went away (e.g. `| head`): stop quietly
    }
}

struct CheckArgs {
    std::string suite;
    std::string reference;
    std::string data_dir;
    double tolerance = 1e-10;
};

void run_check(const CheckArgs& a) {
    if (a.suite != "cec2022")
        throw std::invalid_argument(fmt::format("check: no reference check for suite '{}' (only cec2022)", a.suite));
    std::filesystem::path ref = a.reference;
    if (ref.empty()) {
        const char* shared = std::getenv("MHBENCH_SHARED");
        if (!shared || !*shared)
            throw std::invalid_argument(
                "check cec2022: no reference file: give --reference FILE or set MHBENCH_SHARED (the file is "
                "$MHBENCH_SHARED/cec2022/reference_values.json)");
        ref = std::filesystem::path(shared) / "cec2022" / "reference_values.json";
    }
    const nlohmann::json j = analysis::load_json_file(ref);
    if (!j.is_object() || !j.contains("cases") || !j["cases"].is_array())
        throw std::runtime_error(fmt::format("{}: expected an object with an array \"cases\"", ref.string()));
    ProblemOptions opt;
    if (!a.data_dir.empty()) opt.data_dir = a.data_dir;
    std::map<std::pair<int, int>, std::unique_ptr<Problem>> problems;
    std::size_t ok = 0, total = 0;
    double worst = 0;
    std::string worst_at = "-";
    const auto& cases = j["cases"];
    for (std::size_t i = 0; i < cases.size(); ++i) {
        const auto& c = cases[i];
        auto bad = [&](const std::string& what) {
            return std::runtime_error(fmt::format("{}: case {}: {}", ref.string(), i + 1, what));
        };
        if (!c.is_object()) throw bad("not an object");
        for (const char* key : {"function", "dimension", "x", "f"})
            if (!c.contains(key)) throw bad(fmt::format("missing \"{}\"", key));
        if (!c["function"].is_number_integer() || !c["dimension"].is_number_integer())
            throw bad("\"function\" and \"dimension\" must be integers");
        if (!c["f"].is_number()) throw bad("\"f\" must be a number");
        if (!c["x"].is_array()) throw bad("\"x\" must be an array of numbers");
        const int fn = c["function"].get<int>();
        const int dim = c["dimension"].get<int>();
        std::vector<double> x;
        for (const auto& v : c["x"]) {
            if (!v.is_number()) throw bad("\"x\" must be an array of numbers");
            x.push_back(v.get<double>());
        }
        if (static_cast<int>(x.size()) != dim)
            throw bad(fmt::format("\"x\" has {} coordinates, \"dimension\" is {}", x.size(), dim));
        auto& p = problems[{fn, dim}];
        if (!p) {
            try {
                p = make_problem(fmt::format("cec2022:F{}", fn), dim, opt);
            } catch (const std::invalid_argument& e) {
                throw bad(e.what());
            }
        }
        const double want = c["f"].get<double>();
        const double got = p->evaluate(x);
        const double rel = std::fabs(got - want) / std::fabs(want);
        ++total;
        if (rel <= a.tolerance) ++ok;
        if (!(rel <= worst)) {  // also catches NaN
            worst = rel;
            worst_at = fmt::format("case {} (F{}, D = {}{}): {:.17g}, reference {:.17g}", i + 1, fn, dim,
                                   c.contains("kind") && c["kind"].is_string()
                                       ? ", " + printable(c["kind"].get<std::string>())
                                       : std::string(),
                                   got, want);
        }
    }
    fmt::print("{}: {}/{} points within relative error {:g}\n", ref.string(), ok, total, a.tolerance);
    fmt::print("worst relative error: {:.3g} at {}\n", worst, worst_at);
    if (ok != total || total == 0) exit_with(1);
}

void setup(CLI::App& app) {
    auto eval_args = std::make_shared<EvalArgs>();
    auto* eval = app.add_subcommand("eval", "Evaluate points (one a line, from FILE or stdin) on a problem");
    eval->add_option("--problem", eval_args->problem, "SUITE:FUNCTION, e.g. cec2022:F6")->required();
    eval->add_option("--dim", eval_args->dim, "Dimension")->required()->check(in_range(1, kMaxEvalDim));
    eval->add_option("--data-dir", eval_args->data_dir, "Suite data directory (CEC2022: the official input_data)");
    eval->add_option("input", eval_args->input, "Points file, '-' for standard input (default)");
    eval->callback([eval_args] { run_eval(*eval_args); });

    auto check_args = std::make_shared<CheckArgs>();
    auto* check = app.add_subcommand("check", "Compare a suite against reference values");
    check->add_option("suite", check_args->suite, "Suite (cec2022)")->required();
    check->add_option("--reference", check_args->reference,
                      "Reference file (reference_values.json format); default $MHBENCH_SHARED/cec2022/reference_values.json");
    check->add_option("--data-dir", check_args->data_dir, "CEC2022 data directory");
    check->add_option("--tolerance", check_args->tolerance, "Largest accepted relative error (default 1e-10)")
        ->check(in_range(0, 1));
    check->callback([check_args] { run_check(*check_args); });
}

}  // namespace
}  // namespace mh::cli

MH_REGISTER_COMMAND(cec2022, 30, mh::cli::setup)
