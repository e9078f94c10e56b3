// `mhbench export ioh DIR --out OUT`: a study's run log in the IOHprofiler
// format (experiments/ioh_export.hpp).
#include <memory>

#include <fmt/format.h>

#include "experiments/harness/ioh_export.hpp"
#include "tools/command.hpp"

namespace mh::cli {
namespace {

struct ExportArgs {
    std::string dir, out;
};

void setup(CLI::App& app) {
    CLI::App* exp = subcommand(app, "export", "Write a study's runs in another tool's format");
    exp->require_subcommand(1);
    auto a = std::make_shared<ExportArgs>();
    auto* ioh = exp->add_subcommand("ioh", "The run log in the IOHprofiler format IOHanalyzer reads (.info files, "
                                           "data_f*/IOHprofiler_f*_DIM*.dat): best-so-far error at every checkpoint "
                                           "and recorded improvement");
    ioh->add_option("dir", a->dir, "The study directory (study.json, runs.jsonl)")->required();
    ioh->add_option("--out", a->out, "Output directory: one folder per algorithm label")->required();
    ioh->callback([a] {
        const auto s = analysis::export_ioh(a->dir, a->out);
        fmt::print("exported {} runs ({} files) to {}{}\n", s.runs, s.files.size(), a->out,
                   s.missing > 0 ? fmt::format("; {} runs of the study are not in the run log yet", s.missing) : "");
    });
}

}  // namespace
}  // namespace mh::cli

MH_REGISTER_COMMAND(export, 45, mh::cli::setup)
