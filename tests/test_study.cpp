// Study files, normalisation, validation errors, seeds, task selection,
// summary statistics and the run log format.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <set>
#include <string>

#include "experiments/harness/report_writer.hpp"
#include "experiments/harness/runlog.hpp"
#include "experiments/harness/runner.hpp"
#include "experiments/study/seeding.hpp"
#include "experiments/study/study.hpp"
#include "experiments/uav/uav_experiment.hpp"
#include "tests/study_fixtures.hpp"
#include "tests/support/test_problems.hpp"

namespace {

namespace fs = std::filesystem;
using mh::Study;

// Expects `fn` to throw std::invalid_argument whose message contains every one of `parts`.
template <class Fn>
void expect_error(Fn fn, std::initializer_list<std::string> parts) {
    try {
        fn();
        ADD_FAILURE() << "no error; expected one containing '" << *parts.begin() << "'";
    } catch (const std::invalid_argument& e) {
        const std::string m = e.what();
        for (const auto& p : parts) EXPECT_NE(m.find(p), std::string::npos) << "message: " << m << "\nmissing: " << p;
    }
}

const char* kStudy = R"({
  "name": "t",
  "algorithms": [
    {"name": "RandomSearch"},
    {"name": "TestHill", "label": "Hill-small", "params": {"step": 0.01}},
    {"name": "TestHill", "label": "Hill-big", "params": {"step": 0.5, "stop_at": 70}}
  ],
  "problems": [
    {"suite": "testsuite", "functions": "all", "dims": [5, 2, 10]},
    {"suite": "testsuite", "functions": ["F1"], "dims": [2], "bounds": [-5, 5], "label": "{function}-narrow"}
  ],
  "runs": 3, "max_fes": 200, "population": 4, "seed": 7,
  "reference": "Hill-small"
})";

TEST(Seeding, DerivationIsPinned) {
    // Values from an independent implementation of the formula in
    // docs/reproducibility.md (FNV-1a 64 and the SplitMix64 finaliser).
    EXPECT_EQ(mh::fnv1a64("a"), 0xaf63dc4c8601ec8cULL);  // the FNV-1a 64 test vector
    EXPECT_EQ(mh::task_seed(2022, "DCS", "F1", 10, 0), 0x521ec266e0d7c26cULL);
    EXPECT_EQ(mh::task_seed(2022, "DCS", "F1", 10, 29), 0xc68fb96bc8884634ULL);
    EXPECT_EQ(mh::task_seed(1, "RandomSearch", "sphere", 5, 0), 0xa02275743e02b9beULL);
    EXPECT_EQ(mh::task_seed(0, "SiMIDCS", "F12", 20, 7), 0x6f4647c06e4842deULL);
    EXPECT_EQ(mh::seed_to_hex(0x521ec266e0d7c26cULL), "0x521ec266e0d7c26c");
    EXPECT_EQ(mh::seed_to_hex(5), "0x0000000000000005");
    EXPECT_EQ(mh::seed_from_text("0x521ec266e0d7c26c"), 0x521ec266e0d7c26cULL);
    EXPECT_EQ(mh::seed_from_text("18446744073709551615"), ~0ULL);
    EXPECT_THROW(mh::seed_from_text("-1"), std::invalid_argument);
    EXPECT_THROW(mh::seed_from_text("12x"), std::invalid_argument);
    EXPECT_THROW(mh::seed_from_text(" 12"), std::invalid_argument);
    EXPECT_THROW(mh::seed_from_text("0x"), std::invalid_argument);
    EXPECT_THROW(mh::seed_from_text("18446744073709551616"), std::invalid_argument);  // 2^64
}

