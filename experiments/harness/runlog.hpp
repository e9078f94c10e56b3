// The run log DIR/runs.jsonl: one JSON object per finished run, appended as
// runs finish (under a mutex, flushed and fsync'd), so an interrupted study
// loses at most the runs that were in progress. Reports are built from it.
#pragma once

#include <cstdint>
#include <filesystem>
#include <map>
#include <mutex>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "optimizers/context.hpp"

namespace mh {

// The record of one finished run (one line of the run log).
struct RunRecord {
    std::string algorithm;  // algorithm label
    std::string optimizer;  // registered name
    std::map<std::string, std::string> params;  // every parameter's value, as text (defaults included)
    std::string problem;    // problem label
    std::string problem_id;
    int dim = 0;
    int run = 0;
    std::uint64_t seed = 0;
    std::optional<double> optimum;
    double best_value = 0;
    double error = 0;
    long long fes = 0;
    double wall_seconds = 0;
    std::vector<double> best_point;
    std::vector<TracePoint> trace;         // at the study's checkpoints
    std::vector<TracePoint> improvements;  // only if the study records them

    // "algorithm/problem/dim/run": the identity of the run within its study.
    std::string key() const;
};

// Non-finite numbers are written as null and read back as NaN (JSON has no
// infinities); every finite double round-trips exactly.
nlohmann::json record_to_json(const RunRecord& r);
RunRecord record_from_json(const nlohmann::json& j);  // throws std::invalid_argument

struct RunLogContents {
    std::vector<RunRecord> records;  // in file order
    bool torn_tail = false;          // the last line was incomplete (a killed writer) and is ignored
    std::uintmax_t valid_bytes = 0;  // the length of the file without the torn tail
};

// Reads a run log. A missing file is empty. An incomplete last line (no
// newline at the end, or unparsable) is reported in torn_tail and ignored; a
// bad line elsewhere throws std::runtime_error naming the file and line.
RunLogContents read_run_log(const std::filesystem::path& file);

// Appends records to a run log, one line each, thread-safe. Opening truncates
// a torn tail (see read_run_log) so the next record starts on its own line.
class RunLogWriter {
public:
    explicit RunLogWriter(const std::filesystem::path& file);
    ~RunLogWriter();
    RunLogWriter(const RunLogWriter&) = delete;
    RunLogWriter& operator=(const RunLogWriter&) = delete;

    // Writes one line (one write() under the mutex, so lines never
    // interleave) and then fdatasyncs the file (outside the mutex, so
    // concurrent appends share the disk flushes). When it returns, the line is
    // on disk. Throws std::runtime_error on I/O errors.
    void append(const RunRecord& r);

private:
    std::filesystem::path file_;
    int fd_ = -1;
    std::mutex mutex_;
};

}  // namespace mh
