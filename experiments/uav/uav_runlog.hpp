// The run log of a UAV study (DIR/flights.jsonl) for the runner and merge:
// reading it (complete lines only; a torn last line is cut off the file) and
// appending records (one line each, flushed and fsync'd). The record format
// is flight_to_json / flight_from_json of uav_experiment.hpp.
#pragma once

#include <cstdio>
#include <filesystem>
#include <mutex>
#include <vector>

#include <nlohmann/json.hpp>

#include "experiments/uav/uav_experiment.hpp"

namespace mh::uav {

// The records of `file` (none if it does not exist). Throws std::runtime_error
// for an unparsable line that is not the last.
std::vector<nlohmann::json> read_log(const std::filesystem::path& file);

class LogWriter {
public:
    explicit LogWriter(const std::filesystem::path& file);
    ~LogWriter();
    LogWriter(const LogWriter&) = delete;
    LogWriter& operator=(const LogWriter&) = delete;
    // Thread-safe.
    void append(const nlohmann::json& j);

private:
    std::filesystem::path file_;
    std::FILE* f_ = nullptr;
    std::mutex mutex_;
};

}  // namespace mh::uav