TEST(Study, ParsesAndNormalises) {
    const Study s = mh::parse_study(kStudy, "t.json");
    ASSERT_EQ(s.algorithms.size(), 3u);
    EXPECT_EQ(s.algorithms[0].label, "RandomSearch");
    EXPECT_EQ(s.algorithms[1].label, "Hill-small");
    EXPECT_EQ(s.algorithms[1].params.at("step"), "0.01");
    EXPECT_EQ(s.algorithms[2].params.at("stop_at"), "70");
    // "all" expands in suite order and skips F3 at D = 10, where it is not defined
    ASSERT_EQ(s.problems.size(), 4u);
    EXPECT_EQ(s.problems[0].id, "testsuite:F1");
    EXPECT_EQ(s.problems[0].dims, (std::vector<int>{2, 5, 10}));
    EXPECT_EQ(s.problems[2].label, "F3");
    EXPECT_EQ(s.problems[2].dims, (std::vector<int>{2, 5}));
    EXPECT_EQ(s.problems[3].label, "F1-narrow");
    ASSERT_TRUE(s.problems[3].bounds);
    EXPECT_EQ(s.problems[3].bounds->first, -5);
    EXPECT_EQ(s.checkpoints, mh::default_checkpoints(200));
    EXPECT_EQ(s.reference, "Hill-small");
    EXPECT_NO_THROW(mh::validate_study(s, {}));

    // The normalised form reads back to the same study.
    const auto j = mh::study_to_json(s);
    EXPECT_EQ(mh::study_to_json(mh::study_from_json(j, "study.json")), j);
    EXPECT_EQ(j["seed"], 7);
    EXPECT_TRUE(j["problems"][0]["bounds"].is_null());
}

TEST(Study, PublishedComparisonsAreReadCheckedAndNotPartOfTheIdentity) {
    auto with = [](const std::string& published) {
        std::string text = kStudy;
        text.insert(text.rfind('}'), ",\n  \"published\": " + published + "\n");
        return text;
    };
    const Study plain = mh::parse_study(kStudy, "t.json");
    EXPECT_TRUE(plain.published.empty());
    const Study one = mh::parse_study(with(R"({"table": "paper/t2.json"})"), "t.json");
    ASSERT_EQ(one.published.size(), 1u);
    EXPECT_EQ(one.published[0], (mh::PublishedRequest{"paper/t2.json", "", 0.01, "comparison"}));
    const Study two = mh::parse_study(
        with(R"([{"table": "a.json"}, {"table": "a.json", "map": "Hill-big=Hill", "alpha": 0.05, "name": "variants"}])"),
        "t.json");
    ASSERT_EQ(two.published.size(), 2u);
    EXPECT_EQ(two.published[1], (mh::PublishedRequest{"a.json", "Hill-big=Hill", 0.05, "variants"}));
    // study.json keeps them; the identity (what a directory's runs belong to) does not
    const auto j = mh::study_to_json(two);
    EXPECT_EQ(mh::study_from_json(j, "study.json").published, two.published);
    EXPECT_EQ(mh::study_identity(two), mh::study_identity(plain));
    EXPECT_NE(j, mh::study_to_json(plain));
    EXPECT_FALSE(mh::study_identity(two).contains("published"));

    auto parse = [&](const std::string& published) {
        const std::string text = with(published);
        return [text] { (void)mh::parse_study(text, "bad.json"); };
    };
    expect_error(parse(R"({"map": "x=y"})"), {"bad.json:", "field 'published.table': missing (required)"});
    expect_error(parse(R"([])"), {"field 'published': expected an object"});
    expect_error(parse(R"({"table": "a.json", "tabel": 1})"), {"published.tabel", "did you mean 'table'?"});
    expect_error(parse(R"({"table": "a.json", "map": "Nobody=X"})"),
                 {"field 'published.map'", "'Nobody' is not an algorithm label of the study"});
    expect_error(parse(R"({"table": "a.json", "map": "Hill-big"})"), {"field 'published.map'", "not of the form ours=theirs"});
    expect_error(parse(R"({"table": "a.json", "alpha": 1.5})"), {"field 'published.alpha': must lie in (0, 1)"});
    expect_error(parse(R"({"table": "a.json", "name": "../x"})"), {"field 'published.name'", "is not a file stem"});
    expect_error(parse(R"({"table": "a.json", "name": "report"})"), {"field 'published.name'", "would overwrite"});
    expect_error(parse(R"([{"table": "a.json"}, {"table": "b.json"}])"),
                 {"field 'published[1].name'", "two comparisons named 'comparison'"});
}

