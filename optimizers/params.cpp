#include "optimizers/params.hpp"

#include <charconv>
#include <cmath>
#include <stdexcept>

#include <fmt/format.h>
#include <fmt/ranges.h>

namespace mh {

ParamSpec ParamSpec::real(std::string name, double def, double lo, double hi, std::string help) {
    return {std::move(name), ParamType::Real, fmt::format("{}", def), lo, hi, {}, std::move(help)};
}
ParamSpec ParamSpec::integer(std::string name, long long def, long long lo, long long hi, std::string help) {
    return {std::move(name), ParamType::Integer, std::to_string(def), static_cast<double>(lo),
            static_cast<double>(hi), {}, std::move(help)};
}
ParamSpec ParamSpec::boolean(std::string name, bool def, std::string help) {
    return {std::move(name), ParamType::Boolean, def ? "true" : "false", 0, 1, {}, std::move(help)};
}
ParamSpec ParamSpec::choice(std::string name, std::string def, std::vector<std::string> choices, std::string help) {
    return {std::move(name), ParamType::Choice, std::move(def), 0, 0, std::move(choices), std::move(help)};
}

std::string ParamSpec::type_name() const {
    switch (type) {
        case ParamType::Real: return "real";
        case ParamType::Integer: return "integer";
        case ParamType::Boolean: return "boolean";
        case ParamType::Choice: return "choice";
    }
    return "?";
}

std::string ParamSpec::range_text() const {
    switch (type) {
        case ParamType::Real:
        case ParamType::Integer: {
            auto bound = [](double v) { return std::fabs(v) >= 1e300 ? std::string(v < 0 ? "-inf" : "inf") : fmt::format("{}", v); };
            return fmt::format("[{}, {}]", bound(min), bound(max));
        }
        case ParamType::Boolean: return "{true, false}";
        case ParamType::Choice: return fmt::format("{{{}}}", fmt::join(choices, ", "));
    }
    return "";
}

namespace {

ParamValue parse_value(const std::string& algorithm, const ParamSpec& spec, const std::string& text) {
    auto fail = [&](const std::string& why) {
        return std::invalid_argument(fmt::format("{}: parameter '{}' = '{}': {} (allowed: {} {})", algorithm,
                                                 spec.name, text, why, spec.type_name(), spec.range_text()));
    };
    switch (spec.type) {
        case ParamType::Real: {
            double v = 0;
            auto [p, ec] = std::from_chars(text.data(), text.data() + text.size(), v);
            if (ec != std::errc() || p != text.data() + text.size() || !std::isfinite(v)) throw fail("not a finite number");
            if (v < spec.min || v > spec.max) throw fail("out of range");
            return v;
        }
        case ParamType::Integer: {
            long long v = 0;
            auto [p, ec] = std::from_chars(text.data(), text.data() + text.size(), v);
            if (ec != std::errc() || p != text.data() + text.size()) throw fail("not an integer");
            if (static_cast<double>(v) < spec.min || static_cast<double>(v) > spec.max) throw fail("out of range");
            return v;
        }
        case ParamType::Boolean:
            if (text == "true" || text == "1") return true;
            if (text == "false" || text == "0") return false;
            throw fail("not a boolean");
        case ParamType::Choice:
            for (const auto& c : spec.choices)
                if (c == text) return text;
            throw fail("not one of the choices");
    }
    throw fail("unknown type");
}

}  // namespace

Params::Params(std::string algorithm, const std::vector<ParamSpec>& specs,
               const std::map<std::string, std::string>& overrides)
    : algorithm_(std::move(algorithm)) {
    for (const auto& [name, value] : overrides) {
        bool known = false;
        for (const auto& s : specs) known = known || s.name == name;
        if (!known) {
            std::vector<std::string> names;
            for (const auto& s : specs) names.push_back(s.name);
            throw std::invalid_argument(fmt::format("{}: unknown parameter '{}' (parameters: {})", algorithm_, name,
                                                    names.empty() ? std::string("none") : fmt::format("{}", fmt::join(names, ", "))));
        }
    }
    for (const auto& s : specs) {
        auto it = overrides.find(s.name);
        const std::string& text = it == overrides.end() ? s.default_value : it->second;
        values_[s.name] = parse_value(algorithm_, s, text);
        text_.emplace_back(s.name, text);
    }
}

const ParamValue& Params::get(std::string_view name) const {
    auto it = values_.find(name);
    if (it == values_.end())
        throw std::logic_error(fmt::format("{}: parameter '{}' is not declared", algorithm_, name));
    return it->second;
}

double Params::real(std::string_view name) const { return std::get<double>(get(name)); }
long long Params::integer(std::string_view name) const { return std::get<long long>(get(name)); }
bool Params::boolean(std::string_view name) const { return std::get<bool>(get(name)); }
const std::string& Params::choice(std::string_view name) const { return std::get<std::string>(get(name)); }

}  // namespace mh
