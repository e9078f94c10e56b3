// Typed access to JSON input files with error messages naming the file and the
// field path ("report.json: results[3].runs[0].error: expected a number, found a string").
// Used by the report reader and the published-table reader.
#pragma once

#include <filesystem>
#include <map>
#include <string>
#include <string_view>
#include <vector>

#include <nlohmann/json.hpp>

namespace mh::analysis {

// Reads and parses a JSON file. Throws std::runtime_error naming the file when it
// cannot be read, and the file, line and column when the JSON is malformed.
nlohmann::json load_json_file(const std::filesystem::path& file);

// Line numbers of every value of a (valid) JSON text, keyed by the field path
// in the notation of the error messages: "problems[0].dims[1]". line(path)
// falls back to the nearest enclosing field, then to line 1. It refers to
// the text it was built from, which must outlive it.
class JsonLineMap {
public:
    explicit JsonLineMap(const std::string& text) : s_(text) {
        skip_ws();
        if (i_ < s_.size()) value("");
    }
    int line(const std::string& path) const {
        for (std::string p = path;;) {
            if (auto it = lines_.find(p); it != lines_.end()) return it->second;
            if (p.empty()) return 1;
            const auto cut = p.find_last_of(".[");
            p = cut == std::string::npos ? std::string() : p.substr(0, cut);
        }
    }

private:
    void skip_ws() {
        while (i_ < s_.size() && (s_[i_] == ' ' || s_[i_] == '\t' || s_[i_] == '\r' || s_[i_] == '\n')) {
            if (s_[i_] == '\n') ++line_;
            ++i_;
        }
    }
    std::string string() {  // at '"'; returns the raw contents (escapes kept)
        const std::size_t start = ++i_;
        while (i_ < s_.size() && s_[i_] != '"') i_ += s_[i_] == '\\' ? 2 : 1;
        return s_.substr(start, std::min(i_++, s_.size()) - start);
    }
    void value(const std::string& path) {
        lines_.emplace(path, line_);
        if (i_ >= s_.size()) return;
        const char c = s_[i_];
        if (c == '{') {
            ++i_;
            for (;;) {
                skip_ws();
                if (i_ >= s_.size() || s_[i_] == '}') break;
                if (s_[i_] == ',') { ++i_; continue; }
                const int key_line = line_;
                const std::string key = string();
                const std::string child = path.empty() ? key : path + "." + key;
                skip_ws();
                if (i_ < s_.size() && s_[i_] == ':') ++i_;
                skip_ws();
                lines_.emplace(child, key_line);
                value(child);
            }
            ++i_;
        } else if (c == '[') {
            ++i_;
            for (int k = 0;;) {
                skip_ws();
                if (i_ >= s_.size() || s_[i_] == ']') break;
                if (s_[i_] == ',') { ++i_; continue; }
                value(path + "[" + std::to_string(k++) + "]");
            }
            ++i_;
        } else if (c == '"') {
            string();
        } else {
            while (i_ < s_.size() && std::string_view(",]} \t\r\n").find(s_[i_]) == std::string_view::npos) ++i_;
        }
    }

    const std::string& s_;
    std::size_t i_ = 0;
    int line_ = 1;
    std::map<std::string, int> lines_;
};

// A JSON value together with where it came from, for messages.
class JsonField {
public:
    JsonField(const nlohmann::json& value, std::string source, std::string path)
        : value_(&value), source_(std::move(source)), path_(std::move(path)) {}

    const nlohmann::json& value() const { return *value_; }
    const std::string& path() const { return path_; }
    bool has(const std::string& key) const;            // object with that key (null counts as absent)
    JsonField operator[](const std::string& key) const;  // required member
    JsonField operator[](std::size_t index) const;       // element of an array
    std::size_t size() const;                             // array length (throws unless array)

    const nlohmann::json& object() const;  // throws unless an object
    double number() const;                 // throws unless a number
    int integer() const;                   // throws unless an integer that fits in int
    std::string string() const;            // throws unless a string
    std::vector<double> numbers() const;   // array of numbers
    std::vector<std::string> strings() const;

    [[noreturn]] void fail(const std::string& what) const;

private:
    const nlohmann::json* value_;
    std::string source_;
    std::string path_;
};

}  // namespace mh::analysis
