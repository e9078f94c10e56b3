#include "experiments/harness/competition_export.hpp"

#include <algorithm>
#include <charconv>
#include <set>
#include <stdexcept>

#include <fmt/format.h>

#include "experiments/io/build_info.hpp"
#include "experiments/study/competition_protocol.hpp"
#include "experiments/competition/entry_statistics.hpp"
#include "experiments/competition/result_files.hpp"
#include "experiments/competition/sidecar.hpp"
#include "experiments/io/output_files.hpp"
#include "experiments/study/study.hpp"

namespace mh::competition {

namespace fs = std::filesystem;

std::string entry_name_of(const std::string& label) {
    if (!valid_entry_name(label))
        throw std::invalid_argument(fmt::format("algorithm '{}': a competition entry name uses only A-Z a-z 0-9 . _ - "
                                                "(spec 2.4); give the algorithm such a label",
                                                label));
    return is_submitted_name(label) ? label + "-mhbench" : label;
}

long long fe_term_of(const RunRecord& r) {
    if (r.protocol) return r.protocol->fe_term;
    // Without the field: the context stops a run at the evaluation that
    // reaches the target, so a final error <= 1e-8 means FEterm = evaluations used.
    return reached(r.error) ? r.fes : 0;
}

ExportSetting setting_of(const Study& study) {
    if (study.protocol != kProtocolName)
        throw std::invalid_argument(fmt::format("study {} is no {} study (its study.json has no \"protocol\": \"{}\")",
                                                study.name, kProtocolName, kProtocolName));
    ExportSetting s;
    s.study = study.name;
    s.checkpoint_base = study.checkpoint_base;
    s.competition_seeds = true;
    for (const auto& a : study.algorithms) {
        s.labels.push_back(a.label);
        s.population[a.label] = population_of(study, a);
    }
    s.dims.clear();
    for (const auto& p : study.problems)
        for (int d : p.dims)
            if (std::find(s.dims.begin(), s.dims.end(), d) == s.dims.end()) s.dims.push_back(d);
    std::sort(s.dims.begin(), s.dims.end());
    return s;
}

namespace {

int function_of(const RunRecord& r) {
    constexpr std::string_view prefix = "cec2022:F";
    int f = 0;
    const std::string_view id = r.problem_id;
    if (!id.starts_with(prefix) ||
        std::from_chars(id.data() + prefix.size(), id.data() + id.size(), f).ptr != id.data() + id.size() || f < 1 ||
        f > kFunctions)
        throw std::runtime_error(fmt::format("run {}: problem {} is not one of the competition's cec2022:F1..F12", r.key(), r.problem_id));
    return f;
}

// The protocol's box is the official [-100, 100]^D (spec 1.1); inside as EvalContext::in_box has it.
bool best_point_in_protocol_box(const std::vector<double>& x) {
    if (x.empty()) return false;
    for (double v : x)
        if (!(v >= -100.0 && v <= 100.0)) return false;
    return true;
}

}  // namespace

bool complete_in(const std::vector<RunRecord>& records, const ExportSetting& setting, const std::string& label) {
    std::set<std::string> keys;
    for (const auto& r : records)
        if (r.algorithm == label && std::find(setting.dims.begin(), setting.dims.end(), r.dim) != setting.dims.end())
            keys.insert(r.key());
    return keys.size() == static_cast<std::size_t>(kFunctions * kRuns) * setting.dims.size();
}

std::vector<fs::path> export_competition(const std::vector<RunRecord>& records, const ExportSetting& setting,
                                         const fs::path& out) {
    std::vector<fs::path> written;
    for (const auto& [path, text] : competition_files(records, setting, out)) {
        analysis::write_file_atomic(path, text);
        written.push_back(path);
    }
    return written;
}

std::vector<std::pair<fs::path, std::string>> competition_files(const std::vector<RunRecord>& records,
                                                                const ExportSetting& setting, const fs::path& out) {
    // cells[label][d][f][run] -> the run's 17 values.
    std::map<std::string, std::vector<std::vector<std::vector<std::optional<std::array<double, 17>>>>>> cells;
    std::map<std::string, const RunRecord*> first;
    // Out-of-box facts per label: [d][f][run] whether the best lies outside, the in-box error.
    struct InBox {
        bool complete = true;
        std::vector<std::vector<std::vector<int>>> outside;
        std::vector<std::vector<std::vector<double>>> error;
    };
    std::map<std::string, InBox> in_box;
    for (const auto& label : setting.labels) {
        cells[label].assign(2, std::vector<std::vector<std::optional<std::array<double, 17>>>>(
                                   kFunctions, std::vector<std::optional<std::array<double, 17>>>(kRuns)));
        auto& ib = in_box[label];
        ib.outside.assign(2, std::vector<std::vector<int>>(kFunctions, std::vector<int>(kRuns, 0)));
        ib.error.assign(2, std::vector<std::vector<double>>(kFunctions, std::vector<double>(kRuns, 0.0)));
    }
    for (const auto& r : records) {
        auto it = cells.find(r.algorithm);
        if (it == cells.end()) continue;
        const int f = function_of(r);
        const int d = dim_index(r.dim);
        if (r.run < 0 || r.run >= kRuns)
            throw std::runtime_error(fmt::format("run {}: run index {} outside the competition's 30 runs", r.key(), r.run + 1));
        const auto points = recording_points(r.dim, setting.checkpoint_base);
        if (r.trace.size() != points.size())
            throw std::runtime_error(fmt::format("run {}: {} trace points, the protocol records 16 (spec 1.4)", r.key(), r.trace.size()));
        std::vector<double> trace;
        for (std::size_t k = 0; k < points.size(); ++k) {
            if (r.trace[k].fes != points[k])
                throw std::runtime_error(fmt::format("run {}: trace point {} at {} evaluations, the protocol's is {}",
                                                     r.key(), k + 1, r.trace[k].fes, points[k]));
            trace.push_back(r.trace[k].best_error);
        }
        const long long mf = max_fes(r.dim), ft = fe_term_of(r);
        if (r.fes > mf || (ft == 0 && reached(r.error)) || (ft > 0 && (ft != r.fes || !reached(r.error))))
            throw std::runtime_error(fmt::format(
                "run {}: {} evaluations, final error {}, FEterm {}: not a run of the protocol (maxFES {}, stop at "
                "error <= 1e-8)",
                r.key(), r.fes, r.error, ft, mf));
        it->second[static_cast<std::size_t>(d)][static_cast<std::size_t>(f - 1)][static_cast<std::size_t>(r.run)] =
            run_column(trace, points, ft, mf);
        first.emplace(r.algorithm, &r);
        auto& ib = in_box[r.algorithm];
        const auto du = static_cast<std::size_t>(d), fu = static_cast<std::size_t>(f - 1), ru = static_cast<std::size_t>(r.run);
        if (r.best_in_box) {
            ib.outside[du][fu][ru] = *r.best_in_box ? 0 : 1;
            ib.error[du][fu][ru] = r.in_box_error;
        } else if (best_point_in_protocol_box(r.best_point)) {
            // A run log older than the in-box tracking: its best point (written with all its
            // digits) lies in the box, so the best in-box value is the best value.
            ib.error[du][fu][ru] = r.error;
        } else {
            ib.complete = false;  // outside (or not recorded): the best in-box value is unknown
        }
    }
    // Format everything first: nothing is written unless every cell is complete.
    std::vector<std::pair<fs::path, std::string>> files;
    for (const auto& label : setting.labels) {
        const auto entry = entry_name_of(label);
        const auto& ib = in_box.at(label);
        std::vector<CellStatistics> statistics;
        std::vector<std::vector<int>> outside_count(2, std::vector<int>(kFunctions, 0));
        for (int dim : setting.dims) {
            const int d = dim_index(dim);
            for (int f = 1; f <= kFunctions; ++f) {
                const auto& runs = cells[label][static_cast<std::size_t>(d)][static_cast<std::size_t>(f - 1)];
                ResultMatrix m;
                std::vector<int> missing;
                for (int r = 0; r < kRuns; ++r) {
                    if (!runs[static_cast<std::size_t>(r)]) {
                        missing.push_back(r + 1);
                        continue;
                    }
                    for (int row = 0; row < kRows; ++row) m.at(row, r) = (*runs[static_cast<std::size_t>(r)])[static_cast<std::size_t>(row)];
                }
                if (!missing.empty())
                    throw std::runtime_error(fmt::format(
                        "algorithm '{}', F{}, D = {}: {} of 30 runs in the run log (missing run {}{}); the competition "
                        "needs all 30",
                        label, f, dim, kRuns - static_cast<int>(missing.size()), missing.front(),
                        missing.size() > 1 ? fmt::format(" and {} more", missing.size() - 1) : ""));
                const auto name = result_file_name(entry, f, dim);
                files.emplace_back(out / name, format_result_file(m, max_fes(dim), name, setting.digits));
                const auto du = static_cast<std::size_t>(d), fu = static_cast<std::size_t>(f - 1);
                std::optional<int> outside;
                if (ib.complete) {
                    for (int v : ib.outside[du][fu]) outside_count[du][fu] += v;
                    outside = outside_count[du][fu];
                }
                // Statistics from the full-precision values (before printing).
                statistics.push_back(cell_statistics(f, dim, convert(m, Conversion::standard, max_fes(dim)), outside,
                                                     ib.complete ? ib.error[du][fu] : std::vector<double>{}));
            }
        }
        const RunRecord* r = first.at(label);
        Sidecar s;
        s.entry = entry;
        s.label = label;
        s.registry_name = r->optimizer;
        s.params = r->params;
        const auto pop = setting.population.find(label);
        s.population = pop == setting.population.end() ? 0 : pop->second;
        s.protocol = std::string(kProtocolName);
        for (int dim : kDims) s.max_fes[dim] = max_fes(dim);
        s.threshold = kThreshold;
        s.stop_at_threshold = s.feterm_recorded = true;
        s.checkpoint_base = setting.checkpoint_base;
        s.competition_seeds = setting.competition_seeds;
        s.runs_per_cell = kRuns;
        s.number_format = number_format_of(setting.digits);
        s.study = setting.study;
        s.mhbench_version = build_info().version;
        s.git_commit = build_info().git_commit;
        if (ib.complete) {
            s.best_outside_box = outside_count;
            s.in_box_error = ib.error;
        }
        files.emplace_back(out / (entry + std::string(kSidecarSuffix)), sidecar_to_json(s).dump(1) + "\n");
        const auto source = fmt::format("study {}, algorithm {} ({})", setting.study, label, r->optimizer);
        files.emplace_back(out / (entry + ".statistics.md"), statistics_markdown(entry, source, statistics));
        files.emplace_back(out / (entry + ".statistics.csv"), statistics_csv(statistics));
    }
    return files;
}

}  // namespace mh::competition