TEST(Study, AlgorithmBudgetOverridesAreCheckedAndNormalised) {
    auto parse = [](const std::string& algo) {
        const std::string text = R"({"algorithms": ["RandomSearch", )" + algo +
                                 R"(], "problems": [{"suite": "testsuite", "functions": ["F1"], "dims": [2]}],
                                 "runs": 1, "max_fes": 200, "population": 4, "seed": 1})";
        return [text] { (void)mh::parse_study(text, "bad.json"); };
    };
    const Study s = mh::parse_study(
        R"({"algorithms": ["RandomSearch", {"name": "RandomSearch", "label": "Long", "max_fes": 1000, "population": 7}],
            "problems": [{"suite": "testsuite", "functions": ["F1"], "dims": [2]}],
            "runs": 1, "max_fes": 200, "population": 4, "seed": 1})",
        "ok.json");
    EXPECT_FALSE(s.algorithms[0].max_fes);
    EXPECT_EQ(s.algorithms[1].max_fes, 1000);
    EXPECT_EQ(s.algorithms[1].checkpoints, mh::default_checkpoints(1000));
    const auto j = mh::study_to_json(s);
    EXPECT_FALSE(j["algorithms"][0].contains("max_fes"));  // no override, no field: identities of older studies hold
    EXPECT_EQ(j["algorithms"][1]["max_fes"], 1000);
    EXPECT_EQ(j["algorithms"][1]["population"], 7);
    EXPECT_EQ(mh::study_to_json(mh::study_from_json(j, "study.json")), j);
    EXPECT_NO_THROW(mh::validate_study(s, {}));
    expect_error(parse(R"({"name": "RandomSearch", "label": "X", "checkpoints": [10]})"),
                 {"field 'algorithms[1].checkpoints'", "need the algorithm's own \"max_fes\""});
    expect_error(parse(R"({"name": "RandomSearch", "label": "X", "max_fes": 50, "checkpoints": [10, 60]})"),
                 {"algorithms[1].checkpoints[1]", "60 is out of range [1, 50]"});
    expect_error(parse(R"({"name": "RandomSearch", "label": "X", "max_fes": 0})"), {"algorithms[1].max_fes"});
    expect_error(parse(R"({"name": "RandomSearch", "label": "X", "budget": 10})"),
                 {"unknown field 'budget'", "max_fes, population, checkpoints"});
    // the population is checked against each algorithm's minimum with its own value
    const Study small = mh::parse_study(
        R"({"algorithms": ["RandomSearch", {"name": "TestHill", "label": "H", "population": 1}],
            "problems": [{"suite": "testsuite", "functions": ["F1"], "dims": [2]}],
            "runs": 1, "max_fes": 200, "population": 4, "seed": 1})",
        "ok.json");
    EXPECT_EQ(mh::population_of(small, small.algorithms[1]), 1);
}

TEST(Study, TasksAreOrderedAndSeededByIdentity) {
    const Study s = mh::parse_study(kStudy, "t.json");
    const auto tasks = mh::expand_tasks(s);
    // (3 + 3 + 2 + 1 problem-dimensions) x 3 algorithms x 3 runs
    ASSERT_EQ(tasks.size(), 9u * 3u * 3u);
    EXPECT_EQ(mh::task_group_key(s, tasks[0]), "RandomSearch/F1/2");
    EXPECT_EQ(tasks[0].run, 0);
    EXPECT_EQ(tasks[2].run, 2);
    EXPECT_EQ(mh::task_group_key(s, tasks[3]), "RandomSearch/F1/5");
    EXPECT_EQ(mh::task_group_key(s, tasks.back()), "Hill-big/F1-narrow/2");
    std::set<std::uint64_t> seeds;
    for (const auto& t : tasks) {
        seeds.insert(t.seed);
        EXPECT_EQ(t.seed, mh::task_seed(7, s.algorithms[static_cast<std::size_t>(t.algorithm)].label,
                                        s.problems[static_cast<std::size_t>(t.problem)].label, t.dim, t.run));
    }
    EXPECT_EQ(seeds.size(), tasks.size());
}

