// Numbers in the per-run files of the CEC 2022 competition (spec 2.3): an
// optional sign ('+' accepted), digits with an optional point, an optional
// exponent e/E with a sign and digits; inf / nan in any case. Locale-independent.
#pragma once

#include <optional>
#include <string_view>

namespace mh::competition {

// The value of the whole token, or nullopt if it is not a number of that form.
std::optional<double> parse_number(std::string_view token);

}  // namespace mh::competition
