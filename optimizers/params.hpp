// Optimizer parameters: their declaration (ParamSpec) and a validated set of
// values (Params). Every tunable constant of an optimizer, and every
// alternative reading its spec lists, is a ParamSpec with the spec's default.
#pragma once

#include <map>
#include <string>
#include <string_view>
#include <variant>
#include <vector>

namespace mh {

enum class ParamType { Real, Integer, Boolean, Choice };

struct ParamSpec {
    std::string name;
    ParamType type = ParamType::Real;
    std::string default_value;         // as text: "0.5", "10", "true", "original"
    double min = -1e300;               // Real and Integer: allowed range, inclusive
    double max = 1e300;
    std::vector<std::string> choices;  // Choice: the allowed values
    std::string help;                  // one line

    static ParamSpec real(std::string name, double def, double lo, double hi, std::string help);
    static ParamSpec integer(std::string name, long long def, long long lo, long long hi, std::string help);
    static ParamSpec boolean(std::string name, bool def, std::string help);
    static ParamSpec choice(std::string name, std::string def, std::vector<std::string> choices, std::string help);

    std::string type_name() const;     // "real", "integer", "boolean", "choice"
    std::string range_text() const;    // "[0, 1]", "{original, seed-authors}", ...
};

using ParamValue = std::variant<double, long long, bool, std::string>;

// Values for every declared parameter: defaults, then overrides. Construction
// validates; an unknown name, a value of the wrong type or out of range throws
// std::invalid_argument with a message naming the algorithm and parameter.
class Params {
public:
    Params() = default;
    Params(std::string algorithm, const std::vector<ParamSpec>& specs,
           const std::map<std::string, std::string>& overrides = {});

    double real(std::string_view name) const;
    long long integer(std::string_view name) const;
    bool boolean(std::string_view name) const;
    const std::string& choice(std::string_view name) const;

    // The values as text, in declaration order (for reports).
    const std::vector<std::pair<std::string, std::string>>& as_text() const { return text_; }

private:
    const ParamValue& get(std::string_view name) const;
    std::string algorithm_;
    std::map<std::string, ParamValue, std::less<>> values_;
    std::vector<std::pair<std::string, std::string>> text_;
};

}  // namespace mh
