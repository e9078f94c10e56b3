// Where the CEC2022 tests find the official data and the reference values:
// ../shared (mh::test::shared_dir()), else the installed data directory.
#pragma once

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <unistd.h>
#include <vector>

#include <nlohmann/json.hpp>

#include "cec2022/cec2022.hpp"
#include "tests/support/test_problems.hpp"

namespace mh::test {

inline std::filesystem::path cec2022_data_dir() {
    const auto shared = std::filesystem::path(shared_dir()) / "cec2022" / "input_data";
    if (std::filesystem::is_directory(shared)) return shared;
    return cec2022::resolve_data_dir();  // throws, naming where it looked
}

inline std::filesystem::path cec2022_reference_file() {
    return std::filesystem::path(shared_dir()) / "cec2022" / "reference_values.json";
}

struct ReferenceCase {
    int function = 0;
    int dim = 0;
    std::string kind;
    std::vector<double> x;
    double f = 0;
};

inline std::vector<ReferenceCase> cec2022_reference() {
    std::ifstream in(cec2022_reference_file());
    if (!in) throw std::runtime_error("cannot open " + cec2022_reference_file().string());
    const auto j = nlohmann::json::parse(in);
    std::vector<ReferenceCase> out;
    for (const auto& c : j.at("cases"))
        out.push_back({c.at("function").get<int>(), c.at("dimension").get<int>(), c.at("kind").get<std::string>(),
                       c.at("x").get<std::vector<double>>(), c.at("f").get<double>()});
    return out;
}

// A fresh empty directory under the system temporary directory, removed on destruction.
class TempDir {
public:
    TempDir() {
        static int counter = 0;
        path_ = std::filesystem::temp_directory_path() /
                ("mhbench-test-" + std::to_string(::getpid()) + "-" + std::to_string(counter++));
        std::filesystem::remove_all(path_);
        std::filesystem::create_directories(path_);
    }
    ~TempDir() {
        std::error_code ec;
        std::filesystem::remove_all(path_, ec);
    }
    TempDir(const TempDir&) = delete;
    TempDir& operator=(const TempDir&) = delete;
    const std::filesystem::path& path() const { return path_; }
    void write(const std::string& name, const std::string& text) const {
        std::ofstream(path_ / name, std::ios::binary) << text;
    }

private:
    std::filesystem::path path_;
};

// A copy of the official data in a temporary directory with one file changed
// (F2's shift copied over F1's): "other data" for resume and merge tests.
struct OtherCec2022Data : TempDir {
    OtherCec2022Data() {
        namespace fs = std::filesystem;
        for (const auto& e : fs::directory_iterator(cec2022_data_dir())) {
            fs::copy_file(e.path(), path() / e.path().filename());
            fs::permissions(path() / e.path().filename(), fs::perms::owner_write, fs::perm_options::add);
        }
        fs::copy_file(path() / "shift_data_2.txt", path() / "shift_data_1.txt", fs::copy_options::overwrite_existing);
    }
};

}  // namespace mh::test
