// Every error path of the CEC2022 suite and of `mhbench eval` / `check`:
// each must fail with a message naming the file (and line) and what was wrong.
#include <gtest/gtest.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <functional>
#include <sstream>
#include <string>
#include <sys/wait.h>

#include "cec2022/cec2022.hpp"
#include "optimizers/rng.hpp"
#include "experiments/io/point_io.hpp"
#include "experiments/suites/problems.hpp"
#include "tests/support/cec2022_test_data.hpp"
#include "tests/support/mhbench_command.hpp"
#include "tests/support/test_problems.hpp"

namespace {

namespace fs = std::filesystem;
using mh::test::TempDir;

// The message of the exception `fn` throws (and that it throws E).
template <class E> std::string message_of(const std::function<void()>& fn) {
    try {
        fn();
    } catch (const E& e) {
        return e.what();
    } catch (const std::exception& e) {
        ADD_FAILURE() << "wrong exception type: " << e.what();
        return e.what();
    }
    ADD_FAILURE() << "no exception";
    return {};
}

#define EXPECT_CONTAINS(text, part) EXPECT_NE((text).find(part), std::string::npos) << "message: " << (text)

// A copy of the official data to break.
struct DataCopy : TempDir {
    DataCopy() {
        for (const auto& e : fs::directory_iterator(mh::test::cec2022_data_dir())) {
            const auto to = path() / e.path().filename();
            fs::copy_file(e.path(), to);
            // ../shared is read-only; the copies are rewritten by the tests.
            fs::permissions(to, fs::perms::owner_read | fs::perms::owner_write, fs::perm_options::add);
        }
    }
    std::string file(const std::string& name) const { return (path() / name).string(); }
};

std::string read_file(const fs::path& p) {
    std::ifstream in(p, std::ios::binary);
    std::stringstream s;
    s << in.rdbuf();
    return s.str();
}

TEST(Cec2022Errors, DataDirectoryThatDoesNotExist) {
    const auto msg = message_of<std::runtime_error>(
        [] { mh::cec2022::resolve_data_dir(fs::path("/nonexistent/mhbench-cec2022")); });
    EXPECT_CONTAINS(msg, "/nonexistent/mhbench-cec2022");
    EXPECT_CONTAINS(msg, "--data-dir");
    mh::ProblemOptions opt;
    opt.data_dir = "/nonexistent/mhbench-cec2022";
    const auto msg2 = message_of<std::runtime_error>([&] { mh::make_problem("cec2022:F1", 10, opt); });
    EXPECT_CONTAINS(msg2, "/nonexistent/mhbench-cec2022");
}

TEST(Cec2022Errors, LookupOrderOptionThenEnvironment) {
    const char* old = std::getenv("MHBENCH_CEC2022_DATA");
    const std::string saved = old ? old : "";
    ::setenv("MHBENCH_CEC2022_DATA", "/nonexistent/from-env", 1);
    const auto msg = message_of<std::runtime_error>([] { mh::cec2022::resolve_data_dir(); });
    EXPECT_CONTAINS(msg, "/nonexistent/from-env");
    EXPECT_CONTAINS(msg, "MHBENCH_CEC2022_DATA");
    // An explicit directory wins over the environment.
    const auto dir = mh::test::cec2022_data_dir();
    EXPECT_EQ(mh::cec2022::resolve_data_dir(dir), dir);
    TempDir t;
    ::setenv("MHBENCH_CEC2022_DATA", t.path().c_str(), 1);
    EXPECT_EQ(mh::cec2022::resolve_data_dir(), t.path());
    // Without the variable: ${XDG_DATA_HOME}/mhbench/cec2022.
    ::unsetenv("MHBENCH_CEC2022_DATA");
    const char* old_xdg = std::getenv("XDG_DATA_HOME");
    const std::string saved_xdg = old_xdg ? old_xdg : "";
    fs::create_directories(t.path() / "mhbench" / "cec2022");
    ::setenv("XDG_DATA_HOME", t.path().c_str(), 1);
    EXPECT_EQ(mh::cec2022::resolve_data_dir(), t.path() / "mhbench" / "cec2022");
    fs::remove_all(t.path() / "mhbench");
    const auto msg2 = message_of<std::runtime_error>([] { mh::cec2022::resolve_data_dir(); });
    EXPECT_CONTAINS(msg2, (t.path() / "mhbench" / "cec2022").string());
    EXPECT_CONTAINS(msg2, "the installed default");
    if (old_xdg) ::setenv("XDG_DATA_HOME", saved_xdg.c_str(), 1);
    else ::unsetenv("XDG_DATA_HOME");
    if (old) ::setenv("MHBENCH_CEC2022_DATA", saved.c_str(), 1);
    else ::unsetenv("MHBENCH_CEC2022_DATA");
}

TEST(Cec2022Errors, MissingFile) {
    DataCopy d;
    fs::remove(d.path() / "M_4_D10.txt");
    auto msg = message_of<std::runtime_error>([&] { mh::cec2022::make_problem(4, 10, d.path()); });
    EXPECT_CONTAINS(msg, d.file("M_4_D10.txt"));
    EXPECT_CONTAINS(msg, "cannot open");
    fs::remove(d.path() / "shuffle_data_7_D20.txt");
    msg = message_of<std::runtime_error>([&] { mh::cec2022::make_problem(7, 20, d.path()); });
    EXPECT_CONTAINS(msg, d.file("shuffle_data_7_D20.txt"));
    fs::remove(d.path() / "shift_data_11.txt");
    msg = message_of<std::runtime_error>([&] { mh::cec2022::make_problem(11, 2, d.path()); });
    EXPECT_CONTAINS(msg, d.file("shift_data_11.txt"));
}

TEST(Cec2022Errors, ShortFiles) {
    DataCopy d;
    d.write("shift_data_2.txt", "1 2 3 4 5\n");
    auto msg = message_of<std::runtime_error>([&] { mh::cec2022::make_problem(2, 10, d.path()); });
    EXPECT_CONTAINS(msg, d.file("shift_data_2.txt"));
    EXPECT_CONTAINS(msg, "5 numbers on 1 line, expected exactly 1 line of 100 numbers");
    // Every dimension reads the whole official file, which has one size.
    msg = message_of<std::runtime_error>([&] { mh::cec2022::make_problem(2, 2, d.path()); });
    EXPECT_CONTAINS(msg, "5 numbers on 1 line, expected exactly 1 line of 100 numbers");

    // A rotation matrix one number short.
    std::string m = read_file(d.path() / "M_5_D10.txt");
    m = m.substr(0, m.rfind("  "));  // drop the last number
    d.write("M_5_D10.txt", m);
    msg = message_of<std::runtime_error>([&] { mh::cec2022::make_problem(5, 10, d.path()); });
    EXPECT_CONTAINS(msg, d.file("M_5_D10.txt"));
    EXPECT_CONTAINS(msg, "99 numbers on 10 lines, expected exactly 10 lines of 10 numbers");

    // A composition has ten shift vectors, one a line.
    d.write("shift_data_9.txt", read_file(d.path() / "shift_data_1.txt"));  // a single line
    msg = message_of<std::runtime_error>([&] { mh::cec2022::make_problem(9, 10, d.path()); });
    EXPECT_CONTAINS(msg, d.file("shift_data_9.txt"));
    EXPECT_CONTAINS(msg, "100 numbers on 1 line, expected exactly 10 lines of 100 numbers");

    // One line of a composition shift file too short: the line is named.
    std::istringstream rows(read_file(d.path() / "shift_data_10.txt"));
    std::vector<std::string> row;
    for (std::string l; std::getline(rows, l);) row.push_back(l);
    ASSERT_EQ(row.size(), 10u);
    row[1] = row[1].substr(0, row[1].find_last_not_of(" \t\r"));  // ... drop the last number of line 2
    row[1] = row[1].substr(0, row[1].find_last_of(" \t"));
    row[2] += " 1";                                                  // ... and add one to line 3
    std::string shifts;
    for (const auto& l : row) shifts += l + "\n";
    d.write("shift_data_10.txt", shifts);
    msg = message_of<std::runtime_error>([&] { mh::cec2022::make_problem(10, 2, d.path()); });
    EXPECT_CONTAINS(msg, "line 2: 99 numbers, expected exactly 10 lines of 100 numbers");

    // The composition matrices: ten (eight at D = 2) in every official file.
    const std::string m12 = read_file(d.path() / "M_12_D2.txt");
    std::istringstream lines(m12);
    std::string line, five;
    for (int i = 0; i < 10 && std::getline(lines, line); ++i) five += line + "\n";
    d.write("M_12_D2.txt", five);
    msg = message_of<std::runtime_error>([&] { mh::cec2022::make_problem(12, 2, d.path()); });
    EXPECT_CONTAINS(msg, d.file("M_12_D2.txt"));
    EXPECT_CONTAINS(msg, "20 numbers on 10 lines, expected exactly 16 lines of 2 numbers");
}

// Issue 15: a file larger than needed was accepted (its first numbers used):
// a D = 20 matrix copied over the D = 10 one gave a wrong F1 without an error.
TEST(Cec2022Errors, FilesLargerThanTheOfficialSize) {
    DataCopy d;
    fs::copy_file(d.path() / "M_1_D20.txt", d.path() / "M_1_D10.txt", fs::copy_options::overwrite_existing);
    auto msg = message_of<std::runtime_error>([&] { mh::cec2022::make_problem(1, 10, d.path()); });
    EXPECT_CONTAINS(msg, d.file("M_1_D10.txt"));
    EXPECT_CONTAINS(msg, "400 numbers on 20 lines, expected exactly 10 lines of 10 numbers");
    // One number too many at the end of a shuffle, and an extra line of a shift file.
    d.write("shuffle_data_6_D10.txt", read_file(d.path() / "shuffle_data_6_D20.txt"));
    msg = message_of<std::runtime_error>([&] { mh::cec2022::make_problem(6, 10, d.path()); });
    EXPECT_CONTAINS(msg, "20 numbers on 1 line, expected exactly 1 line of 10 numbers");
    d.write("shift_data_4.txt", read_file(d.path() / "shift_data_4.txt") + read_file(d.path() / "shift_data_4.txt"));
    msg = message_of<std::runtime_error>([&] { mh::cec2022::make_problem(4, 2, d.path()); });
    EXPECT_CONTAINS(msg, "200 numbers on 2 lines, expected exactly 1 line of 100 numbers");
    // Blank lines at the end are no data.
    d.write("shift_data_5.txt", read_file(d.path() / "shift_data_5.txt") + "\n \n");
    EXPECT_NO_THROW(mh::cec2022::make_problem(5, 10, d.path()));
}

// The files a function was built from, with the hashes of their bytes: what a
// study records to refuse a resume with other data (Problem::inputs()).
TEST(Cec2022Errors, InputsNameTheFilesAndHashTheirBytes) {
    DataCopy d;
    const auto f9 = mh::cec2022::make_problem(9, 10, d.path());
    ASSERT_EQ(f9->inputs().size(), 2u);
    EXPECT_EQ(f9->inputs()[0].path, d.file("shift_data_9.txt"));
    EXPECT_EQ(f9->inputs()[1].path, d.file("M_9_D10.txt"));
    EXPECT_EQ(f9->inputs()[0].fnv1a64, mh::fnv1a64(read_file(d.path() / "shift_data_9.txt")));
    EXPECT_EQ(mh::cec2022::make_problem(3, 2, d.path())->inputs().size(), 1u);  // F3 reads no matrix
    EXPECT_EQ(mh::cec2022::make_problem(7, 20, d.path())->inputs().size(), 3u);  // shift, matrix, shuffle
    // Another copy of the same bytes: the same hashes; one changed digit: another.
    const auto before = mh::cec2022::make_problem(2, 10, d.path())->inputs();
    std::string text = read_file(d.path() / "shift_data_2.txt");
    const auto digit = text.find_first_of("123456789");
    text[digit] = text[digit] == '9' ? '8' : static_cast<char>(text[digit] + 1);
    d.write("shift_data_2.txt", text);
    const auto after = mh::cec2022::make_problem(2, 10, d.path())->inputs();
    EXPECT_EQ(before[1], after[1]);
    EXPECT_NE(before[0].fnv1a64, after[0].fnv1a64);
}

// A binary token is shown escaped, not echoed raw.
TEST(Cec2022Errors, BinaryBytesAreEscapedInMessages) {
    DataCopy d;
    d.write("shuffle_data_8_D10.txt", std::string("1 2 \x1b[31m\n\x00\xff 4\n", 15));
    const auto msg = message_of<std::runtime_error>([&] { mh::cec2022::make_problem(8, 10, d.path()); });
    EXPECT_CONTAINS(msg, "line 1: '\\x1b[31m' is not a finite number");
    for (char c : msg) EXPECT_FALSE(static_cast<unsigned char>(c) < 0x20) << "raw control byte in: " << msg;
}

TEST(Cec2022Errors, NonNumericText) {
    DataCopy d;
    d.write("M_1_D2.txt", "1 0\n0 abc\n");
    auto msg = message_of<std::runtime_error>([&] { mh::cec2022::make_problem(1, 2, d.path()); });
    EXPECT_CONTAINS(msg, d.file("M_1_D2.txt"));
    EXPECT_CONTAINS(msg, "line 2");
    EXPECT_CONTAINS(msg, "'abc'");
    d.write("shift_data_3.txt", "1.5 2.5x\n");
    msg = message_of<std::runtime_error>([&] { mh::cec2022::make_problem(3, 2, d.path()); });
    EXPECT_CONTAINS(msg, "line 1: '2.5x' is not a finite number");
    d.write("shift_data_4.txt", "1.5 nan\n");
    msg = message_of<std::runtime_error>([&] { mh::cec2022::make_problem(4, 2, d.path()); });
    EXPECT_CONTAINS(msg, "'nan' is not a finite number");
}

TEST(Cec2022Errors, BadShuffle) {
    DataCopy d;
    d.write("shuffle_data_6_D10.txt", "1 2 3 4 5 6 7 8 9 11\n");
    auto msg = message_of<std::runtime_error>([&] { mh::cec2022::make_problem(6, 10, d.path()); });
    EXPECT_CONTAINS(msg, d.file("shuffle_data_6_D10.txt"));
    EXPECT_CONTAINS(msg, "permutation of 1..10");
    d.write("shuffle_data_6_D10.txt", "1 2 3 4 5 6 7 8 9 9\n");
    msg = message_of<std::runtime_error>([&] { mh::cec2022::make_problem(6, 10, d.path()); });
    EXPECT_CONTAINS(msg, "entry 10 is 9");
}

TEST(Cec2022Errors, UndefinedFunctionOrDimension) {
    const auto dir = mh::test::cec2022_data_dir();
    auto msg = message_of<std::invalid_argument>([&] { mh::cec2022::make_problem(13, 10, dir); });
    EXPECT_CONTAINS(msg, "F13");
    msg = message_of<std::invalid_argument>([&] { mh::cec2022::make_problem(0, 10, dir); });
    EXPECT_CONTAINS(msg, "F0");
    msg = message_of<std::invalid_argument>([&] { mh::cec2022::make_problem(1, 5, dir); });
    EXPECT_CONTAINS(msg, "D = 5");
    for (int f : {6, 7, 8}) {
        msg = message_of<std::invalid_argument>([&] { mh::cec2022::make_problem(f, 2, dir); });
        EXPECT_CONTAINS(msg, "F" + std::to_string(f) + " is not defined at D = 2");
    }
    // Through the suite; the dimension check comes before any data lookup.
    mh::ProblemOptions opt;
    opt.data_dir = "/nonexistent";
    msg = message_of<std::invalid_argument>([&] { mh::make_problem("cec2022:F7", 2, opt); });
    EXPECT_CONTAINS(msg, "F7 is not defined at D = 2");
    msg = message_of<std::invalid_argument>([&] { mh::make_problem("cec2022:F13", 10, opt); });
    EXPECT_CONTAINS(msg, "F13");
    msg = message_of<std::invalid_argument>([&] { mh::make_problem("cec2022:F3", 30, opt); });
    EXPECT_CONTAINS(msg, "D = 30");
}

TEST(Cec2022Errors, BadBounds) {
    const auto msg = message_of<std::invalid_argument>(
        [] { mh::cec2022::make_problem(1, 10, mh::test::cec2022_data_dir(), std::pair{5.0, -5.0}); });
    EXPECT_CONTAINS(msg, "bad bounds");
    // Issue 15: a box so wide that upper - lower overflows (uniform samples would be infinite).
    const auto wide = message_of<std::invalid_argument>(
        [] { mh::cec2022::make_problem(1, 10, mh::test::cec2022_data_dir(), std::pair{-1e308, 1e308}); });
    EXPECT_CONTAINS(wide, "wider than a double holds");
    EXPECT_NO_THROW(mh::cec2022::make_problem(1, 10, mh::test::cec2022_data_dir(), std::pair{-8e307, 8e307}));
}

// ---- reading points (mhbench eval) ----

std::vector<double> points(const std::string& text, int dim) {
    std::istringstream in(text);
    return mh::read_points(in, "pts.txt", dim);
}

TEST(PointReader, SpacesCommasAndBlankLines) {
    EXPECT_EQ(points("1 2 3\n4,5,6\n\n 7, 8\t9 \r\n", 3), (std::vector<double>{1, 2, 3, 4, 5, 6, 7, 8, 9}));
    EXPECT_EQ(points("-1e-3 +2.5 3", 3), (std::vector<double>{-1e-3, 2.5, 3}));
    EXPECT_TRUE(points("", 3).empty());
}

TEST(PointReader, BadLinesNameFileAndLine) {
    auto msg = message_of<std::runtime_error>([] { points("1 2 3\n1 2\n", 3); });
    EXPECT_CONTAINS(msg, "pts.txt:2: 2 coordinates, expected 3");
    msg = message_of<std::runtime_error>([] { points("1 2 3\n1 2 3 4\n", 3); });
    EXPECT_CONTAINS(msg, "pts.txt:2: 4 coordinates, expected 3");
    msg = message_of<std::runtime_error>([] { points("1 2 3\n\n1 two 3\n", 3); });
    EXPECT_CONTAINS(msg, "pts.txt:3: coordinate 2 'two' is not a number");
    msg = message_of<std::runtime_error>([] { points("1 nan 3\n", 3); });
    EXPECT_CONTAINS(msg, "pts.txt:1: coordinate 2 is nan");
    msg = message_of<std::runtime_error>([] { points("1 2 -inf\n", 3); });
    EXPECT_CONTAINS(msg, "pts.txt:1: coordinate 3 is -inf");
    msg = message_of<std::runtime_error>([] { points("1 2 1e999\n", 3); });
    EXPECT_CONTAINS(msg, "pts.txt:1: coordinate 3 '1e999' is out of the range");
    msg = message_of<std::runtime_error>([] { points("1 2 3x\n", 3); });
    EXPECT_CONTAINS(msg, "'3x' is not a number");
}

// ---- the mhbench command itself ----

using Run = mh::test::CommandResult;
Run run(const std::string& args) { return mh::test::run_mhbench(args); }

class Command : public ::testing::Test {
protected:
    void SetUp() override {
        if (!fs::exists(std::string(mh::test::binary_dir()) + "/tools/mhbench"))
            GTEST_SKIP() << "build the mhbench target first";
    }
    std::string data = "--data-dir '" + mh::test::cec2022_data_dir().string() + "'";
};

TEST_F(Command, EvalPrintsSeventeenDigits) {
    TempDir t;
    t.write("p.txt", "0 0\n100,100\n");
    const auto r = run("eval --problem cec2022:F2 --dim 2 " + data + " '" + (t.path() / "p.txt").string() + "'");
    EXPECT_EQ(r.status, 0) << r.output;
    // The official values (reference_values.json, F2 at D = 2, kinds zeros and
    // upper_corner), which this implementation reproduces to the last bit.
    EXPECT_EQ(r.output, "439.22394187487726\n10551.825829126536\n");
}

TEST_F(Command, EvalBadLineFailsNamingFileAndLine) {
    TempDir t;
    const auto file = (t.path() / "p.txt").string();
    t.write("p.txt", "0 0\n1 2 3\n");
    auto r = run("eval --problem cec2022:F1 --dim 2 " + data + " '" + file + "'");
    EXPECT_NE(r.status, 0);
    EXPECT_CONTAINS(r.output, file + ":2: 3 coordinates, expected 2");
    EXPECT_EQ(r.output.find("939825"), std::string::npos) << "no values are printed on error";
    t.write("p.txt", "0 x\n");
    r = run("eval --problem cec2022:F1 --dim 2 " + data + " '" + file + "'");
    EXPECT_NE(r.status, 0);
    EXPECT_CONTAINS(r.output, file + ":1: coordinate 2 'x' is not a number");
    r = run("eval --problem cec2022:F1 --dim 2 " + data + " - < /dev/null");
    EXPECT_EQ(r.status, 0);
    r = run("eval --problem cec2022:F1 --dim 2 " + data + " '" + (t.path() / "missing.txt").string() + "'");
    EXPECT_NE(r.status, 0);
    EXPECT_CONTAINS(r.output, "missing.txt: cannot open");
    r = run("eval --problem cec2022:F6 --dim 2 " + data + " - < /dev/null");
    EXPECT_NE(r.status, 0);
    EXPECT_CONTAINS(r.output, "F6 is not defined at D = 2");
    r = run("eval --problem nosuch:F1 --dim 2 - < /dev/null");
    EXPECT_NE(r.status, 0);
    EXPECT_CONTAINS(r.output, "unknown problem suite 'nosuch'");
}

TEST_F(Command, CheckPassesOnTheReferenceAndFailsOnATamperedOne) {
    const auto ref = mh::test::cec2022_reference_file().string();
    auto r = run("check cec2022 --reference '" + ref + "' " + data);
    EXPECT_EQ(r.status, 0) << r.output;
    EXPECT_CONTAINS(r.output, "462/462 points within relative error 1e-10");
    EXPECT_CONTAINS(r.output, "worst relative error");
    TempDir t;
    std::string text = read_file(ref);
    const auto at = text.find("\"f\": 939825.16404895473");
    ASSERT_NE(at, std::string::npos);
    text = text.substr(0, at) + "\"f\": 939825.26404895473" + text.substr(at + 23);
    t.write("ref.json", text);
    r = run("check cec2022 --reference '" + (t.path() / "ref.json").string() + "' " + data);
    EXPECT_NE(r.status, 0);
    EXPECT_CONTAINS(r.output, "461/462 points");
    EXPECT_CONTAINS(r.output, "F1, D = 2, zeros");
    t.write("bad.json", "{\"cases\": [{\"function\": 1, \"dimension\": 2, \"x\": [0], \"f\": 1}]}");
    r = run("check cec2022 --reference '" + (t.path() / "bad.json").string() + "' " + data);
    EXPECT_NE(r.status, 0);
    EXPECT_CONTAINS(r.output, "case 1: \"x\" has 1 coordinates");
    t.write("f13.json", "{\"cases\": [{\"function\": 13, \"dimension\": 2, \"x\": [0, 0], \"f\": 1}]}");
    r = run("check cec2022 --reference '" + (t.path() / "f13.json").string() + "' " + data);
    EXPECT_NE(r.status, 0);
    EXPECT_CONTAINS(r.output, (t.path() / "f13.json").string() + ": case 1: problem 'cec2022:F13'");
    r = run("check cec2022 --reference '" + (t.path() / "none.json").string() + "' " + data);
    EXPECT_NE(r.status, 0);
    EXPECT_CONTAINS(r.output, "none.json: cannot open the file");  // the one JSON reader's message
}

}  // namespace
