// `mhbench export cec2022-competition`: a competition study's run log as the
// organizers' per-run files (spec 2.4) and one side-car per algorithm (1.9).
// Reads run records only (experiments/runlog.hpp), never runs anything.
#pragma once

#include <filesystem>
#include <map>
#include <string>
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
    bool lossless = false;                  // %25.16e instead of %16.7e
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
// D of the setting) and `<entry>.cec2022.json` into `out` (each atomically).
// Refuses (std::runtime_error naming the algorithm, function, dimension and
// run) a cell without exactly its 30 runs, a trace not at the 16 recording
// points, a record whose budget or FEterm contradicts the protocol. Nothing
// is written unless every cell passes.
std::vector<std::filesystem::path> export_competition(const std::vector<RunRecord>& records,
                                                      const ExportSetting& setting, const std::filesystem::path& out);

}  // namespace mh::competition
