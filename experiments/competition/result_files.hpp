// The per-run result files of the CEC 2022 competition (spec section 2):
// `<entry>_<F>_<D>.txt`, 17 rows (16 recording points, FEterm) x 30 columns
// (runs). The reader accepts every layout the 13 entries used (spec 2.2-2.3);
// the writer produces the `%16.7e` layout of spec 2.4; the three conversions
// of the organizers' load_data.m (spec 1.5) turn a file into scoring input.
#pragma once

#include <array>
#include <filesystem>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace mh::competition {

// 17 x 30 values, row-major: value(row, run) with row 0..16, run 0..29.
struct ResultMatrix {
    std::array<double, 17 * 30> v{};
    double& at(int row, int run) { return v[static_cast<std::size_t>(row * 30 + run)]; }
    double at(int row, int run) const { return v[static_cast<std::size_t>(row * 30 + run)]; }
};

// (entry, F, D) of a file name `<entry>_<F>_<D>.<ext>`, split from the right
// (spec 2.1: EA4eigN100_10_10_20.txt is EA4eigN100_10, F10, D = 20).
struct ResultFileName {
    std::string entry;
    int function = 0;
    int dim = 0;
};
std::optional<ResultFileName> parse_result_file_name(std::string_view file_name);
std::string result_file_name(std::string_view entry, int function, int dim);  // "<entry>_<F>_<D>.txt"

// Parses the text of a result file; `source` names it in errors. Throws
// std::runtime_error "FILE:LINE: column C: ..." for a token that is no number,
// a row with other than 30 values, other than 17 data rows. Returns the raw
// doubles (inf and nan included; checks of values belong to the callers).
ResultMatrix parse_result_file(std::string_view text, const std::string& source);
ResultMatrix read_result_file(const std::filesystem::path& file);

// The text of spec 2.4: 17 lines of 30 fields "%16.7e" (lossless: "%25.16e"),
// no other separator, each line ending in '\n'. Refuses (std::invalid_argument
// naming `source`, row and run) a non-finite value, a count in row 17 that is
// not an integer in [1, max_fes].
std::string format_result_file(const ResultMatrix& m, long long max_fes, const std::string& source,
                               bool lossless = false);

// The 17 rows of one run (spec 1.6): `trace` the best-so-far error at the 16
// recording points (full precision), `fe_term` the evaluation that first
// reached the threshold (0: not reached). Rows at or after FEterm hold 1e-8,
// row 17 is FEterm or max_fes.
std::array<double, 17> run_column(std::span<const double> trace, std::span<const long long> points,
                                  long long fe_term, long long max_fes);

// Scoring input of one file: the 30 final errors (thresholded) and counts.
struct CellData {
    std::vector<double> error;
    std::vector<double> fes;
};

// The organizers' conversions (spec 1.5): standard (row 16 thresholded, row 17
// as is: also the rule for every new entry, spec 2.5), index (Co-PPSO,
// MTT_SHADE: row 17 is a row index) and ea4eig (row 17 rebuilt from the first
// zero row).
enum class Conversion { standard, index, ea4eig };
Conversion conversion_of(std::string_view submitted_entry);
CellData convert(const ResultMatrix& m, Conversion conversion, long long max_fes);

}  // namespace mh::competition
