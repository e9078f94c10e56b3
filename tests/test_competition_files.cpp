// The CEC 2022 competition's per-run files (spec cec2022_competition.md
// sections 1.2, 1.4, 2 and 6.1-6.3): recording points, seeds, the reader over
// all 288 submitted files, the writer's round trip, malformed files, and the
// organizers' load_data conversion reproducing final_errors.json exactly.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "experiments/study/competition_protocol.hpp"
#include "experiments/competition/result_files.hpp"
#include "tests/support/test_problems.hpp"

namespace {

namespace fs = std::filesystem;
namespace c = mh::competition;

fs::path data_dir() { return fs::path(mh::test::shared_dir()) / "cec2022_competition"; }

fs::path run_file(const std::string& entry, int f, int dim) {
    const auto ext = entry == "IUMOEAII" ? ".dat" : ".txt";
    return data_dir() / "runs" / entry / fmt::format("{}_{}_{}{}", entry, f, dim, ext);
}

const nlohmann::json& final_errors() {
    static const nlohmann::json j = [] {
        std::ifstream in(data_dir() / "final_errors.json");
        return nlohmann::json::parse(in);
    }();
    return j;
}

std::string error_of(const std::string& text) {
    try {
        c::parse_result_file(text, "x.txt");
    } catch (const std::runtime_error& e) {
        return e.what();
    }
    return "no error";
}

TEST(CompetitionProtocol, RecordingPointsEqualTheFormula) {
    for (int dim : c::kDims)
        for (int base : {0, 10}) {
            const auto p = c::recording_points(dim, base);
            ASSERT_EQ(p.size(), 16u);
            const double b = base == 0 ? dim : base;
            for (int k = 0; k < 16; ++k) {
                const double exact = std::pow(b, k / 5.0 - 3.0) * static_cast<double>(c::max_fes(dim));
                // Floor of the formula; at the integer points (k = 0, 5, 10, 15) the
                // table holds the exact integer even where pow() is an ulp low.
                const auto floor_v = static_cast<long long>(std::floor(exact));
                const auto round_v = std::llround(exact);
                EXPECT_TRUE(p[static_cast<std::size_t>(k)] == floor_v ||
                            (k % 5 == 0 && p[static_cast<std::size_t>(k)] == round_v))
                    << dim << " " << base << " " << k;
            }
            EXPECT_EQ(p.back(), c::max_fes(dim));
        }
    EXPECT_EQ(c::recording_points(20)[0], 125);
    EXPECT_EQ(c::recording_points(20)[14], 549280);
    EXPECT_EQ(c::recording_points(20, 10)[1], 1584);
    EXPECT_EQ(c::recording_points(10)[1], 316);
    // The organizers' ceiling conversion (spec 1.4).
    const std::vector<long long> ceil10{200,   317,   503,   797,   1262,  2000,  3170,   5024,
                                        7963,  12620, 20000, 31698, 50238, 79622, 126192, 200000};
    for (int j = 1; j <= 16; ++j) EXPECT_EQ(c::organizers_count(j, 200000), ceil10[static_cast<std::size_t>(j - 1)]) << j;
    EXPECT_EQ(c::organizers_count(15, 1000000), 630958);
    EXPECT_EQ(c::organizers_count(17, 200000), 316979);
    EXPECT_THROW(c::recording_points(2), std::invalid_argument);
}

TEST(CompetitionProtocol, SeedsOfTheTable) {
    const auto t = c::read_rand_seeds(fs::path(mh::test::shared_dir()) / "cec2022" / "input_data" / "Rand_Seeds.txt");
    EXPECT_EQ(t[0], 958u);
    EXPECT_EQ(c::competition_seed(t, 10, 1, 1), 128u);
    EXPECT_EQ(c::competition_seed(t, 10, 1, 2), 512u);
    EXPECT_EQ(c::competition_seed(t, 10, 1, 30), 245u);
    EXPECT_EQ(c::competition_seed(t, 10, 2, 1), 523u);
    EXPECT_EQ(c::competition_seed(t, 20, 1, 1), 523u);
    EXPECT_EQ(c::competition_seed(t, 10, 12, 30), 260u);
    EXPECT_EQ(c::competition_seed(t, 20, 6, 15), 591u);
    EXPECT_EQ(c::competition_seed(t, 20, 12, 30), 643u);
    std::set<int> positions;
    int largest = 0;
    for (int dim : c::kDims)
        for (int f = 1; f <= 12; ++f)
            for (int r = 1; r <= 30; ++r) {
                const int i = c::seed_position(dim, f, r);
                positions.insert(i);
                largest = std::max(largest, i);
            }
    EXPECT_EQ(positions.size(), 540u);
    EXPECT_EQ(largest, 720);
    EXPECT_EQ(positions.count(0), 0u);  // 958 is never used
    for (int k = 1; k <= 6; ++k)
        for (int r = 1; r <= 30; ++r) EXPECT_EQ(c::seed_position(20, k, r), c::seed_position(10, 2 * k, r));
}

TEST(CompetitionFiles, FileNamesSplitFromTheRight) {
    const auto n = c::parse_result_file_name("EA4eigN100_10_10_20.txt");
    ASSERT_TRUE(n);
    EXPECT_EQ(n->entry, "EA4eigN100_10");
    EXPECT_EQ(n->function, 10);
    EXPECT_EQ(n->dim, 20);
    EXPECT_EQ(c::parse_result_file_name("NL-SHADE-LBC_3_10.txt")->entry, "NL-SHADE-LBC");
    EXPECT_FALSE(c::parse_result_file_name("DE_05_10.txt"));
    EXPECT_FALSE(c::parse_result_file_name("DE_5.txt"));
    EXPECT_EQ(c::result_file_name("DE", 5, 10), "DE_5_10.txt");
}

TEST(CompetitionFiles, EverySubmittedFileParses) {
    std::size_t values = 0;
    for (const auto& e : c::submitted_entries())
        for (int dim : c::kDims)
            for (int f = 1; f <= 12; ++f) {
                const auto m = c::read_result_file(run_file(std::string(e.name), f, dim));
                values += m.v.size();
            }
    // 288 .txt files (146,880 values) and IUMOEAII's 24 .dat files.
    EXPECT_EQ(values, 146880u + 24u * 510u);
    // Styles: inf, 3-digit exponents, spreadsheet E, shortest round trip.
    EXPECT_TRUE(std::isinf(c::read_result_file(run_file("SPHH_Ensemble", 12, 10)).at(0, 11)));
}

TEST(CompetitionFiles, TokenStyles) {
    std::string row;
    for (int i = 0; i < 30; ++i) row += i % 5 == 0 ? "2.00273e+007\t" : i % 5 == 1 ? "3.15E-05\t" : i % 5 == 2 ? "22615177087.239998\t" : i % 5 == 3 ? "+1,\t" : "inf ";
    std::string text;
    for (int r = 0; r < 17; ++r) text += (r == 3 ? "% a comment\r\n\r\n" : "") + row + "\r\n";
    const auto m = c::parse_result_file(text, "styles.txt");
    EXPECT_EQ(m.at(0, 0), 2.00273e7);
    EXPECT_EQ(m.at(5, 1), 3.15e-5);
    EXPECT_EQ(m.at(16, 2), 22615177087.239998);
    EXPECT_EQ(m.at(16, 3), 1.0);
    EXPECT_TRUE(std::isinf(m.at(16, 4)));
}

TEST(CompetitionFiles, MalformedFilesNameTheLineAndColumn) {
    std::string good_row;
    for (int i = 0; i < 30; ++i) good_row += "   1.0000000e+00";
    std::string text;
    for (int r = 0; r < 17; ++r) text += good_row + "\n";
    EXPECT_EQ(error_of(text), "no error");
    auto bad = text;
    bad.replace(bad.find("1.0000000e+00", 16 * 5), 13, "1.0000000x+00");
    EXPECT_EQ(error_of(bad), "x.txt:1: column 6: '1.0000000x+00' is not a number");
    std::string short_text;
    for (int r = 0; r < 17; ++r) short_text += (r == 2 ? good_row.substr(16) : good_row) + "\n";
    EXPECT_EQ(error_of(short_text), "x.txt:3: row 3 has 29 values, expected 30 (one per run)");
    std::string rows16;
    for (int r = 0; r < 16; ++r) rows16 += good_row + "\n";
    EXPECT_EQ(error_of(rows16), "x.txt:16: 16 data rows, expected 17 (16 recording points and FEterm)");
    EXPECT_EQ(error_of(text + good_row + "\n"), "x.txt:18: an 18th data row (a result file has exactly 17 rows)");
    EXPECT_EQ(error_of(text.substr(0, 16) + "abc" + text.substr(16)), "x.txt:1: column 1: '1.0000000e+00abc' is not a number");
}

TEST(CompetitionFiles, WriterRoundTripAndRefusals) {
    c::ResultMatrix m;
    for (int r = 0; r < 30; ++r) {
        for (int row = 0; row < 16; ++row) m.at(row, r) = std::pow(10.0, 3 - row * 0.7) * (1 + r / 7.0) + 1.0 / 3.0;
        m.at(15, r) = r % 3 == 0 ? 1e-8 : m.at(15, r);
        m.at(16, r) = r % 3 == 0 ? 123457 + r : 1000000;
    }
    const auto text = c::format_result_file(m, 1000000, "t.txt");
    EXPECT_EQ(text.size(), 17u * (30 * 16 + 1));
    EXPECT_EQ(text.substr(0, 16), fmt::format("{:16.7e}", m.at(0, 0)));
    EXPECT_EQ(text.substr(15 * 481 + 0, 16), "   1.0000000e-08");
    const auto back = c::parse_result_file(text, "t.txt");
    for (int row = 0; row < 17; ++row)
        for (int r = 0; r < 30; ++r) {
            const double want = std::stod(fmt::format("{:.7e}", m.at(row, r)));
            EXPECT_EQ(back.at(row, r), want) << row << " " << r;
        }
    EXPECT_EQ(back.at(16, 0), 123457.0);
    EXPECT_EQ(back.at(15, 0), 1e-8);
    EXPECT_EQ(c::thresholded(back.at(15, 0)), 0.0);
    const auto lossless = c::parse_result_file(c::format_result_file(m, 1000000, "t.txt", c::kLosslessDigits), "t.txt");
    EXPECT_EQ(lossless.v, m.v);
    // Other precisions (--digits N): fields of N + 8 characters, the values as
    // printed with N significant digits; the counts of row 17 stay exact.
    for (int digits : {6, 7, 9}) {
        const auto t = c::format_result_file(m, 1000000, "t.txt", digits);
        EXPECT_EQ(t.size(), 17u * (30u * static_cast<std::size_t>(digits + 8) + 1)) << digits;
        const auto b = c::parse_result_file(t, "t.txt");
        for (int row = 0; row < 17; ++row)
            for (int r = 0; r < 30; ++r)
                EXPECT_EQ(b.at(row, r), std::stod(fmt::format("{:.{}e}", m.at(row, r), digits - 1))) << digits;
        EXPECT_EQ(b.at(16, 0), 123457.0);
        EXPECT_EQ(c::digits_of_format(c::number_format_of(digits)), digits);
    }
    EXPECT_EQ(c::format_result_file(m, 1000000, "t.txt", 6).substr(0, 14), fmt::format("{:14.5e}", m.at(0, 0)));
    EXPECT_EQ(c::number_format_of(8), "%16.7e");
    EXPECT_EQ(c::number_format_of(17), "%25.16e");
    EXPECT_EQ(c::number_format_of(6), "%14.5e");
    EXPECT_EQ(c::digits_of_format("%16.7e"), 8);
    EXPECT_EQ(c::digits_of_format("%f"), std::nullopt);
    // F9's in-box floor as the 6-digit entries print it, and at 7 and 8 digits.
    EXPECT_EQ(c::round_to_digits(229.28438000402, 6), 229.284);
    EXPECT_EQ(c::round_to_digits(229.28438000402, 7), 229.2844);
    EXPECT_EQ(c::round_to_digits(229.28438000402, 8), 229.28438);
    EXPECT_EQ(c::round_to_digits(1e-8, 6), 1e-8);
    EXPECT_THROW(c::format_result_file(m, 1000000, "t.txt", 5), std::invalid_argument);
    EXPECT_THROW(c::format_result_file(m, 1000000, "t.txt", 18), std::invalid_argument);
    auto bad = m;
    bad.at(4, 7) = std::nan("");
    EXPECT_THROW(c::format_result_file(bad, 1000000, "t.txt"), std::invalid_argument);
    bad = m;
    bad.at(16, 2) = 1000001;
    try {
        c::format_result_file(bad, 1000000, "t.txt");
        FAIL();
    } catch (const std::invalid_argument& e) {
        EXPECT_STREQ(e.what(), "t.txt: row 17, run 3: 1000001 is no evaluation count in [1, maxFES = 1000000]");
    }
    bad.at(16, 2) = 0;
    EXPECT_THROW(c::format_result_file(bad, 1000000, "t.txt"), std::invalid_argument);
}

TEST(CompetitionFiles, RunColumnFollowsTheCountRule) {
    const auto points = c::recording_points(10);
    std::vector<double> trace(16);
    for (int k = 0; k < 16; ++k) trace[static_cast<std::size_t>(k)] = 100.0 / (k + 1);
    // FEterm 12619 = c_9: rows 10..16 hold 1e-8, row 17 the count.
    auto col = c::run_column(trace, points, 12619, 200000);
    EXPECT_EQ(col[8], trace[8]);
    for (int k = 9; k < 16; ++k) EXPECT_EQ(col[static_cast<std::size_t>(k)], 1e-8) << k;
    EXPECT_EQ(col[16], 12619.0);
    col = c::run_column(trace, points, 12620, 200000);
    EXPECT_EQ(col[9], trace[9]);
    EXPECT_EQ(col[10], 1e-8);
    col = c::run_column(trace, points, 0, 200000);
    EXPECT_EQ(col[15], trace[15]);
    EXPECT_EQ(col[16], 200000.0);
}

// Spec 6.3: the three variants of load_data.m applied to runs/ give
// final_errors.json exactly (all 13 entries, IUMOEAII's .dat included).
TEST(CompetitionFiles, LoadDataReproducesTheScoringInput) {
    std::size_t compared = 0, differences = 0;
    for (const auto& e : c::submitted_entries()) {
        const std::string name(e.name);
        for (int dim : c::kDims)
            for (int f = 1; f <= 12; ++f) {
                const auto m = c::read_result_file(run_file(name, f, dim));
                const auto cell = c::convert(m, c::conversion_of(name), c::max_fes(dim));
                const auto& want = final_errors()["entries"][name][std::to_string(dim)][fmt::format("F{}", f)];
                for (int r = 0; r < 30; ++r) {
                    compared += 2;
                    differences += cell.error[static_cast<std::size_t>(r)] != want["error"][r].get<double>();
                    differences += cell.fes[static_cast<std::size_t>(r)] != want["fes"][r].get<double>();
                }
            }
    }
    EXPECT_EQ(compared, 18720u);
    EXPECT_EQ(differences, 0u);
    const auto count = [](const std::string& entry, int f, int dim, int run) {
        const auto m = c::read_result_file(run_file(entry, f, dim));
        return c::convert(m, c::conversion_of(entry), c::max_fes(dim)).fes[static_cast<std::size_t>(run - 1)];
    };
    EXPECT_EQ(count("Co-PPSO", 1, 10, 1), 50238);
    EXPECT_EQ(count("Co-PPSO", 1, 20, 1), 630958);
    EXPECT_EQ(count("MTT_SHADE", 7, 10, 21), 0);
    EXPECT_EQ(count("EA4eigN100_10", 1, 10, 13), 20000);
    EXPECT_EQ(count("EA4eigN100_10", 1, 20, 1), 158490);
    EXPECT_EQ(count("IMPML-SHADE", 11, 20, 18), 1000001);
}

}  // namespace