TEST(Study, ErrorsNameFileLineAndField) {
    auto parse = [](const std::string& text) { return [text] { (void)mh::parse_study(text, "bad.json"); }; };
    // unknown field, on line 3
    expect_error(parse("{\n  \"algorithms\": [\"RandomSearch\"],\n  \"runz\": 3\n}"),
                 {"bad.json:3:", "field 'runz'", "unknown field", "did you mean 'runs'?", "allowed: name"});
    // a mistyped field inside an algorithm
    expect_error(parse(R"({"algorithms": [{"name": "RandomSearch",
      "parms": {}}], "problems": [], "runs": 1})"),
                 {"bad.json:2:", "algorithms[0].parms", "unknown field 'parms'", "did you mean 'params'?"});
    expect_error(parse(R"({"algorithms": ["RandomSearch"], "colour": 1})"), {"unknown field 'colour' (allowed: name"});
    // unknown algorithm: the registered names are listed
    expect_error(parse(R"({"algorithms": ["Nope"], "problems": [], "runs": 1})"),
                 {"bad.json:1:", "algorithms[0].name", "unknown algorithm 'Nope'", "RandomSearch", "TestHill"});
    // bad JSON: nlohmann's line and column
    expect_error(parse("{\n  \"runs\": 3,\n  \"max_fes\": ,\n}"), {"bad.json:3:", "malformed JSON"});
    const std::string head =
        R"({"algorithms": ["RandomSearch"], "runs": 2, "max_fes": 100, "population": 5, "seed": 1, )";
    expect_error(parse(head + R"("problems": [{"suite": "nosuch", "functions": ["F1"], "dims": [2]}]})"),
                 {"problems[0].suite", "unknown problem suite 'nosuch'", "testsuite"});
    expect_error(parse(head + R"("problems": [{"suite": "testsuite", "functions": ["F9"], "dims": [2]}]})"),
                 {"problems[0].functions[0]", "no function 'F9'", "F1, F2, F3"});
    // a repeated dimension is refused, not collapsed (issue 15)
    expect_error(parse(head + R"("problems": [{"suite": "testsuite", "functions": ["F1"], "dims": [5, 2, 5]}]})"),
                 {"problems[0].dims[2]", "5 is given twice (entries 0 and 2)"});
    expect_error(parse(head + R"("problems": [{"suite": "testsuite", "functions": ["F1"], "dims": ["2"]}]})"),
                 {"problems[0].dims[0]", "expected an integer"});
    expect_error(parse(head + R"("problems": [{"suite": "testsuite", "functions": ["F1", "F2"], "dims": [2], "label": "x"}]})"),
                 {"problems[0].label", "{function}"});
    expect_error(parse(head + R"("problems": [{"suite": "testsuite", "functions": ["F1"], "dims": [2]},
                                              {"id": "testsuite:F1", "dims": [5]}]})"),
                 {"bad.json:2:", "problems[1]", "label 'F1' is used twice"});
    expect_error(parse(head + R"("problems": [{"id": "testsuite:F1", "dims": [2], "bounds": [5, -5]}]})"),
                 {"problems[0].bounds", "not below"});
    expect_error(parse(head + R"("problems": [{"id": "testsuite:F1", "dims": [2]}], "reference": "DCS"})"),
                 {"field 'reference'", "'DCS' is not an algorithm label", "RandomSearch"});
    expect_error(parse(head + R"("problems": [{"id": "testsuite:F1", "dims": [2]}], "checkpoints": [0, 50]})"),
                 {"checkpoints[0]", "out of range [1, 100]"});
    expect_error(parse(R"({"algorithms": ["RandomSearch"], "problems": [{"id": "testsuite:F1", "dims": [2]}],
                            "runs": 0, "max_fes": 100, "population": 5, "seed": 1})"),
                 {"field 'runs'", "out of range"});
    expect_error(parse(R"({"algorithms": ["RandomSearch"], "problems": [{"id": "testsuite:F1", "dims": [2]}],
                            "runs": 1, "population": 5, "seed": 1})"),
                 {"field 'max_fes'", "missing"});
    expect_error(parse(R"({"algorithms": ["RandomSearch", "RandomSearch"], "problems": [{"id": "testsuite:F1", "dims": [2]}],
                            "runs": 1, "max_fes": 100, "population": 5, "seed": 1})"),
                 {"algorithms[1]", "label 'RandomSearch' is used twice"});
}

