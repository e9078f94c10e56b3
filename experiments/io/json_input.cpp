// Typed JSON access with file and field in error messages (see json_input.hpp).
#include "experiments/io/json_input.hpp"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <limits>
#include <sstream>
#include <stdexcept>

#include <fmt/format.h>

namespace mh::analysis {
namespace {

const char* type_name(const nlohmann::json& v) {
    switch (v.type()) {
        case nlohmann::json::value_t::null: return "null";
        case nlohmann::json::value_t::object: return "an object";
        case nlohmann::json::value_t::array: return "an array";
        case nlohmann::json::value_t::string: return "a string";
        case nlohmann::json::value_t::boolean: return "a boolean";
        case nlohmann::json::value_t::number_integer:
        case nlohmann::json::value_t::number_unsigned:
        case nlohmann::json::value_t::number_float: return "a number";
        default: return "an unsupported value";
    }
}

}  // namespace

nlohmann::json load_json_file(const std::filesystem::path& file) {
    std::ifstream in(file, std::ios::binary);
    if (!in) throw std::runtime_error(fmt::format("{}: cannot open the file", file.string()));
    std::ostringstream buffer;
    buffer << in.rdbuf();
    const std::string text = buffer.str();
    try {
        return nlohmann::json::parse(text);
    } catch (const nlohmann::json::parse_error& e) {
        // e.byte is the 1-based position of the offending byte; turn it into line:column.
        const std::size_t end = std::min<std::size_t>(e.byte == 0 ? 0 : e.byte - 1, text.size());
        std::size_t line = 1, column = 1;
        for (std::size_t i = 0; i < end; ++i) {
            if (text[i] == '\n') {
                ++line;
                column = 1;
            } else {
                ++column;
            }
        }
        std::string what = e.what();
        // nlohmann's message starts with "[json.exception.parse_error.101] parse error at line .., column ..: "
        if (const auto colon = what.find(": "); colon != std::string::npos) what = what.substr(colon + 2);
        throw std::runtime_error(fmt::format("{}:{}:{}: malformed JSON: {}", file.string(), line, column, what));
    }
}

bool JsonField::has(const std::string& key) const {
    return value_->is_object() && value_->contains(key) && !(*value_)[key].is_null();
}

JsonField JsonField::operator[](const std::string& key) const {
    const nlohmann::json& o = object();
    const std::string child = path_.empty() ? key : path_ + "." + key;
    const auto it = o.find(key);
    if (it == o.end()) throw std::runtime_error(fmt::format("{}: {}: missing field", source_, child));
    return JsonField(*it, source_, child);
}

JsonField JsonField::operator[](std::size_t index) const {
    if (!value_->is_array()) fail(fmt::format("expected an array, found {}", type_name(*value_)));
    const std::string child = fmt::format("{}[{}]", path_, index);
    if (index >= value_->size()) throw std::runtime_error(fmt::format("{}: {}: missing element", source_, child));
    return JsonField((*value_)[index], source_, child);
}

std::size_t JsonField::size() const {
    if (!value_->is_array()) fail(fmt::format("expected an array, found {}", type_name(*value_)));
    return value_->size();
}

const nlohmann::json& JsonField::object() const {
    if (!value_->is_object()) fail(fmt::format("expected an object, found {}", type_name(*value_)));
    return *value_;
}

double JsonField::number() const {
    if (!value_->is_number()) fail(fmt::format("expected a number, found {}", type_name(*value_)));
    return value_->get<double>();
}

int JsonField::integer() const {
    if (value_->is_number_integer()) {
        const auto v = value_->get<long long>();
        if (v >= std::numeric_limits<int>::min() && v <= std::numeric_limits<int>::max()) return static_cast<int>(v);
        fail("integer out of range");
    }
    if (value_->is_number_float()) {
        const double d = value_->get<double>();
        if (d == static_cast<double>(static_cast<long long>(d)) && std::abs(d) < 2e9) return static_cast<int>(d);
    }
    fail(fmt::format("expected an integer, found {}", value_->is_number() ? "a fraction" : type_name(*value_)));
}

std::string JsonField::string() const {
    if (!value_->is_string()) fail(fmt::format("expected a string, found {}", type_name(*value_)));
    return value_->get<std::string>();
}

std::vector<double> JsonField::numbers() const {
    std::vector<double> out(size());
    for (std::size_t i = 0; i < out.size(); ++i) out[i] = (*this)[i].number();
    return out;
}

std::vector<std::string> JsonField::strings() const {
    std::vector<std::string> out(size());
    for (std::size_t i = 0; i < out.size(); ++i) out[i] = (*this)[i].string();
    return out;
}

void JsonField::fail(const std::string& what) const {
    throw std::runtime_error(fmt::format("{}: {}: {}", source_, path_.empty() ? "(top level)" : path_, what));
}

}  // namespace mh::analysis
