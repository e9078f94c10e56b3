#include "experiments/competition/fidelity.hpp"

#include <algorithm>
#include <numeric>

#include <fmt/format.h>

#include "experiments/study/competition_protocol.hpp"
#include "experiments/analysis/statistics.hpp"

namespace mh::competition {

namespace {

// The cells of an entry as its files would hold them at `digits` (then
// thresholded as the scoring does).
std::vector<std::vector<CellData>> rounded(const std::vector<std::vector<CellData>>& cells, std::optional<int> digits) {
    auto out = cells;
    if (!digits) return out;
    for (auto& per_d : out)
        for (auto& c : per_d)
            for (auto& v : c.error) v = thresholded(round_to_digits(v, *digits));
    return out;
}

int rank_of(const Leaderboard& lb, const std::string& name) {
    for (std::size_t i = 0; i < lb.entries.size(); ++i)
        if (lb.entries[i].name == name) return lb.rank[i];
    return 0;
}

}  // namespace

std::vector<Fidelity> fidelity(const Leaderboard& lb, double alpha) {
    std::vector<Fidelity> out;
    std::optional<Leaderboard> alone;  // the 13 submitted entries, scoring correct
    const bool both_dims = lb.dims.size() == 2;
    for (std::size_t x = 0; x < lb.entries.size(); ++x) {
        const auto& e = lb.entries[x];
        if (e.kind != EntryKind::added || e.maps_to.empty()) continue;
        std::size_t t = lb.entries.size();
        for (std::size_t b = 0; b < lb.entries.size(); ++b)
            if (lb.entries[b].kind == EntryKind::submitted && lb.entries[b].name == e.maps_to) t = b;
        if (t == lb.entries.size()) continue;
        Fidelity fd;
        fd.ours = e.name;
        fd.theirs = e.maps_to;
        fd.alpha = alpha;
        fd.digits = submitted_digits(e.maps_to);
        fd.written_format = e.number_format;
        const auto ours = rounded(e.cells, fd.digits);
        for (int dim : lb.dims) {
            const int d = dim_index(dim);
            for (int f = 0; f < kFunctions; ++f) {
                const auto& a = ours[static_cast<std::size_t>(d)][static_cast<std::size_t>(f)];
                const auto& b = lb.entries[t].cells[static_cast<std::size_t>(d)][static_cast<std::size_t>(f)];
                FidelityCell c;
                c.function = f + 1;
                c.dim = dim;
                c.mean_ours = stats::mean(a.error);
                c.mean_theirs = stats::mean(b.error);
                c.successes_ours = static_cast<int>(std::count(a.error.begin(), a.error.end(), 0.0));
                c.successes_theirs = static_cast<int>(std::count(b.error.begin(), b.error.end(), 0.0));
                const auto r = stats::rank_sum_test(a.error, b.error);
                c.p = r.p;
                c.sign = std::string(stats::sign_symbol(stats::sign_of(r, alpha)));
                c.score = static_cast<double>(pair_half_points(a, b)) / 2.0;
                c.score_written = function_points(lb, d, x, t, f);
                fd.cells.push_back(c);
            }
        }
        if (both_dims) {
            std::vector<Entry> submitted;
            for (const auto& s : lb.entries)
                if (s.kind == EntryKind::submitted) submitted.push_back(s);
            if (submitted.size() == submitted_entries().size()) {
                if (!alone) alone = build_leaderboard(submitted, ScoringMode::correct, lb.dims, lb.source);
                fd.rank_original = rank_of(*alone, fd.theirs);
                auto board = replace_entry(lb.entries, e.name, e.maps_to);
                fd.rank_replaced_written = rank_of(build_leaderboard(board, ScoringMode::correct, lb.dims, lb.source), e.name);
                for (auto& b : board)
                    if (b.name == e.name) b.cells = ours;
                fd.rank_replaced = rank_of(build_leaderboard(board, ScoringMode::correct, lb.dims, lb.source), e.name);
            }
        }
        out.push_back(std::move(fd));
    }
    return out;
}

std::string fidelity_markdown(const std::vector<Fidelity>& all) {
    std::string o = "# Fidelity of the reimplemented CEC 2022 entries\n\n";
    if (all.empty()) o += "No new entry reimplements a submitted entry.\n";
    const auto digits_text = [](const Fidelity& fd) {
        return fd.digits ? fmt::format("{} significant digits", *fd.digits) : std::string("no fixed number of digits");
    };
    bool placed = false;
    for (const auto& fd : all) placed |= fd.rank_original > 0;
    if (placed) {
        o += "## Each of ours placed in the leaderboard instead of its original\n\n"
             "The 13-entry board (scoring correct) with our entry in place of the submitted one, the other 12 "
             "unchanged: our final errors rounded to the original's printed digits (as `mhbench export "
             "cec2022-competition --digits N` would write them), and as our files print them.\n\n"
             "| ours | instead of | their digits | rank, ours at their digits | rank, ours as written | the original's rank |\n"
             "|---|---|---:|---:|---:|---:|\n";
        for (const auto& fd : all)
            if (fd.rank_original > 0)
                fmt::format_to(std::back_inserter(o), "| {} | {} | {} | {} | {} ({}) | {} |\n", fd.ours, fd.theirs,
                               fd.digits ? std::to_string(*fd.digits) : "-", fd.rank_replaced, fd.rank_replaced_written,
                               fd.written_format, fd.rank_original);
        o += "\n";
    }
    for (const auto& fd : all) {
        fmt::format_to(std::back_inserter(o),
                       "## {} against the submitted {}\n\n"
                       "Final errors thresholded (<= 1e-8 is 0) as the competition scores them; ours rounded to the "
                       "{} that {}'s files print (ours are written {}), so that equal local optima tie as they would "
                       "in files of the same precision (spec 7.10). p: two-sided Wilcoxon rank-sum "
                       "(docs/statistics.md); sign at alpha = {}: + ours lower, - ours higher, = no difference. "
                       "S_F(ours, theirs): the competition's pairwise score of the cell (900 comparisons; 450 = even), "
                       "at their digits and as written.\n\n"
                       "| F | D | mean ours | mean theirs | successes ours | successes theirs | p | sign | S_F(ours, theirs) | S_F as written |\n"
                       "|---|---:|---:|---:|---:|---:|---:|:---:|---:|---:|\n",
                       fd.ours, fd.theirs, digits_text(fd), fd.theirs,
                       fd.written_format.empty() ? std::string("as read") : fd.written_format, fd.alpha);
        int plus = 0, eq = 0, minus = 0;
        double total = 0, total_written = 0;
        for (const auto& c : fd.cells) {
            fmt::format_to(std::back_inserter(o), "| F{} | {} | {:.6g} | {:.6g} | {} | {} | {:.3g} | {} | {:.1f} | {:.1f} |\n",
                           c.function, c.dim, c.mean_ours, c.mean_theirs, c.successes_ours, c.successes_theirs, c.p,
                           c.sign, c.score, c.score_written);
            (c.sign == "+" ? plus : c.sign == "-" ? minus : eq) += 1;
            total += c.score;
            total_written += c.score_written;
        }
        fmt::format_to(std::back_inserter(o),
                       "\n+/=/-: {}/{}/{}; sum of S_F over the {} cells: {:.1f} of {} (even: {}); as written: {:.1f}.\n\n",
                       plus, eq, minus, fd.cells.size(), total, 900 * fd.cells.size(), 450 * fd.cells.size(),
                       total_written);
    }
    return o;
}

nlohmann::json fidelity_json(const std::vector<Fidelity>& all) {
    nlohmann::json j = nlohmann::json::array();
    for (const auto& fd : all) {
        nlohmann::json cells = nlohmann::json::array();
        for (const auto& c : fd.cells)
            cells.push_back({{"function", c.function}, {"dim", c.dim}, {"mean_ours", c.mean_ours},
                             {"mean_theirs", c.mean_theirs}, {"successes_ours", c.successes_ours},
                             {"successes_theirs", c.successes_theirs}, {"p", c.p}, {"sign", c.sign}, {"score", c.score},
                             {"score_written", c.score_written}});
        nlohmann::json x = {{"ours", fd.ours}, {"theirs", fd.theirs}, {"alpha", fd.alpha},
                            {"digits", fd.digits ? nlohmann::json(*fd.digits) : nlohmann::json(nullptr)},
                            {"written_format", fd.written_format}, {"cells", cells}};
        if (fd.rank_original > 0)
            x["placed_instead"] = {{"rank_at_their_digits", fd.rank_replaced},
                                   {"rank_as_written", fd.rank_replaced_written},
                                   {"rank_original", fd.rank_original}};
        j.push_back(x);
    }
    return j;
}

}  // namespace mh::competition
