// Builds DIR/report.json from a study and its run log, exactly as
// docs/report-format.md specifies, and writes it atomically.
#pragma once

#include <filesystem>
#include <span>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "experiments/harness/runlog.hpp"
#include "experiments/study/study.hpp"

namespace mh {

// The "summary" of a sample: n, mean, sample std (n - 1; 0 for n = 1), median,
// min, max, and the mean's 95% Student-t confidence interval (n - 1 degrees of
// freedom; both ends equal the mean for n = 1), computed by
// mh::stats::summarize. NaN values are left out of n; with none left every
// statistic is NaN (written as null).
struct SampleSummary {
    std::size_t n = 0;
    double mean = 0, std = 0, median = 0, min = 0, max = 0, ci_low = 0, ci_high = 0;
};
SampleSummary summarise(std::span<const double> values);

// How the run log compares to the study's tasks.
struct RunLogCheck {
    std::vector<RunRecord> records;       // one per task, in canonical task order (missing ones left out)
    std::vector<std::string> missing;     // task keys with no record
    std::vector<std::string> duplicates;  // task keys with several identical records (one is kept)
    std::vector<std::string> conflicts;   // task keys with records that differ in results
    std::vector<std::string> foreign;     // records that are no task of the study (or of another seed)
    bool complete() const { return missing.empty() && conflicts.empty() && foreign.empty(); }
};
// Matches `records` to the tasks of `study`. Two records of one task are
// duplicates if they agree in everything but wall_seconds, else conflicts.
RunLogCheck check_run_log(const Study& study, const std::vector<RunRecord>& records);

// The report of a study whose run log is complete (check.complete()); throws
// std::runtime_error otherwise. `environment` is the "environment" object.
nlohmann::json build_report(const Study& study, const RunLogCheck& check, const nlohmann::json& environment);

// The environment block: mhbench version and git commit, compiler and flags,
// CPU model (/proc/cpuinfo), host name, the UTC date (metadata only), threads.
nlohmann::json collect_environment(int threads);

}  // namespace mh
