#include "experiments/competition/leaderboard.hpp"

#include <cmath>
#include <limits>
#include <numeric>
#include <set>
#include <stdexcept>

#include <fmt/format.h>

#include "experiments/io/json_input.hpp"
#include "experiments/study/competition_protocol.hpp"
#include "experiments/competition/sidecar.hpp"

namespace mh::competition {

namespace fs = std::filesystem;
using nlohmann::json;

namespace {

// The leaderboard's inputs go through the one JSON reader (repeated keys,
// depth and size caps, numbers beyond a double: file, line and column).
json read_json(const fs::path& file) { return analysis::load_json_file(file, analysis::kInputFileLimits); }

std::vector<double> thirty(const json& j, const std::string& where) {
    if (!j.is_array() || j.size() != kRuns)
        throw std::runtime_error(fmt::format("{}: expected an array of {} numbers", where, kRuns));
    std::vector<double> v;
    for (const auto& x : j) {
        if (!x.is_number()) throw std::runtime_error(fmt::format("{}: {} is not a number", where, x.dump()));
        v.push_back(x.get<double>());
    }
    return v;
}

// The one data anomaly of spec 4.5.
constexpr const char* kMtt = "MTT_SHADE";
constexpr int kMttFunction = 7, kMttRun = 21;

std::string cell_name(const std::string& entry, int f, int dim) { return fmt::format("entry '{}', F{}, D = {}", entry, f, dim); }

}  // namespace

std::size_t Leaderboard::submitted_count() const {
    std::size_t n = 0;
    for (const auto& e : entries) n += e.kind == EntryKind::submitted;
    return n;
}

std::vector<Entry> load_submitted(const fs::path& dir) {
    const auto fe_file = dir / "final_errors.json", rk_file = dir / "ranking_official.json";
    const json fe = read_json(fe_file), rk = read_json(rk_file);
    std::vector<Entry> out;
    for (const auto& s : submitted_entries()) {
        Entry e;
        e.name = std::string(s.name);
        e.paper_id = std::string(s.paper_id);
        e.kind = EntryKind::submitted;
        const auto* ej = fe.contains("entries") && fe["entries"].contains(e.name) ? &fe["entries"][e.name] : nullptr;
        if (!ej) throw std::runtime_error(fmt::format("{}: no entry '{}'", fe_file.string(), e.name));
        e.cells.resize(2);
        for (int d = 0; d < 2; ++d) {
            const auto ds = std::to_string(kDims[static_cast<std::size_t>(d)]);
            for (int f = 1; f <= kFunctions; ++f) {
                const auto where = fmt::format("{}: entries.{}.{}.F{}", fe_file.string(), e.name, ds, f);
                if (!ej->contains(ds) || !(*ej)[ds].contains(fmt::format("F{}", f)))
                    throw std::runtime_error(fmt::format("{}: missing", where));
                const auto& c = (*ej)[ds][fmt::format("F{}", f)];
                CellData cell{thirty(c.value("error", json()), where + ".error"), thirty(c.value("fes", json()), where + ".fes")};
                e.cells[static_cast<std::size_t>(d)].push_back(std::move(cell));
            }
        }
        if (rk.contains("totals") && rk["totals"].contains(e.name)) {
            const auto& t = rk["totals"][e.name];
            if (t.contains("rank")) e.official_rank = static_cast<int>(t["rank"].get<double>());
            if (t.contains("10D")) e.official_total[0] = t["10D"].get<double>();
            if (t.contains("20D")) e.official_total[1] = t["20D"].get<double>();
        }
        out.push_back(std::move(e));
    }
    return out;
}

namespace {

Entry load_one(const fs::path& dir, const std::string& name, const std::optional<Sidecar>& sidecar,
               const NewEntryOptions& options) {
    Entry e;
    e.name = name;
    e.kind = EntryKind::added;
    if (!valid_entry_name(name))
        throw std::runtime_error(fmt::format("entry '{}': an entry name uses only A-Z a-z 0-9 . _ - (spec 2.4)", name));
    if (is_submitted_name(name))
        throw std::runtime_error(
            fmt::format("entry '{}' in {}: the name is one of the 13 submitted entries; give ours another name", name,
                        dir.string()));
    if (sidecar) {
        check_sidecar(*sidecar, options.allow_other_seeds);  // throws on 5.1's refusals
        e.registry_name = sidecar->registry_name;
        e.maps_to = std::string(submitted_entry_of(sidecar->registry_name));
        e.protocol = sidecar->summary();
        e.number_format = sidecar->number_format;
        if (sidecar->checkpoint_base == 10) e.flags.push_back("checkpoint_base 10 (rows 1-15 at base-10 points)");
        if (!sidecar->competition_seeds) e.flags.push_back("other seeds than the competition's (--allow-other-seeds)");
        const auto sc_file = (dir / (name + std::string(kSidecarSuffix))).string();
        if (sidecar->best_outside_box && sidecar->in_box_error) {
            for (int dim : options.dims) {
                const auto d = static_cast<std::size_t>(dim_index(dim));
                const auto& out = (*sidecar->best_outside_box)[d];
                const auto& ib = (*sidecar->in_box_error)[d];
                if (out.size() != kFunctions || ib.size() != kFunctions)
                    throw std::runtime_error(fmt::format("entry '{}' ({}): side-car fields 'best_outside_box' and "
                                                         "'in_box_error' need the 12 functions at D = {}",
                                                         name, sc_file, dim));
                for (std::size_t f = 0; f < kFunctions; ++f)
                    if (out[f] < 0 || out[f] > kRuns)
                        throw std::runtime_error(fmt::format("entry '{}' ({}): side-car field 'best_outside_box', F{}, "
                                                             "D = {}: {} runs (0 to 30)",
                                                             name, sc_file, f + 1, dim, out[f]));
            }
            e.best_outside_box = sidecar->best_outside_box;
            e.in_box_error = sidecar->in_box_error;
        } else if (sidecar->best_outside_box || sidecar->in_box_error) {
            throw std::runtime_error(fmt::format(
                "entry '{}' ({}): the side-car has '{}' without '{}' (both or neither)", name, sc_file,
                sidecar->best_outside_box ? "best_outside_box" : "in_box_error",
                sidecar->best_outside_box ? "in_box_error" : "best_outside_box"));
        }
    } else {
        e.protocol = "unverified protocol (no side-car)";
        e.flags.push_back("unverified protocol");
    }
    e.cells.assign(2, {});
    e.files.assign(2, {});
    for (int dim : options.dims) {
        const int d = dim_index(dim);
        const auto mf = static_cast<double>(max_fes(dim));
        for (int f = 1; f <= kFunctions; ++f) {
            const auto file = dir / result_file_name(name, f, dim);
            const auto where = cell_name(name, f, dim);
            if (!fs::exists(file)) throw std::runtime_error(fmt::format("{}: missing file {}", where, file.string()));
            ResultMatrix m;
            try {
                m = read_result_file(file);
            } catch (const std::exception& ex) {
                throw std::runtime_error(fmt::format("{}: {}", where, ex.what()));
            }
            for (int r = 0; r < kRuns; ++r) {
                const double err = m.at(15, r), n = m.at(16, r);
                const auto run = fmt::format("{}, run {} ({})", where, r + 1, file.string());
                if (!std::isfinite(err))
                    throw std::runtime_error(fmt::format("{}: final error (row 16) {} is not finite", run, err));
                if (!std::isfinite(n) || n != std::floor(n) || n < 1 || n > mf)
                    throw std::runtime_error(
                        fmt::format("{}: evaluation count (row 17) {} is not an integer in [1, maxFES = {}]", run, n, mf));
                if (!reached(err) && n != mf)
                    throw std::runtime_error(fmt::format(
                        "{}: evaluation count (row 17) {} with final error {} > 1e-8: a run that never reached the "
                        "threshold has FEterm = maxFES = {} (spec 1.5)",
                        run, n, err, mf));
            }
            e.cells[static_cast<std::size_t>(d)].push_back(convert(m, Conversion::standard, max_fes(dim)));
            e.files[static_cast<std::size_t>(d)].push_back(m);
        }
    }
    return e;
}

}  // namespace

std::vector<Entry> load_new_entries(const fs::path& dir, const NewEntryOptions& options) {
    if (!fs::is_directory(dir)) throw std::runtime_error(fmt::format("{} is not a directory", dir.string()));
    std::vector<fs::path> sidecars;
    std::set<std::string> file_entries;
    for (const auto& de : fs::directory_iterator(dir)) {
        const auto fn = de.path().filename().string();
        if (fn.ends_with(kSidecarSuffix)) sidecars.push_back(de.path());
        else if (fn.ends_with(".txt"))
            if (const auto p = parse_result_file_name(fn)) file_entries.insert(p->entry);
    }
    std::sort(sidecars.begin(), sidecars.end());
    std::vector<Entry> out;
    if (!sidecars.empty()) {
        for (const auto& s : sidecars) {
            const auto sc = read_sidecar(s);
            out.push_back(load_one(dir, sc.entry, sc, options));
        }
        return out;
    }
    if (file_entries.empty())
        throw std::runtime_error(fmt::format("{}: no side-car (*{}) and no result files", dir.string(), kSidecarSuffix));
    if (!options.allow_unverified)
        throw std::runtime_error(fmt::format(
            "{}: result files of {} but no side-car (*{}): the protocol cannot be checked; --allow-unverified scores "
            "them anyway, marked \"unverified protocol\"",
            dir.string(), *file_entries.begin(), kSidecarSuffix));
    for (const auto& name : file_entries) out.push_back(load_one(dir, name, std::nullopt, options));
    return out;
}

int shortest_digits(double v) {
    for (int p = 1; p < kLosslessDigits; ++p)
        if (round_to_digits(v, p) == v) return p;
    return kLosslessDigits;
}

namespace {

// Leaderboard::out_of_box and ::below_in_box (issue 13, section 3), and a flag
// per cell on the entries concerned.
void find_out_of_box(Leaderboard& lb) {
    const double nan = std::numeric_limits<double>::quiet_NaN();
    for (int dim : lb.dims) {
        const auto d = static_cast<std::size_t>(dim_index(dim));
        for (std::size_t f = 0; f < kFunctions; ++f) {
            double known = nan;  // the best in-box error of any new entry here
            std::string found_by;
            for (auto& e : lb.entries) {
                if (e.kind != EntryKind::added || !e.in_box_error) continue;
                double best = nan;
                for (double v : (*e.in_box_error)[d][f])
                    if (std::isfinite(v) && (std::isnan(best) || thresholded(v) < best)) best = thresholded(v);
                if (!std::isnan(best) && (std::isnan(known) || best < known)) {
                    known = best;
                    found_by = e.name;
                }
                const int outside = (*e.best_outside_box)[d][f];
                if (outside == 0) continue;
                const auto& err = e.cells[d][f].error;
                const int digits = digits_of_format(e.number_format).value_or(kDefaultDigits);
                int relying = 0;
                for (std::size_t r = 0; r < err.size(); ++r) {
                    const double ib = (*e.in_box_error)[d][f][r];
                    relying += !(std::isfinite(ib) && thresholded(round_to_digits(ib, digits)) <= err[r]);
                }
                const double mean = std::accumulate(err.begin(), err.end(), 0.0) / static_cast<double>(err.size());
                lb.out_of_box.push_back({e.name, static_cast<int>(f) + 1, dim, outside, relying, mean, best});
                if (relying > 0)
                    e.flags.push_back(fmt::format("F{} D={}: relies on points outside the box in {} of 30 runs (mean "
                                                  "error {:.6g}; best in-box {:.6g})",
                                                  f + 1, dim, relying, mean, best));
            }
            if (std::isnan(known)) continue;
            for (auto& e : lb.entries) {
                if (e.kind != EntryKind::submitted) continue;
                int below = 0;
                double best = std::numeric_limits<double>::infinity();
                for (double v : e.cells[d][f].error) {
                    best = std::min(best, v);
                    below += v < round_to_digits(known, shortest_digits(v));
                }
                if (below == 0) continue;
                lb.below_in_box.push_back({e.name, static_cast<int>(f) + 1, dim, below, known, found_by, best});
                e.flags.push_back(fmt::format("F{} D={}: {} of 30 final errors below {:.8g}, the best in-box error we "
                                              "know ({})",
                                              f + 1, dim, below, known, found_by));
            }
        }
    }
}

}  // namespace

double function_points(const Leaderboard& lb, int d, std::size_t a, std::size_t b, int f) {
    return static_cast<double>(lb.scores[d].half[a][b][static_cast<std::size_t>(f)]) / 2.0;
}

Leaderboard build_leaderboard(std::vector<Entry> entries, ScoringMode mode, std::vector<int> dims, std::string source) {
    Leaderboard lb;
    lb.mode = mode;
    lb.source = std::move(source);
    std::set<std::string> names;
    std::size_t submitted = 0;
    for (const auto& e : entries) {
        if (!names.insert(e.name).second)
            throw std::invalid_argument(fmt::format("entry '{}' appears twice: every entry needs its own name", e.name));
        submitted += e.kind == EntryKind::submitted;
    }
    if (dims.empty()) dims = {10, 20};
    std::sort(dims.begin(), dims.end());
    dims.erase(std::unique(dims.begin(), dims.end()), dims.end());
    for (int dim : dims) dim_index(dim);
    lb.dims = dims;
    if (mode == ScoringMode::organizers2022) {
        bool exact = entries.size() == submitted_entries().size();
        for (std::size_t i = 0; exact && i < entries.size(); ++i)
            exact = entries[i].kind == EntryKind::submitted && entries[i].name == submitted_entries()[i].name;
        if (!exact)
            throw std::invalid_argument(
                "scoring mode organizers2022 reproduces the organizers' defective table and is allowed only for the 13 "
                "submitted entries alone; with new entries use --scoring correct (spec 4.4)");
    }
    lb.entries = std::move(entries);
    const std::size_t n = lb.entries.size();
    std::vector<ScoringInput> in;
    for (const auto& e : lb.entries) in.push_back({e.name, e.cells});
    lb.total.assign(n, 0.0);
    for (int d = 0; d < 2; ++d) {
        lb.vs_submitted[d].assign(n, std::numeric_limits<double>::quiet_NaN());
        lb.total_d[d].assign(n, std::numeric_limits<double>::quiet_NaN());
    }
    lb.solo_rank.assign(n, 0);
    std::vector<double> solo_gain(n, 0.0);
    for (int dim : dims) {
        const int d = dim_index(dim);
        auto& s = lb.scores[d] = score_dimension(in, d, mode);
        for (std::size_t a = 0; a < n; ++a) {
            lb.total_d[d][a] = static_cast<double>(s.total[a]) / 2.0;
            lb.total[a] += lb.total_d[d][a];
        }
        lb.rank_d[d] = competition_ranks(lb.total_d[d]);
        lb.function_score[d].assign(n, std::vector<double>(kFunctions, 0.0));
        lb.function_rank[d].assign(n, std::vector<int>(kFunctions, 0));
        for (int f = 0; f < kFunctions; ++f) {
            std::vector<double> col(n);
            for (std::size_t a = 0; a < n; ++a) {
                double v = 0;
                for (std::size_t b = 0; b < n; ++b) v += static_cast<double>(s.half[a][b][static_cast<std::size_t>(f)]);
                col[a] = lb.function_score[d][a][static_cast<std::size_t>(f)] = v / 2.0;
            }
            const auto r = competition_ranks(col);
            for (std::size_t a = 0; a < n; ++a) lb.function_rank[d][a][static_cast<std::size_t>(f)] = r[a];
        }
        for (std::size_t x = 0; x < n; ++x) {
            if (lb.entries[x].kind != EntryKind::added) continue;
            double v = 0;
            for (std::size_t b = 0; b < n; ++b)
                if (lb.entries[b].kind == EntryKind::submitted) v += static_cast<double>(s.matrix[x][b]) / 2.0;
            lb.vs_submitted[d][x] = v;
        }
    }
    lb.rank = competition_ranks(lb.total);
    // Solo placement: X's rank in {13 submitted} + {X} (correct rule).
    for (std::size_t x = 0; x < n; ++x) {
        if (lb.entries[x].kind != EntryKind::added) continue;
        std::vector<double> t;
        double tx = 0;
        for (std::size_t a = 0; a < n; ++a) {
            if (lb.entries[a].kind != EntryKind::submitted) continue;
            double ta = 0;
            for (int dim : dims) {
                const int d = dim_index(dim);
                const auto& m = lb.scores[d].matrix;
                for (std::size_t b = 0; b < n; ++b)
                    if (lb.entries[b].kind == EntryKind::submitted || b == x) ta += static_cast<double>(m[a][b]) / 2.0;
            }
            t.push_back(ta);
        }
        for (int dim : dims) tx += lb.vs_submitted[dim_index(dim)][x];
        t.push_back(tx);
        lb.solo_rank[x] = competition_ranks(t).back();
    }
    if (mode == ScoringMode::organizers2022)
        lb.footnotes.push_back(
            "Scoring organizers2022: the organizers' ranking.m, including its variable-name collision (6 cells of "
            "Co-PPSO's row hold other pairs' scores, spec 4.1-4.2); use --scoring correct for the rule itself.");
    else if (submitted > 0)
        lb.footnotes.push_back(
            "Scoring correct: the pairwise rule of spec 3; the 6 cells of Co-PPSO's row that the organizers' script "
            "took from other pairs (spec 4.2) hold their correct values, so Co-PPSO's totals differ from the "
            "official ones (spec 4.3).");
    for (const auto& e : lb.entries) {
        if (e.kind != EntryKind::submitted || e.name != kMtt || e.cells[0].size() != kFunctions) continue;
        const double v = e.cells[0][kMttFunction - 1].fes[kMttRun - 1];
        if (v == 0)
            lb.footnotes.push_back(
                "MTT_SHADE, D = 10, F7, run 21 entered the organizers' data with 0 evaluations (their conversion clips "
                "a count equal to maxFES to 0, spec 4.5), so it wins every tie at final error 0; the data are used as "
                "scored (--fix-mtt-fe gives it 200,000).");
        else if (v == static_cast<double>(max_fes(10)))
            lb.footnotes.push_back(
                "--fix-mtt-fe: MTT_SHADE, D = 10, F7, run 21 is scored with 200,000 evaluations instead of the 0 of the "
                "organizers' data (their conversion clipped a count equal to maxFES to 0, spec 4.5).");
    }
    find_out_of_box(lb);
    return lb;
}

void fix_mtt_fe(std::vector<Entry>& entries) {
    for (auto& e : entries) {
        if (e.kind != EntryKind::submitted || e.name != kMtt) continue;
        if (e.cells.empty() || e.cells[0].size() != kFunctions)
            throw std::runtime_error("--fix-mtt-fe: MTT_SHADE has no D = 10 data");
        auto& v = e.cells[0][kMttFunction - 1].fes[kMttRun - 1];
        if (v != 0 || e.cells[0][kMttFunction - 1].error[kMttRun - 1] != 0)
            throw std::runtime_error(fmt::format("--fix-mtt-fe: MTT_SHADE, D = 10, F7, run 21 has error {} and {} "
                                                 "evaluations, not the 0 evaluations of the organizers' data (spec 4.5)",
                                                 e.cells[0][kMttFunction - 1].error[kMttRun - 1], v));
        v = static_cast<double>(max_fes(10));
        return;
    }
    throw std::runtime_error("--fix-mtt-fe: the submitted entry MTT_SHADE is not loaded");
}

std::vector<Entry> replace_entry(const std::vector<Entry>& entries, const std::string& ours, const std::string& theirs) {
    const Entry* x = nullptr;
    bool found_theirs = false;
    for (const auto& e : entries) {
        if (e.kind == EntryKind::added && e.name == ours) x = &e;
        if (e.kind == EntryKind::submitted && e.name == theirs) found_theirs = true;
    }
    if (!x) throw std::invalid_argument(fmt::format("--replace {}={}: no new entry '{}' is loaded", ours, theirs, ours));
    if (!found_theirs)
        throw std::invalid_argument(
            fmt::format("--replace {}={}: '{}' is not one of the 13 submitted entries", ours, theirs, theirs));
    std::vector<Entry> out;
    for (const auto& e : entries)
        if (e.kind == EntryKind::submitted) out.push_back(e.name == theirs ? *x : e);
    return out;
}

}  // namespace mh::competition
