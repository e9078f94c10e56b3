// Reading points for `mhbench eval`: one point a line, `dim` numbers separated
// by spaces, tabs or commas; blank lines are skipped. Streaming: an endless
// input (`yes 1 2 | mhbench eval ...`) is read and evaluated as it comes, in
// memory bounded by the batch size and the longest allowed line.
#pragma once

#include <cstddef>
#include <istream>
#include <string>
#include <vector>

namespace mh {

// The largest --dim `mhbench eval` accepts (as study files do).
inline constexpr int kMaxEvalDim = 1000000;

class PointReader {
public:
    // Throws std::invalid_argument unless 1 <= dim <= kMaxEvalDim.
    PointReader(std::istream& in, std::string source, int dim);

    // Appends up to `max_points` further points to `xs` (row-major) and
    // returns how many; 0 at the end of the input. Returns early, with at
    // least one point, when no more input is waiting (so an interactive
    // input gets its values line by line). Throws std::runtime_error naming
    // the source, the line and the coordinate for a wrong count of
    // coordinates, text that is not a number, NaN or Inf, a number out of
    // the range of a double, or a line longer than any point of `dim`
    // coordinates needs; the text is shown escaped (optimizers/printable.hpp).
    std::size_t read(std::vector<double>& xs, std::size_t max_points);

private:
    bool next_line(std::string& line);

    std::istream& in_;
    std::string source_;
    int dim_;
    std::size_t max_line_;
    long long lineno_ = 0;
};

// Every point of the input, row-major (PointReader::read until the end).
std::vector<double> read_points(std::istream& in, const std::string& source, int dim);

}  // namespace mh
