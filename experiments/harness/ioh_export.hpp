// A study's run log in the IOHprofiler data format that IOHanalyzer reads
// (`mhbench export ioh DIR --out OUT`, mhbench.export_ioh in Python).
//
// Layout, one folder per algorithm label (IOHanalyzer tells algorithms apart
// by algId; one folder each keeps their data files apart):
//   OUT/LABEL/IOHprofiler_fK.info            meta-data of problem K, one block per dimension
//   OUT/LABEL/data_fK/IOHprofiler_fK_DIMd.dat  raw data, one block per run
// K is the number n of a problem labelled "Fn" when every problem of the study
// is labelled so with distinct numbers (CEC2022: F6 is f6), else the problem's
// 1-based position in the study; the label is funcName in the .info header.
// The value columns are the best-so-far error f - f* (f where f* is unknown),
// mhbench's measure throughout: at every checkpoint of the trace, and at every
// improvement when the study recorded them, up to the run's last evaluation
// (each block ends with it, as the format asks). Every run is instance 1 (the
// suites have one instance per function; runs are repetitions). Numbers are
// written in the shortest form that reads back to the same double.
// docs/python.md describes it with the IOHanalyzer documentation it follows.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

namespace mh::analysis {

struct IohExportSummary {
    std::size_t runs = 0;                      // runs exported
    std::vector<std::filesystem::path> files;  // every file written
    std::size_t missing = 0;                   // tasks of the study with no run in the log (not exported)
};

// Reads DIR/study.json and DIR/runs.jsonl (a complete study or not) and writes
// OUT as described above, every file atomically. Throws std::runtime_error
// naming the file for a directory without a study, a damaged run log or a run
// log that does not match its study.
IohExportSummary export_ioh(const std::filesystem::path& dir, const std::filesystem::path& out);

}  // namespace mh::analysis
