// Executing a study: the tasks run in parallel (OpenMP, one run per task),
// each appended to DIR/runs.jsonl as it finishes; a rerun of the same command
// resumes, skipping finished runs; shards split the tasks deterministically;
// merge combines shard directories. Results are bit-identical for any thread
// count, shard split or order. See docs/studies.md and docs/scaling-out.md.
#pragma once

#include <filesystem>
#include <functional>
#include <string>
#include <vector>

#include "experiments/harness/report_writer.hpp"
#include "experiments/harness/runlog.hpp"
#include "experiments/study/study.hpp"

namespace mh {

struct Shard {
    int index = 0;  // 0 <= index < count
    int count = 1;
};
// "K/N" with 0 <= K < N; throws std::invalid_argument.
Shard parse_shard(const std::string& text);

// Task filter of --only: comma-separated patterns, each a glob (*, ?, [...])
// if it has a glob character, else a substring, matched against
// "algorithm/problem/dim" (a task is selected if any pattern matches).
bool matches_filter(const std::string& filter, const std::string& key);

// The tasks of shard `shard` (task k of expand_tasks() goes to shard k mod N),
// then those matching `only` (empty: all).
std::vector<Task> select_tasks(const Study& study, const Shard& shard, const std::string& only);

// One run: creates the optimizer through the registry and an EvalContext
// seeded with the task seed, runs mh::run_optimizer and records the outcome.
RunRecord run_task(const Study& study, const Task& task, const Problem& problem);

struct RunOptions {
    int threads = 0;  // 0: OpenMP's default
    Shard shard;
    std::string only;
    bool force = false;            // run into a DIR that holds another study (its run log is set aside)
    bool progress = true;          // progress on stderr (only shown if stderr is a terminal)
    ProblemOptions problem_options;
    std::function<void(const std::string&)> message;  // notes for the user (default: stderr)
};

struct RunSummary {
    std::size_t selected = 0;  // tasks of this shard and filter
    std::size_t skipped = 0;   // already in the run log
    std::size_t ran = 0;
    bool report_written = false;
    std::size_t missing = 0;   // tasks of the whole study not yet in the run log
    int threads = 0;           // threads used: --threads, at most the runs to do
};

// `mhbench run`: validates the study (and refuses an --only that selects
// nothing) before DIR is touched, prepares DIR (study.json with the data files
// the study reads, refusing a different study unless options.force and other
// data always; stale temporary files of killed processes removed), runs the
// selected tasks that are not in the run log yet, and writes DIR/report.json
// if the run log then holds every task of the study and the report reads
// back. Throws std::invalid_argument / std::runtime_error.
RunSummary run_study(const Study& study, const std::filesystem::path& dir, const RunOptions& options);

// Reads DIR/study.json.
Study read_study_dir(const std::filesystem::path& dir);

struct MergeSummary {
    std::size_t records = 0;
    std::vector<std::string> duplicates;
    std::vector<std::string> missing;
};

// `mhbench merge`: the run logs of `inputs` (shard directories of one study)
// into out/runs.jsonl, out/study.json and out/report.json. Refuses directories
// of different studies, conflicting records of one run, foreign runs and
// missing runs (throws, naming them); identical duplicates are kept once and
// listed in the summary.
MergeSummary merge_studies(const std::vector<std::filesystem::path>& inputs, const std::filesystem::path& out,
                           int threads_for_environment = 0);

}  // namespace mh
