// Typed access to JSON input files with error messages naming the file and the
// field path ("report.json: results[3].runs[0].error: expected a number, found a string").
// Used by the report reader and the published-table reader.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace mh::analysis {

// Reads and parses a JSON file. Throws std::runtime_error naming the file when it
// cannot be read, and the file, line and column when the JSON is malformed.
nlohmann::json load_json_file(const std::filesystem::path& file);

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
