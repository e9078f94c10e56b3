// Typed JSON access with file and field in error messages (see json_input.hpp).
#include "experiments/io/json_input.hpp"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <limits>
#include <sstream>
#include <stdexcept>

#include <fmt/format.h>

#include "optimizers/printable.hpp"

namespace mh::analysis {
namespace {

std::string byte_size(std::size_t n) {
    return n >= (std::size_t{1} << 20) ? fmt::format("{} MiB", n >> 20) : fmt::format("{} bytes", n);
}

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

namespace {

// A key's raw text (escapes kept) decoded as JSON does ("\u0061" is "a").
std::string decode_key(std::string_view raw) {
    if (raw.find('\\') == std::string_view::npos) return std::string(raw);
    try {
        std::string quoted;  // (built step by step: GCC 12 warns falsely on '"' + raw + '"')
        quoted.reserve(raw.size() + 2);
        quoted.push_back('"');
        quoted.append(raw);
        quoted.push_back('"');
        return nlohmann::json::parse(quoted).get<std::string>();
    } catch (const nlohmann::json::exception&) {
        return std::string(raw);  // malformed: nlohmann's parse reports it
    }
}

// "line:column" of byte `at` of `text` (1-based).
std::string position(const std::string& text, std::size_t at) {
    std::size_t line = 1, bol = 0;
    for (std::size_t k = 0; k < at && k < text.size(); ++k)
        if (text[k] == '\n') {
            ++line;
            bol = k + 1;
        }
    return fmt::format("{}:{}", line, at - bol + 1);
}

// One pass over the text, iterative (so no depth overflows the stack):
// nesting depth, duplicate keys, numbers out of the range of a double, and
// the line of every field path when `lines` is given. Syntax is nlohmann's
// business: a malformed text ends the scan quietly.
void scan(const std::string& s, const std::string& source, int max_depth, std::map<std::string, int>* lines) {
    struct Frame {
        bool object;
        std::string path;
        std::size_t index = 0;
        std::map<std::string, int> keys;  // key -> its line
        std::string next;                 // object: the path of the value after the key
    };
    std::vector<Frame> stack;
    std::size_t i = 0;
    int line = 1;
    const auto fail = [&](std::size_t at, const std::string& what) {
        throw std::runtime_error(fmt::format("{}:{}: {}", source, position(s, at), what));
    };
    const auto skip_ws = [&] {
        while (i < s.size() && (s[i] == ' ' || s[i] == '\t' || s[i] == '\r' || s[i] == '\n')) {
            if (s[i] == '\n') ++line;
            ++i;
        }
    };
    const auto raw_string = [&]() -> std::string_view {  // at '"'; the contents, escapes kept
        const std::size_t start = ++i;
        while (i < s.size() && s[i] != '"') i += s[i] == '\\' ? 2 : 1;
        const std::size_t end = std::min(i, s.size());
        ++i;
        return std::string_view(s).substr(start, end - start);
    };
    bool after_key = false;  // in an object, between "key": and its value
    for (;;) {
        skip_ws();
        if (i >= s.size()) return;
        const char c = s[i];
        if (!stack.empty() && !after_key) {
            Frame& f = stack.back();
            if (c == ',') {
                ++i;
                continue;
            }
            if (c == (f.object ? '}' : ']')) {
                stack.pop_back();
                ++i;
                if (stack.empty()) return;
                continue;
            }
            if (f.object) {
                if (c != '"') return;
                const int key_line = line;
                const std::size_t at = i;
                const std::string key = decode_key(raw_string());
                if (const auto [it, fresh] = f.keys.emplace(key, key_line); !fresh)
                    fail(at, fmt::format("key \"{}\" is given twice in one object (lines {} and {})", printable(key),
                                         it->second, key_line));
                f.next = f.path.empty() ? key : f.path + "." + key;
                if (lines != nullptr) lines->emplace(f.next, key_line);
                skip_ws();
                if (i >= s.size() || s[i] != ':') return;
                ++i;
                after_key = true;
                continue;
            }
        }
        // a value
        std::string path;
        if (!stack.empty()) path = stack.back().object ? stack.back().next : fmt::format("{}[{}]", stack.back().path, stack.back().index++);
        after_key = false;
        if (lines != nullptr) lines->emplace(path, line);
        if (c == '{' || c == '[') {
            if (static_cast<int>(stack.size()) >= max_depth)
                fail(i, fmt::format("nested deeper than {} levels (no mhbench file nests as deep)", max_depth));
            stack.push_back({c == '{', std::move(path)});
            ++i;
            continue;
        }
        if (c == '"') {
            raw_string();
        } else {
            const std::size_t start = i;
            while (i < s.size() && std::string_view(",]} \t\r\n").find(s[i]) == std::string_view::npos) ++i;
            const std::string token = s.substr(start, i - start);
            if (!token.empty() && (token[0] == '-' || (token[0] >= '0' && token[0] <= '9'))) {
                char* end = nullptr;
                const double v = std::strtod(token.c_str(), &end);
                if (end == token.c_str() + token.size() && std::isinf(v))
                    fail(start, fmt::format("the number {} is out of the range of a double (magnitudes up to 1.8e308)",
                                            printable(token, 40)));
            }
        }
        if (stack.empty()) return;
    }
}

}  // namespace

std::string unknown_field_message(const std::string& key, const std::vector<std::string>& allowed) {
    // Levenshtein distance, for "did you mean" hints.
    const auto distance = [](const std::string& a, const std::string& b) {
        std::vector<std::size_t> row(b.size() + 1);
        for (std::size_t j = 0; j <= b.size(); ++j) row[j] = j;
        for (std::size_t i = 1; i <= a.size(); ++i) {
            std::size_t diag = row[0];
            row[0] = i;
            for (std::size_t j = 1; j <= b.size(); ++j) {
                const std::size_t up = row[j];
                row[j] = std::min({row[j] + 1, row[j - 1] + 1, diag + (a[i - 1] == b[j - 1] ? 0 : 1)});
                diag = up;
            }
        }
        return row[b.size()];
    };
    std::string hint, list;
    for (const auto& a : allowed) {
        if (hint.empty() && distance(key, a) <= 2) hint = fmt::format("did you mean '{}'? ", a);
        list += (list.empty() ? "" : ", ") + a;
    }
    return fmt::format("unknown field '{}' ({}allowed: {})", printable(key), hint, list);
}

int JsonLineMap::line(const std::string& path) const {
    for (std::string p = path;;) {
        if (auto it = lines_.find(p); it != lines_.end()) return it->second;
        if (p.empty()) return 1;
        const auto cut = p.find_last_of(".[");
        p = cut == std::string::npos ? std::string() : p.substr(0, cut);
    }
}

nlohmann::json parse_json(const std::string& text, const std::string& source, const JsonLimits& limits,
                          JsonLineMap* lines) {
    if (text.size() > limits.max_bytes)
        throw std::runtime_error(fmt::format("{}: {} bytes, more than the {} a file of this kind may have", source,
                                             text.size(), byte_size(limits.max_bytes)));
    scan(text, source, limits.max_depth, lines != nullptr ? &lines->lines_ : nullptr);
    try {
        return nlohmann::json::parse(text);
    } catch (const nlohmann::json::parse_error& e) {
        // e.byte is the 1-based position of the offending byte
        std::string what = e.what();
        // nlohmann's message starts with "[json.exception.parse_error.101] parse error at line .., column ..: "
        if (const auto colon = what.find(": "); colon != std::string::npos) what = what.substr(colon + 2);
        throw std::runtime_error(fmt::format("{}:{}: malformed JSON: {}", source,
                                             position(text, e.byte == 0 ? 0 : e.byte - 1), printable(what, 300)));
    } catch (const nlohmann::json::exception& e) {
        throw std::runtime_error(fmt::format("{}: malformed JSON: {}", source, printable(e.what(), 300)));
    }
}

std::string read_input_file(const std::filesystem::path& file, std::size_t max_bytes) {
    std::error_code ec;
    if (std::filesystem::is_directory(file, ec))
        throw std::runtime_error(fmt::format("{}: is a directory, not a file", file.string()));
    std::ifstream in(file, std::ios::binary);
    if (!in) throw std::runtime_error(fmt::format("{}: cannot open the file", file.string()));
    // Read at most max_bytes + 1 (a FIFO or /dev/zero has no size to check first).
    std::string text;
    char buffer[1 << 16];
    while (in.read(buffer, sizeof buffer) || in.gcount() > 0) {
        text.append(buffer, static_cast<std::size_t>(in.gcount()));
        if (text.size() > max_bytes)
            throw std::runtime_error(fmt::format("{}: larger than the {} a file of this kind may have", file.string(),
                                                 byte_size(max_bytes)));
    }
    if (in.bad()) throw std::runtime_error(fmt::format("{}: read error", file.string()));
    return text;
}

nlohmann::json load_json_file(const std::filesystem::path& file, const JsonLimits& limits, JsonLineMap* lines) {
    return parse_json(read_input_file(file, limits.max_bytes), file.string(), limits, lines);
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

void JsonField::only_fields(const std::vector<std::string>& allowed) const {
    for (const auto& [key, v] : object().items())
        if (std::find(allowed.begin(), allowed.end(), key) == allowed.end())
            JsonField(v, source_, path_.empty() ? key : path_ + "." + key).fail(unknown_field_message(key, allowed));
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
