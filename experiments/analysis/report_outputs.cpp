// `mhbench report DIR` outputs (see report_outputs.hpp).
#include "experiments/analysis/report_outputs.hpp"

#include "experiments/analysis/html_report.hpp"

#include <algorithm>
#include <optional>
#include <stdexcept>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "experiments/io/output_files.hpp"
#include "experiments/analysis/published.hpp"
#include "experiments/analysis/report_reader.hpp"
#include "experiments/analysis/study_statistics.hpp"
#include "experiments/analysis/tables.hpp"

namespace mh::analysis {

std::vector<std::string> parse_formats(const std::string& list) {
    std::vector<std::string> out;
    std::size_t start = 0;
    while (start <= list.size()) {
        const std::size_t comma = std::min(list.find(',', start), list.size());
        const std::string f = list.substr(start, comma - start);
        if (f != "md" && f != "csv" && f != "tex")
            throw std::invalid_argument(fmt::format("--format: unknown format \"{}\" (choose from md, csv, tex)", f));
        if (std::find(out.begin(), out.end(), f) == out.end()) out.push_back(f);
        start = comma + 1;
    }
    return out;
}

ReportOutputs write_report_outputs(const std::filesystem::path& dir, const ReportOptions& options) {
    const std::filesystem::path root = std::filesystem::is_directory(dir) ? dir : dir.parent_path();
    // No `mhbench run` or other report may be writing there meanwhile; then
    // what killed processes left behind is stale.
    std::optional<DirectoryLock> lock;
    if (std::filesystem::is_directory(root)) {
        lock.emplace(root);
        remove_stale_temporaries(root);
    }
    const Report report = read_report(dir);
    const StudyStatistics st = compute_statistics(report, choose_baseline(report, options.baseline), options.alpha);
    ReportOutputs out;
    const auto has = [&](const char* f) {
        return std::find(options.formats.begin(), options.formats.end(), f) != options.formats.end();
    };
    const auto put = [&](const std::filesystem::path& file, const std::string& text) {
        write_file_atomic(file, text);
        out.files.push_back(file);
    };

    for (int dim : report.dims()) {
        for (const TableStatistic which : {TableStatistic::mean, TableStatistic::std}) {
            const TableModel t = build_table(report, st, dim, which, options.digits);
            const std::string stem = fmt::format("{}_D{}", which == TableStatistic::mean ? "mean" : "std", dim);
            const std::string md = to_markdown(t, options.transposed);
            out.markdown += md + "\n";
            if (has("md")) put(root / "tables" / (stem + ".md"), md);
            if (has("tex")) put(root / "tables" / (stem + ".tex"), to_latex(t, options.transposed));
        }
        if (has("csv")) {
            put(root / "tables" / fmt::format("results_D{}.csv", dim), results_csv(report, st, dim));
            put(root / "tables" / fmt::format("ranks_D{}.csv", dim), ranks_csv(st, report, dim));
        }
    }
    if (has("csv")) put(root / "tables" / "runs.csv", runs_csv(report));
    put(root / "statistics.json", to_json(st, report).dump(1) + "\n");

    if (options.figures) {
        const FigureResult f = write_figures(report, root / "figures", options.figure_options);
        out.files.insert(out.files.end(), f.data.begin(), f.data.end());
        out.files.insert(out.files.end(), f.scripts.begin(), f.scripts.end());
        out.files.insert(out.files.end(), f.images.begin(), f.images.end());
        out.figure_message = f.message;
    }
    if (options.comparisons)
        for (const auto& q : report.study.published) {
            const auto table = locate_published_table(q.table);
            if (!table) {
                out.notes.push_back(fmt::format("comparison '{}' skipped: published table {} not found (give the path "
                                                "from the working directory, or set MHBENCH_SHARED)", q.name, q.table));
                continue;
            }
            const ComparisonOutputs c = write_comparison(dir, *table, q.map, q.alpha, q.name);
            out.files.push_back(c.markdown_file);
            out.files.push_back(c.json_file);
            out.files.insert(out.files.end(), c.placement_files.begin(), c.placement_files.end());
            ++out.comparisons;
        }
    if (options.html) out.files.push_back(write_html_report(dir, report, st, options.digits));
    return out;
}

}  // namespace mh::analysis
