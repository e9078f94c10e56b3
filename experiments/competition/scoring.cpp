#include "experiments/competition/scoring.hpp"

#include <map>
#include <stdexcept>

#include <fmt/format.h>

#include "experiments/study/competition_protocol.hpp"

namespace mh::competition {

ScoringMode parse_scoring_mode(std::string_view text) {
    if (text == "correct") return ScoringMode::correct;
    if (text == "organizers2022") return ScoringMode::organizers2022;
    throw std::invalid_argument(fmt::format("scoring mode '{}': expected correct or organizers2022", text));
}

std::string_view to_string(ScoringMode mode) { return mode == ScoringMode::correct ? "correct" : "organizers2022"; }

std::int64_t pair_half_points(const CellData& a, const CellData& b) {
    std::int64_t s = 0;
    for (std::size_t i = 0; i < a.error.size(); ++i) {
        const double ea = a.error[i], na = a.fes[i];
        for (std::size_t j = 0; j < b.error.size(); ++j) {
            const double eb = b.error[j], nb = b.fes[j];
            if (ea < eb) s += 2;
            else if (ea > eb) continue;
            else if (na < nb) s += 2;
            else if (na > nb) continue;
            else if (na == nb) s += 1;  // a NaN count gives neither side anything (spec 3.4)
        }
    }
    return s;
}

DimensionScores score_dimension(const std::vector<ScoringInput>& entries, int d, ScoringMode mode) {
    const std::size_t n = entries.size();
    DimensionScores s;
    s.half.assign(n, std::vector<std::vector<std::int64_t>>(n, std::vector<std::int64_t>(kFunctions, 0)));
    s.matrix.assign(n, std::vector<std::int64_t>(n, 0));
    s.total.assign(n, 0);
    const auto du = static_cast<std::size_t>(d);
    for (std::size_t a = 0; a < n; ++a)
        for (std::size_t b = a + 1; b < n; ++b)
            for (std::size_t f = 0; f < static_cast<std::size_t>(kFunctions); ++f) {
                const auto& ca = entries[a].cells.at(du).at(f);
                const auto& cb = entries[b].cells.at(du).at(f);
                const auto h = pair_half_points(ca, cb);
                s.half[a][b][f] = h;
                s.half[b][a][f] = 2 * static_cast<std::int64_t>(ca.error.size() * cb.error.size()) - h;
            }
    if (mode == ScoringMode::correct) {
        for (std::size_t a = 0; a < n; ++a)
            for (std::size_t b = 0; b < n; ++b)
                for (auto v : s.half[a][b]) s.matrix[a][b] += v;
    } else {
        // ranking.m keeps pair (k, l) under the variable "S" + dec(k) + dec(l)
        // (1-based), writing (k, l) then (l, k) for k < l; a later write under
        // the same name replaces the earlier one, and cell (k, l) reads its name.
        std::map<std::string, const std::vector<std::int64_t>*> vars;
        const auto name = [](std::size_t k, std::size_t l) { return fmt::format("S{}{}", k + 1, l + 1); };
        for (std::size_t k = 0; k < n; ++k)
            for (std::size_t l = k + 1; l < n; ++l) {
                vars[name(k, l)] = &s.half[k][l];
                vars[name(l, k)] = &s.half[l][k];
            }
        for (std::size_t k = 0; k < n; ++k)
            for (std::size_t l = 0; l < n; ++l)
                if (k != l)
                    for (auto v : *vars.at(name(k, l))) s.matrix[k][l] += v;
    }
    for (std::size_t a = 0; a < n; ++a)
        for (auto v : s.matrix[a]) s.total[a] += v;
    return s;
}

std::vector<int> competition_ranks(const std::vector<double>& values) {
    std::vector<int> r(values.size());
    for (std::size_t i = 0; i < values.size(); ++i) {
        int better = 0;
        for (double v : values)
            if (v > values[i]) ++better;
        r[i] = better + 1;
    }
    return r;
}

}  // namespace mh::competition