TEST(Study, ValidationCatchesBadParametersPopulationAndProblems) {
    const std::string tail = R"(, "runs": 1, "max_fes": 100, "population": 5, "seed": 1})";
    auto study = [&](const std::string& algos, const std::string& problems) {
        return mh::parse_study(R"({"algorithms": )" + algos + R"(, "problems": )" + problems + tail, "v.json");
    };
    const std::string f1 = R"([{"id": "testsuite:F1", "dims": [2]}])";
    expect_error([&] { mh::validate_study(study(R"([{"name": "TestHill", "params": {"step": 2}}])", f1), {}); },
                 {"algorithm 'TestHill'", "parameter 'step'", "out of range"});
    expect_error([&] { mh::validate_study(study(R"([{"name": "TestHill", "params": {"stpe": 0.1}}])", f1), {}); },
                 {"unknown parameter 'stpe'", "step, stop_at"});
    expect_error([&] { mh::validate_study(study(R"([{"name": "RandomSearch", "params": {"x": 1}}])", f1), {}); },
                 {"unknown parameter 'x'", "none"});
    // F3 is not defined at D = 10: named explicitly, it is an error (with "all" it is skipped)
    expect_error([&] { mh::validate_study(study(R"(["RandomSearch"])", R"([{"id": "testsuite:F3", "dims": [2, 10]}])"), {}); },
                 {"problem 'F3'", "D = 10", "defined at D <= 5"});
    // population below the algorithm's minimum
    auto s = study(R"(["TestHill"])", f1);
    s.population = 1;
    expect_error([&] { mh::validate_study(s, {}); }, {"TestHill", "population of at least 2"});
}

TEST(Selection, FiltersAndShardsPartitionTheTasks) {
    EXPECT_TRUE(mh::matches_filter("", "A/F1/10"));
    EXPECT_TRUE(mh::matches_filter("F1/", "A/F1/10"));
    EXPECT_FALSE(mh::matches_filter("F1/", "A/F11/10"));
    EXPECT_TRUE(mh::matches_filter("*/F1?/10", "A/F11/10"));
    EXPECT_FALSE(mh::matches_filter("*/F1?/10", "A/F1/10"));
    EXPECT_TRUE(mh::matches_filter("B/,A/F1/", "A/F1/10"));
    EXPECT_FALSE(mh::matches_filter("B/,C/", "A/F1/10"));

    EXPECT_EQ(mh::parse_shard("2/3").index, 2);
    EXPECT_EQ(mh::parse_shard("2/3").count, 3);
    for (const char* bad : {"3/3", "-1/3", "1", "a/b", "1/0", "1/3x"})
        EXPECT_THROW(mh::parse_shard(bad), std::invalid_argument) << bad;

    const Study s = mh::parse_study(kStudy, "t.json");
    const auto all = mh::expand_tasks(s);
    std::multiset<std::uint64_t> union_seeds;
    for (int k = 0; k < 3; ++k) {
        const auto part = mh::select_tasks(s, {k, 3}, "");
        EXPECT_EQ(part.size(), all.size() / 3);
        for (const auto& t : part) union_seeds.insert(t.seed);
    }
    std::multiset<std::uint64_t> all_seeds;
    for (const auto& t : all) all_seeds.insert(t.seed);
    EXPECT_EQ(union_seeds, all_seeds);
    const auto hill = mh::select_tasks(s, {0, 1}, "Hill-*/F2/*");
    EXPECT_EQ(hill.size(), 2u * 3u * 3u);  // 2 labels x 3 dims x 3 runs
}

TEST(Summary, MatchesHandComputedValues) {
    const std::vector<double> v = {5, 1, 4, 2, 3};
    const auto s = mh::summarise(v);
    EXPECT_EQ(s.n, 5u);
    EXPECT_DOUBLE_EQ(s.mean, 3.0);
    EXPECT_DOUBLE_EQ(s.std, std::sqrt(2.5));
    EXPECT_DOUBLE_EQ(s.median, 3.0);
    EXPECT_EQ(s.min, 1.0);
    EXPECT_EQ(s.max, 5.0);
    // t_{0.975, 4} = 2.7764451051977987
    EXPECT_NEAR(s.ci_high - 3.0, 2.7764451051977987 * std::sqrt(2.5) / std::sqrt(5.0), 1e-12);
    EXPECT_NEAR(3.0 - s.ci_low, 2.7764451051977987 * std::sqrt(2.5) / std::sqrt(5.0), 1e-12);

    const std::vector<double> even = {4, 1, 3, 2};
    EXPECT_DOUBLE_EQ(mh::summarise(even).median, 2.5);
    const std::vector<double> one = {7};
    const auto s1 = mh::summarise(one);
    EXPECT_EQ(s1.std, 0.0);
    EXPECT_EQ(s1.ci_low, 7.0);
    EXPECT_EQ(s1.ci_high, 7.0);
}

