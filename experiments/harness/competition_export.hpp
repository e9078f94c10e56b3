// `mhbench export cec2022-competition`: a competition study's run log as the
// organizers' per-run files (spec 2.4) and one side-car per algorithm (1.9).
// Reads run records only (experiments/runlog.hpp), never runs anything.
#pragma once

#include <filesystem>
#include <map>
#include <string>
#include <utility>
#include <vector>

#include "experiments/harness/runlog.hpp"

namespace mh {
struct Study;
}

namespace mh::competition {

struct ExportSetting {
    std::string study;                     // the study's name
    int checkpoint_base = 0;               // 0: D, or 10
    bool competition_seeds = true;
    std::map<std::string, int> population;  // per algorithm label
    std::vector<std::string> labels;        // the algorithms, in study order
    std::vector<int> dims{10, 20};
    int digits = 8;                          // significant digits printed (8: %16.7e; 17: %25.16e)
};

// The setting of a competition study (throws std::invalid_argument for
// another study).
ExportSetting setting_of(const Study& study);

// The entry name of an algorithm label: the label itself, or label + "-mhbench"
// when it is one of the 13 submitted names (e.g. our NL-SHADE-LBC). Throws
// std::invalid_argument for a label with characters outside [A-Za-z0-9._-].
std::string entry_name_of(const std::string& label);

// FEterm of a run of the protocol: its recorded fe_term; for a record
// without it, its evaluations when its final error is <= 1e-8 (the context
// stopped it there); 0: not reached.
long long fe_term_of(const RunRecord& r);

// Writes, for every label, the 24 files `<entry>_<F>_<D>.txt` (F1-F12 at each
// D of the setting), `<entry>.cec2022.json` (with the out-of-box facts per
// cell when every run record has them) and the statistics of spec 1.8,
// `<entry>.statistics.md` / `.csv`, into `out` (each atomically).
// Refuses (std::runtime_error naming the algorithm, function, dimension and
// run) a cell without exactly its 30 runs, a trace not at the 16 recording
// points, a record whose budget or FEterm contradicts the protocol. Nothing
// is written unless every cell passes.
std::vector<std::filesystem::path> export_competition(const std::vector<RunRecord>& records,
                                                      const ExportSetting& setting, const std::filesystem::path& out);
// The same files and texts without writing them (so that several studies can
// be checked before anything is written).
std::vector<std::pair<std::filesystem::path, std::string>> competition_files(const std::vector<RunRecord>& records,
                                                                             const ExportSetting& setting,
                                                                             const std::filesystem::path& out);

// Whether the run log holds every run of `label` under the setting (30 runs of
// F1-F12 at each of its dims).
bool complete_in(const std::vector<RunRecord>& records, const ExportSetting& setting, const std::string& label);

}  // namespace mh::competition
