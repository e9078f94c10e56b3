// Reading points for `mhbench eval`: one point a line, `dim` numbers separated
// by spaces, tabs or commas; blank lines are skipped.
#pragma once

#include <istream>
#include <string>
#include <vector>

namespace mh {

// The points row-major. Throws std::runtime_error naming `source`, the line
// and the coordinate for a wrong count of coordinates, text that is not a
// number, NaN or Inf, or a number out of the range of a double.
std::vector<double> read_points(std::istream& in, const std::string& source, int dim);

}  // namespace mh