mh::RunRecord sample_record(int run) {
    mh::RunRecord r;
    r.algorithm = "A";
    r.optimizer = "RandomSearch";
    r.params["p"] = "0.5";
    r.problem = "F1";
    r.problem_id = "testsuite:F1";
    r.dim = 2;
    r.run = run;
    r.seed = 0xfedcba9876543210ULL;
    r.optimum = 100.0;
    r.best_value = 100.1 + 1e-13 * run;
    r.error = r.best_value - 100.0;
    r.fes = 50;
    r.wall_seconds = 0.25;
    r.best_point = {0.1, 1.0 / 3.0};
    r.trace = {{1, 12.5}, {50, r.error}};
    return r;
}

TEST(RunLog, RoundTripsExactlyAndSurvivesATornTail) {
    const fs::path dir = fs::temp_directory_path() / "mh_test_runlog";
    fs::remove_all(dir);
    fs::create_directories(dir);
    const auto file = dir / "runs.jsonl";
    {
        mh::RunLogWriter w(file);
        w.append(sample_record(0));
        w.append(sample_record(1));
    }
    auto c = mh::read_run_log(file);
    ASSERT_EQ(c.records.size(), 2u);
    EXPECT_FALSE(c.torn_tail);
    EXPECT_EQ(c.records[1].best_value, sample_record(1).best_value);  // bit-exact
    EXPECT_EQ(c.records[1].best_point[1], 1.0 / 3.0);
    EXPECT_EQ(c.records[0].seed, 0xfedcba9876543210ULL);
    EXPECT_EQ(c.records[0].key(), "A/F1/2/0");
    EXPECT_EQ(c.records[0].params.at("p"), "0.5");
    const auto size = fs::file_size(file);

    // A writer killed mid-line leaves a torn tail: ignored on reading, cut on the next append.
    { std::ofstream(file, std::ios::app) << R"({"algorithm":"A","optimizer":"Rand)"; }
    c = mh::read_run_log(file);
    EXPECT_TRUE(c.torn_tail);
    EXPECT_EQ(c.records.size(), 2u);
    EXPECT_EQ(c.valid_bytes, size);
    {
        mh::RunLogWriter w(file);
        w.append(sample_record(2));
    }
    c = mh::read_run_log(file);
    EXPECT_FALSE(c.torn_tail);
    ASSERT_EQ(c.records.size(), 3u);
    EXPECT_EQ(c.records[2].run, 2);

    // A damaged line in the middle is an error naming the file and line.
    std::string text;
    {
        std::ifstream in(file);
        std::string line;
        int k = 0;
        while (std::getline(in, line)) text += (++k == 2 ? std::string("{garbage}") : line) + "\n";
    }
    { std::ofstream(file, std::ios::trunc) << text; }
    try {
        (void)mh::read_run_log(file);
        ADD_FAILURE() << "no error for a damaged line";
    } catch (const std::runtime_error& e) {
        EXPECT_NE(std::string(e.what()).find("runs.jsonl:2:"), std::string::npos) << e.what();
    }
    fs::remove_all(dir);
}

