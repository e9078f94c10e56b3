// `mhbench leaderboard` (the CEC 2022 competition's ranking with new entries)
// and `mhbench export cec2022-competition` (a competition study's per-run
// files); experiments/competition/, docs/cec2022-competition.md.
#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include <fmt/format.h>
#include <fmt/ranges.h>

#include "experiments/competition/fidelity.hpp"
#include "experiments/competition/leaderboard.hpp"
#include "experiments/competition/leaderboard_figures.hpp"
#include "experiments/competition/leaderboard_output.hpp"
#include "experiments/harness/competition_export.hpp"
#include "experiments/harness/runlog.hpp"
#include "experiments/harness/runner.hpp"
#include "experiments/io/output_files.hpp"
#include "tools/command.hpp"

namespace mh::cli {
namespace {

namespace fs = std::filesystem;
namespace c = mh::competition;

struct LeaderboardArgs {
    std::vector<std::string> dirs;
    std::string entries;
    std::string scoring = "correct";
    std::vector<int> dims{10, 20};
    std::string out;
    bool allow_other_seeds = false, allow_unverified = false;
    bool fidelity = false, figures = false, no_figures = false;
    double alpha = 0.01;
};

std::string default_entries() {
    if (const char* s = std::getenv("MHBENCH_SHARED"); s && *s) return (fs::path(s) / "cec2022_competition").string();
    return "../shared/cec2022_competition";
}

// A competition study's directory holds its entries under DIR/cec2022_competition/.
fs::path entry_folder(const fs::path& dir) {
    const auto sub = dir / "cec2022_competition";
    return fs::is_directory(sub) ? sub : dir;
}

void setup(CLI::App& app) {
    auto a = std::make_shared<LeaderboardArgs>();
    CLI::App* lb = app.add_subcommand(
        "leaderboard", "Score entries against the 13 submitted to the CEC 2022 competition (the organizers' ranking rule)");
    lb->add_option("dirs", a->dirs,
                   "Folders of new entries: each entry's 24 per-run files <entry>_<F>_<D>.txt and side-car "
                   "<entry>.cec2022.json (a competition study's DIR: its cec2022_competition/ folder)");
    lb->add_option("--entries", a->entries, "The submitted entries' data (final_errors.json, ranking_official.json, runs/)")
        ->default_str(default_entries());
    lb->add_option("--scoring", a->scoring, "correct (the rule) or organizers2022 (the official table, defect included; "
                                            "the 13 submitted entries only)")
        ->capture_default_str();
    lb->add_option("--dims", a->dims, "10, 20 or both (a one-dimension board shows T_D only)")->delimiter(',');
    lb->add_option("--out", a->out, "Write leaderboard.md/.csv/.tex/.json, matrix_D.csv and figures/ here "
                                    "(default: print the Markdown)");
    lb->add_flag("--allow-other-seeds", a->allow_other_seeds, "Score entries run with other seeds (flagged)");
    lb->add_flag("--allow-unverified", a->allow_unverified, "Score folders without a side-car (flagged \"unverified protocol\")");
    lb->add_flag("--fidelity", a->fidelity, "Also write fidelity.md/.json: each reimplemented entry against its submitted original");
    lb->add_option("--alpha", a->alpha, "Level of the fidelity Wilcoxon tests")->capture_default_str()->check(CLI::Range(0.0, 1.0));
    lb->add_flag("--figures", a->figures, "Draw figures also when there is no new entry (bar chart, top-three convergence)");
    lb->add_flag("--no-figures", a->no_figures, "Draw no figures");
    lb->callback([a] {
        const auto mode = c::parse_scoring_mode(a->scoring);
        const fs::path entries_dir = a->entries.empty() ? fs::path(default_entries()) : fs::path(a->entries);
        auto entries = c::load_submitted(entries_dir);
        c::NewEntryOptions o;
        o.allow_other_seeds = a->allow_other_seeds;
        o.allow_unverified = a->allow_unverified;
        o.dims = a->dims;
        std::size_t added = 0;
        for (const auto& d : a->dirs)
            for (auto& e : c::load_new_entries(entry_folder(d), o)) {
                entries.push_back(std::move(e));
                ++added;
            }
        const auto board = c::build_leaderboard(std::move(entries), mode, a->dims, entries_dir.string());
        if (a->out.empty()) {
            fmt::print("{}", c::leaderboard_markdown(board));
            return;
        }
        const fs::path out = a->out;
        auto files = c::write_leaderboard(board, out);
        if (a->fidelity) {
            const auto f = c::fidelity(board, a->alpha);
            analysis::write_file_atomic(out / "fidelity.md", c::fidelity_markdown(f));
            analysis::write_file_atomic(out / "fidelity.json", c::fidelity_json(f).dump(1) + "\n");
            files.push_back(out / "fidelity.md");
            files.push_back(out / "fidelity.json");
        }
        if (!a->no_figures && (added > 0 || a->figures)) {
            const auto r = c::write_leaderboard_figures(board, entries_dir / "runs", out / "figures");
            if (!r.message.empty()) fmt::print(stderr, "mhbench: figures: {}\n", r.message);
            files.insert(files.end(), r.images.begin(), r.images.end());
        }
        for (auto i : c::table_order(board)) {
            const auto& e = board.entries[i];
            if (e.kind == c::EntryKind::added)
                fmt::print("{}: rank {} of {} (final {:.1f}){}\n", e.name, board.rank[i], board.entries.size(),
                           board.total[i],
                           board.dims.size() == 2 ? fmt::format("; solo placement {} of 14", board.solo_rank[i]) : "");
        }
        fmt::print(stderr, "mhbench: wrote {} files under {}\n", files.size(), out.string());
    });

    struct ExportArgs {
        std::string dir, out;
        std::vector<std::string> algorithms;
        bool lossless = false;
    };
    auto e = std::make_shared<ExportArgs>();
    CLI::App* ex = subcommand(app, "export", "Write a finished study's results in another format");
    CLI::App* cc = ex->add_subcommand("cec2022-competition",
                                      "The organizers' per-run files <entry>_<F>_<D>.txt (17 x 30, %16.7e) and a side-car "
                                      "<entry>.cec2022.json per algorithm of a competition study");
    cc->add_option("dir", e->dir, "The study directory (study.json, runs.jsonl)")->required();
    cc->add_option("--out", e->out, "Output folder (default: DIR/cec2022_competition)");
    cc->add_option("--algorithms", e->algorithms,
                   "Only these algorithm labels (comma-separated), e.g. those of a study still running")
        ->delimiter(',');
    cc->add_flag("--lossless", e->lossless, "Write %25.16e instead of %16.7e (recorded in the side-car; the "
                                             "submitted entries were scored from about 8 digits)");
    cc->callback([e] {
        const fs::path dir = e->dir;
        const auto study = read_study_dir(dir);
        auto setting = c::setting_of(study);
        setting.lossless = e->lossless;
        if (!e->algorithms.empty()) {
            for (const auto& a : e->algorithms)
                if (std::find(setting.labels.begin(), setting.labels.end(), a) == setting.labels.end())
                    throw std::invalid_argument(fmt::format("--algorithms: '{}' is no algorithm label of study {} ({})", a,
                                                            study.name, fmt::join(setting.labels, ", ")));
            setting.labels = e->algorithms;
        }
        const auto log = read_run_log(dir / "runs.jsonl");
        const fs::path out = e->out.empty() ? dir / "cec2022_competition" : fs::path(e->out);
        const auto files = c::export_competition(log.records, setting, out);
        fmt::print(stderr, "mhbench: wrote {} files ({} entries) under {}\n", files.size(), setting.labels.size(),
                   out.string());
    });
}

}  // namespace
}  // namespace mh::cli

MH_REGISTER_COMMAND(competition, 45, mh::cli::setup)
