// Pieces shared by the UAV figure writers (uav_figures.cpp, uav_figure_inputs.cpp,
// uav_figures_pursuit.cpp): reading the CSV inputs, .dat blocks, script heads.
// Not part of the public interface (uav_figures.hpp).
#pragma once

#include <algorithm>
#include <charconv>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <limits>
#include <string>
#include <string_view>
#include <vector>

#include <fmt/format.h>

#include "experiments/analysis/figures.hpp"
#include "experiments/uav/uav_figures.hpp"

namespace mh::uav::figure_detail {

using analysis::FigureFiles;
using analysis::gp_quote;
namespace fs = std::filesystem;

inline std::string read_text(const fs::path& file) {
    std::ifstream in(file, std::ios::binary);
    if (!in) throw FigureInputError(fmt::format("{}: cannot open the file (needed for the UAV figures)", file.string()));
    return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

inline std::vector<std::string_view> split_csv(std::string_view line) {
    std::vector<std::string_view> out;
    while (true) {
        const std::size_t comma = line.find(',');
        out.push_back(line.substr(0, comma));
        if (comma == std::string_view::npos) break;
        line.remove_prefix(comma + 1);
    }
    return out;
}

// A CSV file read line by line: the header gives the column of each name.
class CsvReader {
public:
    CsvReader(std::string_view content, std::string name) : rest_(content), name_(std::move(name)) {
        if (!next_line()) throw FigureInputError(fmt::format("{}: empty file (no header line)", name_));
        header_.assign(fields_.begin(), fields_.end());
    }
    std::size_t column(const std::string& col) const {
        for (std::size_t i = 0; i < header_.size(); ++i)
            if (header_[i] == col) return i;
        throw FigureInputError(fmt::format("{}:1: the header has no column '{}'", name_, col));
    }
    // The next data line (blank lines are not allowed except at the end).
    bool next() {
        if (!next_line()) return false;
        if (fields_.size() != header_.size())
            throw FigureInputError(fmt::format("{}:{}: {} fields, the header has {}", name_, line_, fields_.size(), header_.size()));
        return true;
    }
    std::string_view text(std::size_t col) const { return fields_[col]; }
    double number(std::size_t col, bool allow_empty = false) const {
        const std::string_view f = fields_[col];
        if (f.empty() && allow_empty) return std::numeric_limits<double>::quiet_NaN();
        double v = 0;
        const auto [ptr, ec] = std::from_chars(f.data(), f.data() + f.size(), v);
        if (f.empty() || ec != std::errc() || ptr != f.data() + f.size() || !std::isfinite(v))
            throw FigureInputError(fmt::format("{}:{}: field '{}': not a finite number: '{}'", name_, line_, header_[col], f));
        return v;
    }
    int integer(std::size_t col) const {
        const std::string_view f = fields_[col];
        int v = 0;
        const auto [ptr, ec] = std::from_chars(f.data(), f.data() + f.size(), v);
        if (f.empty() || ec != std::errc() || ptr != f.data() + f.size())
            throw FigureInputError(fmt::format("{}:{}: field '{}': not an integer: '{}'", name_, line_, header_[col], f));
        return v;
    }
    int line() const { return line_; }
    const std::string& name() const { return name_; }
    std::string where(std::size_t col) const { return fmt::format("{}:{}: field '{}'", name_, line_, header_[col]); }

private:
    bool next_line() {
        while (!rest_.empty()) {
            const std::size_t nl = rest_.find('\n');
            std::string_view l = rest_.substr(0, nl);
            rest_.remove_prefix(nl == std::string_view::npos ? rest_.size() : nl + 1);
            ++line_;
            if (!l.empty() && l.back() == '\r') l.remove_suffix(1);
            if (l.empty()) {
                if (rest_.find_first_not_of("\r\n") == std::string_view::npos) return false;
                throw FigureInputError(fmt::format("{}:{}: blank line inside the table", name_, line_));
            }
            fields_ = split_csv(l);
            return true;
        }
        return false;
    }
    std::string_view rest_;
    std::string name_;
    std::vector<std::string> header_;
    std::vector<std::string_view> fields_;
    int line_ = 0;
};

inline std::string num(double v, int decimals) { return fmt::format("{:.{}f}", v, decimals); }

// The index blocks of a .dat file: blocks are separated by two blank lines,
// the curves inside a block by one.
class DatFile {
public:
    explicit DatFile(std::string head) : text_(std::move(head)) {}
    int add(const std::string& what, const std::vector<std::string>& curves) {
        if (blocks_ > 0) text_ += "\n\n";
        text_ += fmt::format("# index {}: {}\n", blocks_, what);
        for (std::size_t i = 0; i < curves.size(); ++i) {
            if (i > 0) text_ += "\n";
            text_ += curves[i];
        }
        return blocks_++;
    }
    const std::string& text() const { return text_; }

private:
    std::string text_;
    int blocks_ = 0;
};

inline std::string script_head(const std::string& name, const std::string& what, bool svg) {
    return fmt::format(
        "# mhbench UAV figure: {}\n"
        "# Regenerate from this directory: gnuplot {}.gp   (writes {}.png{})\n"
        "reset  # (several scripts may run in one gnuplot)\n"
        "if (!exists(\"outbase\")) outbase = {}\n"
        "set datafile missing '?'\n",
        what, name, name, svg ? fmt::format(" and {}.svg", name) : std::string(), gp_quote(name));
}

inline long long numeric_id(const std::string& id) {
    long long v = 0;
    const auto [ptr, ec] = std::from_chars(id.data(), id.data() + id.size(), v);
    return (ec == std::errc() && ptr == id.data() + id.size()) ? v : std::numeric_limits<long long>::max();
}

inline std::vector<const Track*> planned_of(const TrajectoryData& d, const std::string& alg) {
    std::vector<const Track*> out;
    for (const auto& t : d.tracks)
        if (t.planned && t.algorithm == alg) out.push_back(&t);
    std::stable_sort(out.begin(), out.end(), [](const Track* a, const Track* b) { return numeric_id(a->uav_id) < numeric_id(b->uav_id); });
    return out;
}
// One path as a .dat curve: x, y and a colour column.
inline std::string path_curve_xy(const Track& t, int colour_column) {
    std::string s;
    for (const auto& p : t.points) s += fmt::format("{} {} {}\n", num(p.x, 1), num(p.y, 1), colour_column);
    return s;
}

// The pursuit figures (Fig. 31 and the minimum pairwise distance).
FigureFiles pursuit_top(const TrajectoryData& data, const std::string& alg);
FigureFiles pursuit_min_distance(const std::vector<MinDistanceRow>& rows, const std::vector<std::string>& algs);

}  // namespace mh::uav::figure_detail