TEST(RunLog, BoxFieldsRoundTripAndOldLogsStillRead) {
    // A run whose final best lies outside the box, with its in-box best.
    auto r = sample_record(0);
    r.best_in_box = false;
    r.in_box_best_value = 2529.284405550618;
    r.in_box_error = 229.28440555061803;
    const auto j = mh::record_to_json(r);
    EXPECT_EQ(j.at("best_in_box"), false);
    const auto back = mh::record_from_json(j);
    ASSERT_TRUE(back.best_in_box.has_value());
    EXPECT_FALSE(*back.best_in_box);
    EXPECT_EQ(back.in_box_best_value, r.in_box_best_value);  // bit-exact
    EXPECT_EQ(back.in_box_error, r.in_box_error);
    // No point inside the box at all: null, read back as NaN.
    r.best_in_box = false;
    r.in_box_best_value = r.in_box_error = std::numeric_limits<double>::quiet_NaN();
    const auto none = mh::record_from_json(mh::record_to_json(r));
    EXPECT_TRUE(std::isnan(none.in_box_best_value));
    EXPECT_TRUE(std::isnan(none.in_box_error));
    // A record of a run log written before the fields existed: none of them
    // is written back, and it reads as "unknown".
    const auto old = sample_record(1);
    const auto jo = mh::record_to_json(old);
    EXPECT_FALSE(jo.contains("best_in_box"));
    EXPECT_FALSE(jo.contains("in_box_error"));
    const auto old_back = mh::record_from_json(jo);
    EXPECT_FALSE(old_back.best_in_box.has_value());
    EXPECT_TRUE(std::isnan(old_back.in_box_error));
    EXPECT_EQ(old_back.best_value, old.best_value);
    // Half of the fields is an error, not a silent default.
    auto half = j;
    half.erase("in_box_error");
    EXPECT_THROW(mh::record_from_json(half), std::invalid_argument);
}

TEST(RunLog, CheckFindsMissingDuplicateConflictingAndForeignRuns) {
    const Study s = mh::parse_study(R"({"algorithms": ["RandomSearch"], "problems": [{"id": "testsuite:F1", "dims": [2]}],
        "runs": 3, "max_fes": 50, "population": 5, "seed": 1, "checkpoints": [1, 50]})", "c.json");
    const auto tasks = mh::expand_tasks(s);
    std::vector<mh::RunRecord> recs;
    for (int r = 0; r < 3; ++r) {
        auto rec = sample_record(r);
        rec.algorithm = "RandomSearch";
        rec.params.clear();
        rec.seed = tasks[static_cast<std::size_t>(r)].seed;
        recs.push_back(rec);
    }
    auto c = mh::check_run_log(s, recs);
    EXPECT_TRUE(c.complete());
    EXPECT_EQ(c.records.size(), 3u);

    auto dup = recs[1];
    dup.wall_seconds = 9;  // timing differs, results agree: a duplicate
    auto conflict = recs[2];
    conflict.best_value += 1;
    auto foreign = recs[0];
    foreign.seed ^= 1;
    auto other = recs[0];
    other.problem = "F2";
    auto params = recs[0];
    params.params["x"] = "1";  // RandomSearch has no parameters in this build
    std::vector<mh::RunRecord> bad = {recs[0], recs[1], dup, conflict, recs[2], foreign, other, params};
    c = mh::check_run_log(s, bad);
    EXPECT_EQ(c.duplicates, std::vector<std::string>{"RandomSearch/F1/2/1"});
    EXPECT_EQ(c.conflicts, std::vector<std::string>{"RandomSearch/F1/2/2"});
    // `other` (problem F2) is no task of this study: a run of an entry removed
    // from a grown study, kept and not reported; the other two have a task's
    // key but another seed or parameters.
    ASSERT_EQ(c.foreign.size(), 2u);
    EXPECT_EQ(c.hidden, 1u);
    EXPECT_NE(c.foreign[1].find("other parameter values"), std::string::npos) << c.foreign[1];
    EXPECT_FALSE(c.complete());
    c = mh::check_run_log(s, {recs[0], recs[2]});
    EXPECT_EQ(c.missing, std::vector<std::string>{"RandomSearch/F1/2/1"});
    EXPECT_THROW((void)mh::build_report(s, c, {}), std::runtime_error);
}

}  // namespace

namespace {

// Every study file shipped under experiments/studies/ parses and validates.
TEST(StudyFiles, AllShippedStudiesAreValid) {
    int n = 0;
    for (const auto& e : std::filesystem::directory_iterator(std::string(mh::test::source_dir()) + "/experiments/studies")) {
        if (e.path().extension() != ".json") continue;
        SCOPED_TRACE(e.path().string());
        if (mh::uav::is_uav_study_file(e.path())) {  // "kind": "uav-...": the UAV experiments' own format
            EXPECT_NO_THROW((void)mh::uav::load_uav_study(e.path()));
            ++n;
            continue;
        }
        EXPECT_NO_THROW({
            const auto s = mh::load_study(e.path());
            mh::validate_study(s, {});
        });
        ++n;
    }
    EXPECT_GE(n, 1);
}

}  // namespace
