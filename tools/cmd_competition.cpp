// `mhbench leaderboard` (the CEC 2022 competition's ranking with new entries)
// and `mhbench export cec2022-competition` (a competition study's per-run
// files); experiments/competition/, docs/cec2022-competition.md.
#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <map>
#include <memory>
#include <set>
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
    bool fix_mtt_fe = false;
    std::string replace;  // OURS=THEIRS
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

// The board of the submitted entries and those of a.dirs, written as a.out says.
void run_leaderboard(const LeaderboardArgs& a) {
    const auto mode = c::parse_scoring_mode(a.scoring);
    const fs::path entries_dir = a.entries.empty() ? fs::path(default_entries()) : fs::path(a.entries);
    auto entries = c::load_submitted(entries_dir);
    if (a.fix_mtt_fe) {
        if (mode == c::ScoringMode::organizers2022)
            throw std::invalid_argument("--fix-mtt-fe changes the data the organizers scored; scoring organizers2022 "
                                        "reproduces their table as it is (use --scoring correct)");
        c::fix_mtt_fe(entries);
    }
    c::NewEntryOptions o;
    o.allow_other_seeds = a.allow_other_seeds;
    o.allow_unverified = a.allow_unverified;
    o.dims = a.dims;
    std::size_t added = 0;
    for (const auto& d : a.dirs)
        for (auto& e : c::load_new_entries(entry_folder(d), o)) {
            entries.push_back(std::move(e));
            ++added;
        }
    std::string replaced_note;
    if (!a.replace.empty()) {
        const auto eq = a.replace.find('=');
        if (eq == std::string::npos || eq == 0 || eq + 1 == a.replace.size())
            throw std::invalid_argument(fmt::format("--replace '{}': expected OURS=THEIRS (a new entry's name = a "
                                                    "submitted entry's name)",
                                                    a.replace));
        const auto ours = a.replace.substr(0, eq), theirs = a.replace.substr(eq + 1);
        entries = c::replace_entry(entries, ours, theirs);
        replaced_note = fmt::format("--replace: {} placed instead of the submitted {} (the 13-entry board; other new "
                                    "entries left out).",
                                    ours, theirs);
        added = 1;
    }
    auto board = c::build_leaderboard(std::move(entries), mode, a.dims, entries_dir.string());
    if (!replaced_note.empty()) board.footnotes.push_back(replaced_note);
    if (a.out.empty()) {
        fmt::print("{}", c::leaderboard_markdown(board));
        return;
    }
    const fs::path out = a.out;
    auto files = c::write_leaderboard(board, out);
    if (a.fidelity) {
        const auto f = c::fidelity(board, a.alpha);
        analysis::write_file_atomic(out / "fidelity.md", c::fidelity_markdown(f));
        analysis::write_file_atomic(out / "fidelity.json", c::fidelity_json(f).dump(1) + "\n");
        files.push_back(out / "fidelity.md");
        files.push_back(out / "fidelity.json");
    }
    if (!a.no_figures && (added > 0 || a.figures)) {
        const auto r = c::write_leaderboard_figures(board, entries_dir / "runs", out / "figures");
        if (!r.message.empty()) fmt::print(stderr, "mhbench: figures: {}\n", r.message);
        files.insert(files.end(), r.images.begin(), r.images.end());
    }
    for (auto i : c::table_order(board)) {
        const auto& e = board.entries[i];
        if (e.kind == c::EntryKind::added)
            fmt::print("{}: rank {} of {} (final {:.1f}){}\n", e.name, board.rank[i], board.entries.size(),
                       board.total[i],
                       board.dims.size() == 2
                           ? fmt::format("; solo placement {} of {}", board.solo_rank[i], board.submitted_count() + 1)
                           : "");
    }
    fmt::print(stderr, "mhbench: wrote {} files under {}\n", files.size(), out.string());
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
    lb->add_flag("--fix-mtt-fe", a->fix_mtt_fe,
                 "Score MTT_SHADE's run with 0 evaluations (D = 10, F7, run 21; the organizers' clip) with 200,000 "
                 "(spec 4.5; said in a footnote)");
    lb->add_option("--replace", a->replace,
                   "OURS=THEIRS: the 13-entry board with the new entry OURS in place of the submitted THEIRS");
    lb->callback([a] { run_leaderboard(*a); });

    struct ExportArgs {
        std::vector<std::string> dirs;
        std::string out, leaderboard;
        std::vector<std::string> algorithms;
        bool lossless = false, complete = false;
        int digits = c::kDefaultDigits;
    };
    auto e = std::make_shared<ExportArgs>();
    CLI::App* ex = subcommand(app, "export", "Write a finished study's results in another format");
    CLI::App* cc = ex->add_subcommand("cec2022-competition",
                                      "The organizers' per-run files <entry>_<F>_<D>.txt (17 x 30, %16.7e), a side-car "
                                      "<entry>.cec2022.json and the statistics <entry>.statistics.md/.csv per algorithm "
                                      "of one or more competition studies");
    cc->add_option("dirs", e->dirs, "The study directories (study.json, runs.jsonl)")->required();
    cc->add_option("--out", e->out, "Output folder (default: DIR/cec2022_competition; needed for several DIRs)");
    cc->add_option("--algorithms", e->algorithms,
                   "Only these algorithm labels (comma-separated), e.g. those of a study still running")
        ->delimiter(',');
    cc->add_flag("--complete", e->complete,
                 "Only the algorithms whose runs are all in their run log (the others are named and skipped)");
    cc->add_option("--digits", e->digits,
                   "Significant digits printed: 8 (default, %16.7e, spec 2.4), 6..17 (%{N+8}.{N-1}e, recorded in the "
                   "side-car); the digits decide which final errors tie")
        ->check(CLI::Range(c::kMinDigits, c::kLosslessDigits));
    cc->add_flag("--lossless", e->lossless, "Write %25.16e (= --digits 17; recorded in the side-car; the submitted "
                                             "entries were scored from about 8 digits)");
    cc->add_option("--leaderboard", e->leaderboard,
                   "Then score the exported entries: mhbench leaderboard OUT --out DIR --fidelity (figures included)");
    cc->callback([e] {
        if (e->lossless && e->digits != c::kDefaultDigits && e->digits != c::kLosslessDigits)
            throw std::invalid_argument(fmt::format("--lossless is --digits 17; --digits {} contradicts it", e->digits));
        const int digits = e->lossless ? c::kLosslessDigits : e->digits;
        if (e->dirs.size() > 1 && e->out.empty())
            throw std::invalid_argument("--out is needed when several study directories are exported together");
        const fs::path out = e->out.empty() ? fs::path(e->dirs.front()) / "cec2022_competition" : fs::path(e->out);
        // Which study each label comes from: every study is checked before anything is written.
        std::map<std::string, std::string> source_of;
        std::set<std::string> asked(e->algorithms.begin(), e->algorithms.end()), seen;
        std::vector<std::pair<fs::path, std::string>> files;
        std::size_t entries = 0;
        for (const auto& d : e->dirs) {
            const fs::path dir = d;
            const auto study = read_study_dir(dir);
            auto setting = c::setting_of(study);
            setting.digits = digits;
            const auto log = read_run_log(dir / "runs.jsonl");
            std::vector<std::string> labels;
            for (const auto& l : setting.labels) {
                if (!asked.empty() && !asked.count(l)) continue;
                seen.insert(l);
                if (e->complete && !c::complete_in(log.records, setting, l)) {
                    fmt::print(stderr, "mhbench: {} in {}: not every run is in the run log; skipped (--complete)\n", l,
                               dir.string());
                    continue;
                }
                if (const auto it = source_of.find(l); it != source_of.end())
                    throw std::invalid_argument(fmt::format("algorithm '{}' is in {} and in {}: choose one with "
                                                            "--algorithms or export them separately",
                                                            l, it->second, dir.string()));
                source_of[l] = dir.string();
                labels.push_back(l);
            }
            if (labels.empty()) continue;
            setting.labels = labels;
            auto f = c::competition_files(log.records, setting, out);
            files.insert(files.end(), f.begin(), f.end());
            entries += labels.size();
        }
        for (const auto& l : asked)
            if (!seen.count(l))
                throw std::invalid_argument(fmt::format("--algorithms: '{}' is no algorithm label of {}", l,
                                                        fmt::join(e->dirs, ", ")));
        if (entries == 0) throw std::invalid_argument("nothing to export: no algorithm of the studies is complete");
        for (const auto& [path, text] : files) analysis::write_file_atomic(path, text);
        fmt::print(stderr, "mhbench: wrote {} files ({} entries, {}) under {}\n", files.size(), entries,
                   c::number_format_of(digits), out.string());
        if (!e->leaderboard.empty()) {
            LeaderboardArgs a;
            a.dirs = {out.string()};
            a.out = e->leaderboard;
            a.fidelity = true;
            run_leaderboard(a);
        }
    });
}

}  // namespace
}  // namespace mh::cli

MH_REGISTER_COMMAND(competition, 45, mh::cli::setup)
