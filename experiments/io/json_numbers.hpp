// Doubles into JSON, which has no NaN or infinity. Two conventions, each in
// one place: run logs and reports write a non-finite value as null (read back
// as +infinity or "no value"); statistics and comparisons write it as the
// text "nan", "inf" or "-inf".
#pragma once

#include <cmath>

#include <nlohmann/json.hpp>

namespace mh {

inline nlohmann::json finite_or_null(double v) { return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json(nullptr); }

inline nlohmann::json number_or_text(double v) {
    if (std::isfinite(v)) return v;
    return std::isnan(v) ? "nan" : (v > 0 ? "inf" : "-inf");
}

}  // namespace mh
