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

// Limits of a JSON input: its size and nesting depth. mhbench's own files
// nest at most 6 levels; a study file or a published table is a few kB.
struct JsonLimits {
    std::size_t max_bytes = std::size_t{1} << 30;  // 1 GiB (reports and run logs of large studies)
    int max_depth = 64;
};
inline constexpr JsonLimits kInputFileLimits{.max_bytes = std::size_t{16} << 20, .max_depth = 64};  // studies, tables

// The line of every value of a JSON text, keyed by the field path in the
// notation of the error messages: "problems[0].dims[1]". line(path) falls
// back to the nearest enclosing field, then to line 1.
class JsonLineMap {
public:
    JsonLineMap() = default;
    int line(const std::string& path) const;

private:
    friend nlohmann::json parse_json(const std::string&, const std::string&, const JsonLimits&, JsonLineMap*);
    std::map<std::string, int> lines_;
};

// The one JSON reader of every input file (studies, study.json, run logs,
// reports, published tables, reference values, UAV files). Refuses, naming
// `source`, the line and the column: a text larger than limits.max_bytes,
// nesting deeper than limits.max_depth, a key given twice in one object
// (naming both lines: JSON readers differ on which one wins), a number out
// of the range of a double, and malformed JSON (nlohmann's message). With
// `lines`, fills the line of every field path. Throws std::runtime_error.
nlohmann::json parse_json(const std::string& text, const std::string& source, const JsonLimits& limits = {},
                          JsonLineMap* lines = nullptr);

// The whole of a file as text, refusing a directory, an unreadable file and
// one over max_bytes (naming the file). Throws std::runtime_error.
std::string read_input_file(const std::filesystem::path& file, std::size_t max_bytes);

// read_input_file + parse_json.
nlohmann::json load_json_file(const std::filesystem::path& file, const JsonLimits& limits = {},
                              JsonLineMap* lines = nullptr);

// The message for a key that is not one of `allowed`: "unknown field 'dimz'
// (did you mean 'dims'? allowed: suite, functions, ...)". Every reader that
// refuses unknown fields (study files, UAV studies, published tables) says it so.
std::string unknown_field_message(const std::string& key, const std::vector<std::string>& allowed);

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
    // Throws unless an object whose keys are all in `allowed` (naming the first other key).
    void only_fields(const std::vector<std::string>& allowed) const;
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
