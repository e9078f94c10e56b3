// Terrain files (../shared/specs/uav.md section 1.3, 9.1 "File I/O"): both
// formats round-trip bit-exactly, and every malformed case is rejected with a
// message naming the file and the line and field (text) or field (binary).
#include <gtest/gtest.h>

#include <bit>
#include <cstring>
#include <limits>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>

#include "optimizers/rng.hpp"
#include "planning/terrain_io.hpp"

namespace {

using namespace mh::uav;
namespace fs = std::filesystem;

class TerrainIo : public ::testing::Test {
protected:
    void SetUp() override {
        dir_ = fs::temp_directory_path() /
               ("mhbench_uav_io_" + std::to_string(::testing::UnitTest::GetInstance()->random_seed()) + "_" +
                ::testing::UnitTest::GetInstance()->current_test_info()->name());
        fs::create_directories(dir_);
    }
    void TearDown() override { fs::remove_all(dir_); }
    fs::path file(const std::string& name) const { return dir_ / name; }
    fs::path write(const std::string& name, const std::string& content) const {
        std::ofstream(file(name), std::ios::binary) << content;
        return file(name);
    }
    static Dgm random_grid(int nx, int ny, std::uint64_t seed) {
        Dgm d(nx, ny);
        mh::Rng rng(seed);
        for (auto& v : d.values()) v = rng.uniform(-1000, 1000) * std::pow(10.0, rng.uniform(-8, 8));
        d.at(1, 1) = 0.1;
        d.at(2, 3) = -0.0;
        return d;
    }
    // The message of the DgmFileError thrown by reading `f`, "" if none.
    static std::string error_of(const fs::path& f) {
        try {
            read_dgm(f);
        } catch (const DgmFileError& e) {
            return e.what();
        }
        return "";
    }
    fs::path dir_;
};

void expect_bits_equal(const Dgm& a, const Dgm& b) {
    ASSERT_EQ(a.nx(), b.nx());
    ASSERT_EQ(a.ny(), b.ny());
    for (std::size_t k = 0; k < a.values().size(); ++k)
        EXPECT_EQ(std::bit_cast<std::uint64_t>(a.values()[k]), std::bit_cast<std::uint64_t>(b.values()[k])) << k;
}

TEST_F(TerrainIo, RoundTripBothFormatsBitExact) {
    const Dgm d = random_grid(7, 5, 3);
    write_dgm(d, file("t.csv"));
    write_dgm(d, file("t.dgm"));
    write_dgm_text(d, file("t.txt"));
    expect_bits_equal(read_dgm(file("t.csv")), d);
    expect_bits_equal(read_dgm(file("t.dgm")), d);
    expect_bits_equal(read_dgm_text(file("t.txt")), d);
    expect_bits_equal(read_dgm_binary(file("t.dgm")), d);
    // Orientation: 7 data lines (rows are x) of 5 values.
    std::ifstream in(file("t.csv"));
    std::string line;
    int lines = 0;
    while (std::getline(in, line)) ++lines;
    EXPECT_EQ(lines, 7);
    // Binary layout: header then x-major float64.
    const std::string b = format_dgm_binary(d);
    ASSERT_EQ(b.size(), 24u + 35u * 8u);
    EXPECT_EQ(b.substr(0, 4), "DGM1");
    EXPECT_EQ(static_cast<unsigned char>(b[4]), 7);
    EXPECT_EQ(static_cast<unsigned char>(b[8]), 5);
    EXPECT_EQ(static_cast<unsigned char>(b[12]), 2);
    double v;
    std::memcpy(&v, b.data() + 24 + 8 * (1 * 5 + 2), 8);  // H(2, 3)
    EXPECT_EQ(std::bit_cast<std::uint64_t>(v), std::bit_cast<std::uint64_t>(d.at(2, 3)));
}

TEST_F(TerrainIo, Float32BinaryRoundsTheValues) {
    Dgm d(2, 3);
    d.at(1, 1) = 0.1;
    d.at(2, 3) = 250.5;
    write_dgm_binary(d, file("f.dgm"), DgmValueType::Float32);
    const Dgm r = read_dgm(file("f.dgm"));
    EXPECT_EQ(r.at(1, 1), static_cast<double>(0.1f));
    EXPECT_EQ(r.at(2, 3), 250.5);
    Dgm big(1, 1, 1e300);
    EXPECT_THROW(format_dgm_binary(big, DgmValueType::Float32), DgmFileError);
}

TEST_F(TerrainIo, TextSeparatorsCommentsAndBlankLines) {
    const auto f = write("a.txt", "# a comment\n\n1, 2 ,3\n  # indented comment\n4\t5  6\r\n7,8,\t9\n\n");
    const Dgm d = read_dgm(f);
    ASSERT_EQ(d.nx(), 3);
    ASSERT_EQ(d.ny(), 3);
    EXPECT_EQ(d.at(1, 3), 3);
    EXPECT_EQ(d.at(2, 1), 4);
    EXPECT_EQ(d.at(3, 3), 9);
    const Dgm e = read_dgm(write("b.csv", "-1.5e2,+3,.25"));  // no final newline
    EXPECT_EQ(e.at(1, 1), -150);
    EXPECT_EQ(e.at(1, 2), 3);
    EXPECT_EQ(e.at(1, 3), 0.25);
}

TEST_F(TerrainIo, TextErrorsNameFileLineAndField) {
    auto expect_error = [&](const std::string& name, const std::string& content, std::vector<std::string> parts) {
        const auto f = write(name, content);
        const std::string msg = error_of(f);
        ASSERT_FALSE(msg.empty()) << content;
        EXPECT_NE(msg.find(f.string()), std::string::npos) << msg;
        for (const auto& p : parts) EXPECT_NE(msg.find(p), std::string::npos) << "'" << p << "' not in: " << msg;
    };
    expect_error("ragged.csv", "1,2,3\n4,5\n", {":2:", "2 fields", "expected 3", "line 1", "ragged"});
    expect_error("ragged2.csv", "# c\n1 2\n\n3 4 5\n", {":4:", "3 fields", "expected 2", "line 2"});
    expect_error("word.csv", "1,2\n3,abc\n", {":2:", "field 2", "'abc'", "not a number"});
    expect_error("junk.csv", "1,2x\n", {":1:", "field 2", "'2x'"});
    expect_error("nan.csv", "1,nan\n", {":1:", "field 2", "not finite"});
    expect_error("inf.csv", "inf,1\n", {":1:", "field 1", "not finite"});
    expect_error("huge.csv", "1e999,1\n", {":1:", "field 1", "out of the range"});
    expect_error("empty-field.csv", "1,,2\n", {":1:", "field 2", "empty field"});
    expect_error("lead.csv", ",1\n", {":1:", "field 1", "empty field"});
    expect_error("trail.csv", "1,2,\n", {":1:", "field 3", "empty field"});
    expect_error("nothing.csv", "# only a comment\n\n", {"no data"});
    EXPECT_THROW(read_dgm(file("missing.csv")), DgmFileError);
}

TEST_F(TerrainIo, BinaryErrorsNameTheField) {
    const Dgm d = random_grid(3, 4, 9);
    const std::string good = format_dgm_binary(d);
    auto expect_error = [&](const std::string& name, const std::string& bytes, std::vector<std::string> parts) {
        const auto f = write(name, bytes);
        const std::string msg = error_of(f);
        ASSERT_FALSE(msg.empty()) << name;
        EXPECT_NE(msg.find(f.string()), std::string::npos) << msg;
        for (const auto& p : parts) EXPECT_NE(msg.find(p), std::string::npos) << "'" << p << "' not in: " << msg;
    };
    std::string bad = good;
    bad[3] = '2';
    expect_error("magic.dgm", bad, {"magic", "DGM1"});
    expect_error("empty.dgm", "", {"magic"});
    expect_error("header.dgm", good.substr(0, 20), {"truncated header"});
    expect_error("data.dgm", good.substr(0, good.size() - 1), {"truncated data", "96 bytes", "found 95"});
    expect_error("trailing.dgm", good + "x", {"trailing"});
    bad = good;
    bad[12] = 3;
    expect_error("type.dgm", bad, {"value type", "3"});
    bad = good;
    bad[4] = 0;
    expect_error("nx.dgm", bad, {"n_x", "0"});
    bad = good;
    bad[8] = 0;
    expect_error("ny.dgm", bad, {"n_y"});
    bad = good;
    const double two = 2.0;
    std::memcpy(bad.data() + 16, &two, 8);
    expect_error("cell.dgm", bad, {"cell size", "2", "must be 1"});
    bad = good;
    const double inf = std::numeric_limits<double>::infinity();
    std::memcpy(bad.data() + 24 + 8 * (1 * 4 + 3), &inf, 8);  // H(2, 4)
    expect_error("value.dgm", bad, {"cell (2, 4)", "not finite", "offset 80"});
    // A text file that happens to be named .dgm is read as binary: bad magic.
    expect_error("text.dgm", "1,2\n3,4\n", {"magic"});
}

}  // namespace
