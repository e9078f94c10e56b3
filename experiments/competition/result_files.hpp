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

// Significant digits of the written numbers (spec 2.4): 8 is the default
// "%16.7e", 17 the lossless "%25.16e"; in general "%{d+8}.{d-1}e", fields of
// d + 8 characters (3 blanks before a positive value). kMinDigits keeps every
// evaluation count up to 1,000,000 exact in row 17.
inline constexpr int kDefaultDigits = 8, kLosslessDigits = 17, kMinDigits = 6;
std::string number_format_of(int digits);  // "%16.7e" for 8
// The digits of a side-car's number_format ("%16.7e" -> 8); nullopt if it is
// no such format.
std::optional<int> digits_of_format(std::string_view format);
// The significant digits a submitted entry's files print (spec 2.2): 6
// (NL-SHADE-LBC, NL-SHADE-RSP-MID), 7 (S_LSHADE_DP), 8 (Co-PPSO, EA4eig,
// IUMOEAII, jSObinexpEig, MTT_SHADE), 9 (NLSOMACLP, OMCSOMA); nullopt for the
// mixed styles (IMPML-SHADE, SPHH_Ensemble, ZOCMAES's %f).
std::optional<int> submitted_digits(std::string_view entry);
// v as printed with `digits` significant digits and read back (what a file
// written at that precision holds).
double round_to_digits(double v, int digits);

// The text of spec 2.4: 17 lines of 30 fields of number_format_of(digits),
// no other separator, each line ending in '\n'. Refuses (std::invalid_argument
// naming `source`, row and run) a non-finite value, a count in row 17 that is
// not an integer in [1, max_fes], digits outside [kMinDigits, kLosslessDigits].
std::string format_result_file(const ResultMatrix& m, long long max_fes, const std::string& source,
                               int digits = kDefaultDigits);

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
