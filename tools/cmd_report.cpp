// `mhbench report DIR` (tables, statistics, figures; on a UAV study its report.html) and
// `mhbench compare-published DIR --table FILE` (our results against a published table).
#include <cstdio>
#include <filesystem>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>

#include <fmt/format.h>

#include "experiments/analysis/published.hpp"
#include "experiments/analysis/report_outputs.hpp"
#include "experiments/io/output_files.hpp"
#include "experiments/uav/uav_html_report.hpp"
#include "tools/command.hpp"

namespace mh::cli {
namespace {

struct ReportArgs {
    std::string dir;
    std::string baseline;
    std::string formats = "md,csv,tex";
    bool no_figures = false;
    bool no_comparisons = false;
    bool transpose = false;
    bool html = false;  // accepted for clarity: report.html is written unless --no-html
    bool no_html = false;
    double alpha = 0.05;
    std::string digits = "auto";
    std::string convergence = "median";
};

struct CompareArgs {
    std::string dir, table, map;
    double alpha = 0.01;
};

void setup(CLI::App& app) {
    auto ra = std::make_shared<ReportArgs>();
    CLI::App* report = app.add_subcommand("report", "Tables, statistics, figures and published comparisons of a finished study (reads DIR/report.json)");
    report->add_option("dir", ra->dir, "The study directory (holding report.json)")->required();
    report->add_option("--baseline", ra->baseline, "Algorithm label the others are tested against (default: the study's reference)");
    report->add_option("--format", ra->formats, "Table formats, comma-separated: md, csv, tex")->capture_default_str();
    report->add_flag("--no-figures", ra->no_figures, "Write no figures");
    report->add_flag("--no-comparisons", ra->no_comparisons, "Skip the study's published comparisons");
    report->add_flag("--transpose", ra->transpose, "Problems as rows (default: algorithms as rows, as in the paper)");
    report->add_option("--alpha", ra->alpha, "Significance level of the Wilcoxon tests")->capture_default_str()->check(in_range(0, 1));
    report->add_flag("--html", ra->html, "Write DIR/report.html, one self-contained page (the default; see --no-html)");
    report->add_flag("--no-html", ra->no_html, "Write no report.html");
    report->add_option("--digits", ra->digits,
                       "Significant digits in the tables: N (1-17), or auto: per problem as many (4-10) as it takes to "
                       "tell its values apart")->capture_default_str();
    report->add_option("--convergence", ra->convergence,
                       "The line of the convergence figures: median (with the inter-quartile band) or mean (no band)")
        ->capture_default_str()
        ->check(CLI::IsMember({"median", "mean"}));
    report->callback([ra] {
        analysis::ReportOptions o;
        if (ra->digits != "auto") {
            int n = 0;
            try {
                std::size_t used = 0;
                n = std::stoi(ra->digits, &used);
                if (used != ra->digits.size()) n = 0;
            } catch (const std::exception&) {
                n = 0;
            }
            if (n < 1 || n > 17)
                throw std::invalid_argument(fmt::format("--digits {}: expected auto or a whole number from 1 to 17", ra->digits));
            o.digits = n;
        }
        if (!ra->baseline.empty()) o.baseline = ra->baseline;
        o.formats = analysis::parse_formats(ra->formats);
        o.figures = !ra->no_figures;
        o.comparisons = !ra->no_comparisons;
        o.transposed = ra->transpose;
        o.html = !ra->no_html;
        o.alpha = ra->alpha;
        o.figure_options.convergence =
            ra->convergence == "mean" ? analysis::ConvergenceCentre::mean : analysis::ConvergenceCentre::median;
        if (uav::is_uav_output_dir(ra->dir)) {  // a UAV study: its page (tables and maps are its run's outputs)
            if (ra->no_html) throw std::invalid_argument(fmt::format("{} holds a UAV study: `mhbench report` writes only its "
                                                                     "report.html there (drop --no-html)", ra->dir));
            const analysis::DirectoryLock lock(ra->dir);  // no `uav run` may be writing there meanwhile
            analysis::remove_stale_temporaries(ra->dir);
            fmt::print(stderr, "mhbench: wrote {}\n", uav::write_uav_html_report(ra->dir).string());
            return;
        }
        const analysis::ReportOutputs out = analysis::write_report_outputs(ra->dir, o);
        fmt::print("{}", out.markdown);
        std::fflush(stdout);
        if (!out.figure_message.empty()) fmt::print(stderr, "mhbench: figures: {}\n", out.figure_message);
        for (const auto& n : out.notes) fmt::print(stderr, "mhbench: {}\n", n);
        fmt::print(stderr, "mhbench: wrote {} files under {}\n", out.files.size(), ra->dir);
    });

    auto ca = std::make_shared<CompareArgs>();
    CLI::App* compare = app.add_subcommand("compare-published", "Compare a study's means and standard deviations with a published table (Welch's t-test)");
    compare->add_option("dir", ca->dir, "The study directory (holding report.json)")->required();
    compare->add_option("--table", ca->table, "Published table (JSON: functions, mean, std, runs; optional bias, dimension)")->required();
    compare->add_option("--alpha", ca->alpha, "Significance level: p < alpha is 'inconsistent'")->capture_default_str()->check(in_range(0, 1));
    compare->add_option("--map", ca->map, "Label mapping ours=theirs,... (default: exact label match)");
    compare->callback([ca] {
        std::optional<analysis::DirectoryLock> lock;  // it writes into the study directory
        if (std::filesystem::is_directory(ca->dir)) lock.emplace(ca->dir);
        const analysis::ComparisonOutputs out = analysis::write_comparison(ca->dir, ca->table, ca->map, ca->alpha);
        fmt::print("{}", out.markdown);
        fmt::print(stderr, "mhbench: wrote {} and {}\n", out.markdown_file.string(), out.json_file.string());
    });
}

}  // namespace
}  // namespace mh::cli

MH_REGISTER_COMMAND(report, 40, mh::cli::setup)
