// Runs and studies from Python: minimize (one run, seeded as the harness
// seeds it), run_study (exactly `mhbench run`), the run log as rows
// (read_report) and the IOHprofiler export.
#include <map>
#include <optional>
#include <utility>
#include <vector>

#include <fmt/format.h>
#include <pybind11/stl.h>
#include <pybind11/stl/filesystem.h>

#include "experiments/harness/ioh_export.hpp"
#include "experiments/analysis/report_outputs.hpp"
#include "experiments/harness/report_writer.hpp"
#include "experiments/harness/runner.hpp"
#include "experiments/study/seeding.hpp"
#include "experiments/study/study.hpp"
#include "experiments/uav/uav_experiment.hpp"
#include "optimizers/optimizer.hpp"
#include "python/src/common.hpp"

namespace mh::python {
namespace {

namespace fs = std::filesystem;

const AlgorithmInfo& algorithm_info(const std::string& name) {
    if (const auto* a = Registry::instance().find(name)) return *a;
    try {
        Registry::instance().get(name);
    } catch (const std::invalid_argument& e) {
        throw py::key_error(e.what());
    }
    throw py::key_error(name);
}

py::array_t<long long> fes_of(const std::vector<TracePoint>& v) {
    py::array_t<long long> a(static_cast<py::ssize_t>(v.size()));
    for (std::size_t i = 0; i < v.size(); ++i) a.mutable_data()[i] = v[i].fes;
    return a;
}
py::array_t<double> errors_of(const std::vector<TracePoint>& v) {
    py::array_t<double> a(static_cast<py::ssize_t>(v.size()));
    for (std::size_t i = 0; i < v.size(); ++i) a.mutable_data()[i] = v[i].best_error;
    return a;
}

py::dict record_dict(const RunRecord& r) {
    return py::dict(py::arg("algorithm") = r.algorithm, py::arg("optimizer") = r.optimizer,
                    py::arg("params") = r.params, py::arg("problem") = r.problem,
                    py::arg("problem_id") = r.problem_id, py::arg("dim") = r.dim, py::arg("run") = r.run,
                    py::arg("seed") = r.seed, py::arg("optimum") = r.optimum, py::arg("best") = r.best_value,
                    py::arg("error") = r.error, py::arg("evaluations") = r.fes,
                    py::arg("wall_seconds") = r.wall_seconds,
                    py::arg("x") = to_numpy(r.best_point), py::arg("trace_fes") = fes_of(r.trace),
                    py::arg("trace_error") = errors_of(r.trace),
                    py::arg("improvement_fes") = fes_of(r.improvements),
                    py::arg("improvement_error") = errors_of(r.improvements));
}

// One run, exactly as the harness runs task (algorithm label, problem label,
// dim, run) of a study with this seed, budget and population.
py::dict minimize(const std::string& algorithm, const ProblemHandle& problem, long long max_fes, int population,
                  std::uint64_t seed, int run, const std::string& label,
                  const std::map<std::string, std::string>& params, std::vector<long long> checkpoints,
                  bool record_improvements) {
    const auto& info = algorithm_info(algorithm);
    const Params validated(info.name, info.params, params);  // ValueError naming the parameter
    if (max_fes < 1) throw std::invalid_argument(fmt::format("minimize: max_fes is {}, must be >= 1", max_fes));
    if (population < info.min_population)
        throw std::invalid_argument(fmt::format("minimize: population {} is below {}'s minimum {}", population,
                                                info.name, info.min_population));
    if (run < 0) throw std::invalid_argument("minimize: run must be >= 0");
    Study s;
    s.name = "minimize";
    s.algorithms.push_back({.label = label, .name = info.name, .params = params});
    s.problems.push_back({.label = problem.label, .id = problem.id, .dims = {problem.problem->dim()}});
    s.runs = run + 1;
    s.max_fes = max_fes;
    s.population = population;
    s.seed = seed;
    s.checkpoints = checkpoints.empty() ? default_checkpoints(max_fes) : std::move(checkpoints);
    s.record_improvements = record_improvements;
    const int dim = problem.problem->dim();
    const Task task{.algorithm = 0, .problem = 0, .dim = dim, .run = run,
                    .seed = task_seed(seed, label, problem.label, dim, run)};
    RunRecord r;
    {
        py::gil_scoped_release nogil;  // a Python optimizer takes it back for its own code
        r = run_task(s, task, *problem.problem);
    }
    return record_dict(r);
}

py::dict run_study(std::optional<std::string> text, std::optional<fs::path> file, const std::string& source, const fs::path& out, int threads,
                   const std::string& shard, const std::string& only, bool force, bool progress,
                   std::optional<fs::path> data_dir, bool report) {
    std::optional<Study> s;
    if (text) {  // a study document (a dict from Python)
        s = parse_study(*text, source);
    } else {
        if (!file) throw std::invalid_argument("run_study: no study");
        if (uav::is_uav_study_file(*file)) {
            if (!only.empty()) throw std::invalid_argument("only= is not available for UAV studies (use shard)");
            const Shard sh = shard.empty() ? Shard{} : parse_shard(shard);
            py::gil_scoped_release nogil;
            uav::run_uav_study_file(*file, {.out = out, .threads = threads, .progress = progress, .force = force,
                                           .figures = report, .shard = sh.index, .shards = sh.count});
            return py::dict(py::arg("kind") = "uav");
        }
        s = load_study(*file);
    }
    RunOptions o;
    o.threads = threads;
    if (!shard.empty()) o.shard = parse_shard(shard);
    o.only = only;
    o.force = force;
    o.progress = progress;
    if (data_dir) o.problem_options.data_dir = *data_dir;
    RunSummary sum;
    analysis::ReportOutputs outputs;
    {
        py::gil_scoped_release nogil;  // the runs take it for Python optimizers, one at a time
        sum = mh::run_study(*s, out, o);
        if (sum.report_written && report) outputs = analysis::write_report_outputs(out, {});
    }
    std::vector<std::string> files;
    for (const auto& f : outputs.files) files.push_back(f.string());
    return py::dict(py::arg("kind") = "study", py::arg("name") = s->name, py::arg("selected") = sum.selected,
                    py::arg("skipped") = sum.skipped, py::arg("ran") = sum.ran,
                    py::arg("report_written") = sum.report_written, py::arg("missing") = sum.missing,
                    py::arg("files") = files, py::arg("notes") = outputs.notes,
                    py::arg("figure_message") = outputs.figure_message);
}

// The runs of DIR's run log in canonical task order (complete or not).
py::list read_runs(const fs::path& dir) {
    const Study study = read_study_dir(dir);
    const auto check = check_run_log(study, read_run_log(dir / "runs.jsonl").records);
    if (!check.foreign.empty() || !check.conflicts.empty())
        throw std::runtime_error(fmt::format("{}: the run log does not match the study ({} foreign, {} conflicting runs)",
                                             (dir / "runs.jsonl").string(), check.foreign.size(), check.conflicts.size()));
    py::list out;
    for (const auto& r : check.records) out.append(record_dict(r));
    return out;
}

}  // namespace

void bind_studies(py::module_& m) {
    m.def("_minimize", &minimize, py::arg("algorithm"), py::arg("problem"), py::arg("max_fes"), py::arg("population"),
          py::arg("seed"), py::arg("run"), py::arg("label"), py::arg("params"), py::arg("checkpoints"),
          py::arg("record_improvements"));
    m.def("_run_study", &run_study, py::arg("text"), py::arg("file"), py::arg("source"), py::arg("out"), py::arg("threads"),
          py::arg("shard"), py::arg("only"), py::arg("force"), py::arg("progress"), py::arg("data_dir"),
          py::arg("report"));
    m.def("_read_runs", &read_runs, py::arg("dir"));
    m.def("_study_json", [](const fs::path& dir) { return study_to_json(read_study_dir(dir)).dump(); }, py::arg("dir"));
    m.def("_task_seed", &task_seed, py::arg("study_seed"), py::arg("algorithm"), py::arg("problem"), py::arg("dim"),
          py::arg("run"));
    m.def("_export_ioh", [](const fs::path& dir, const fs::path& out) {
        analysis::IohExportSummary s;
        {
            py::gil_scoped_release nogil;
            s = analysis::export_ioh(dir, out);
        }
        std::vector<std::string> files;
        for (const auto& f : s.files) files.push_back(f.string());
        return py::dict(py::arg("runs") = s.runs, py::arg("files") = files, py::arg("missing") = s.missing);
    }, py::arg("dir"), py::arg("out"));
}

}  // namespace mh::python
