// The UAV experiments (../shared/specs/uav.md sections 6-8): metrics with the
// toy example of section 9.1, the straight-line bounds of 6.6, the
// equivalence of independent and joint test-UAV runs (6.2), a reduced
// scenario experiment (see also test_pscm_smoke.cpp), identical outputs for 1 and 2 threads, resume from a
// torn run log, study-file errors, and the pursuit's pass criteria (7).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>

#include <unistd.h>

#include <fmt/format.h>

#include "experiments/uav/uav_experiment.hpp"
#include "experiments/uav/uav_report.hpp"
#include "optimizers/rng.hpp"
#include "tests/support/test_problems.hpp"

namespace mh::uav {
namespace {

namespace fs = std::filesystem;

std::string slurp(const fs::path& f) {
    std::ifstream in(f, std::ios::binary);
    std::stringstream ss;
    ss << in.rdbuf();
    return ss.str();
}

fs::path temp_dir(const std::string& name) {
    const fs::path d = fs::temp_directory_path() / ("mh_test_pscm_" + name + "_" + std::to_string(::getpid()));
    fs::remove_all(d);
    return d;
}

UavStudy small_study(int per_mission = 1) {
    return uav_study_from_json({{"kind", "uav-scenario"},
                                {"name", "small"},
                                {"scenario", "scenario1"},
                                {"algorithms", {"SiMIDCS", "RandomSearch"}},
                                {"uavs_per_mission", per_mission}},
                               "test");
}

// Every output file except the timing and the run log (whose line order follows completion).
void expect_same_outputs(const fs::path& a, const fs::path& b) {
    int n = 0;
    for (const auto& e : fs::directory_iterator(a)) {
        const auto name = e.path().filename().string();
        if (name == "timing.json" || name == "flights.jsonl") continue;
        ASSERT_TRUE(fs::exists(b / name)) << name;
        EXPECT_EQ(slurp(e.path()), slurp(b / name)) << name;
        ++n;
    }
    EXPECT_GE(n, 6);
}

TEST(UavMetrics, ToyExample) {
    const std::vector<std::vector<Vec3>> paths = {
        {{0, 0, 0}, {10, 0, 0}, {20, 0, 0}},
        {{0, 0, 0}, {10, 3, 0}, {20, 3, 0}, {25, 3, 0}},
        {{0, 0, 0}, {10, -3, 0}, {20, 0, 0}},
    };
    const PathMetrics m = path_metrics(paths);
    EXPECT_EQ(m.pn, 7);
    EXPECT_NEAR(m.length, 66.320919527, 1e-8);
    EXPECT_NEAR(m.deviation, 13.887301263, 1e-8);
    ASSERT_EQ(m.mean_path.size(), 4u);
    EXPECT_NEAR(m.mean_path[2].x, 20, 1e-12);
    EXPECT_NEAR(m.mean_path[2].y, 1, 1e-12);
    EXPECT_NEAR(m.mean_path[3].x, 65.0 / 3.0, 1e-12);
    EXPECT_NEAR(m.mean_path[3].y, 1, 1e-12);
}

TEST(UavMetrics, StraightLineBounds) {
    // Section 6.6: per UAV n_min and L_min.
    const auto s1 = missions(ScenarioId::Field);
    const auto s2 = missions(ScenarioId::Urban);
    const long long n1[4] = {45, 45, 42, 51}, n2[4] = {96, 92, 101, 102};
    const double l2x30[4] = {28669.8, 27358.6, 30072.7, 30586.9};
    for (int i = 0; i < 4; ++i) {
        const LowerBound b1 = straight_line_bound(s1[i].start, s1[i].end, 10, 10);
        const LowerBound b2 = straight_line_bound(s2[i].start, s2[i].end, 10, 10);
        EXPECT_EQ(b1.n_min, n1[i]);
        EXPECT_EQ(b2.n_min, n2[i]);
        EXPECT_NEAR(30 * b2.l_min, l2x30[i], 0.06);
        EXPECT_EQ(b1.n_r0 * 30, (n1[i] + 1) * 30);  // 1380, 1380, 1290, 1560
    }
}

TEST(UavExperiment, BaseSeedAndIds) {
    // FNV-1a 64 of the seed string
    EXPECT_EQ(uav_base_seed("SiMIDCS", "scenario1", 0), 0x6c5b276f1102dc96ULL);  // FNV-1a 64, computed independently
    EXPECT_EQ(fnv1a64(""), 0xCBF29CE484222325ULL);
    UavStudy s = small_study(2);
    EXPECT_EQ(test_uav_ids(s), (std::vector<int>{1, 2, 3, 4, 5, 6, 7, 8}));
    s.missions = {3};
    s.uavs_per_mission = 3;
    EXPECT_EQ(test_uav_ids(s), (std::vector<int>{3, 7, 11}));
}

TEST(UavExperiment, IndependentEqualsJoint) {
    // Spec 6.2 / 9.3-4: mission 1 test UAVs 1 and 5 jointly, then each alone with the interference UAVs.
    const World w = build_world(ScenarioId::Field);
    const auto inter = interference_agents(w);
    PscmOptions o;
    o.optimizer = "SiMIDCS";
    o.base_seed = uav_base_seed("SiMIDCS", "scenario1", 0);
    o.cost = w.params.cost;
    const FlightResult alone1 = run_test_uav(w, inter, o, 1);
    const FlightResult alone5 = run_test_uav(w, inter, o, 5);
    const Mission m1 = missions(ScenarioId::Field)[0];
    auto agent = [&](int id) {
        PlannedAgent a;
        a.id = id;
        a.label = "T." + std::to_string(id);
        a.mission = 1;
        a.group = "test";
        a.sees = {"interference"};
        a.radius = w.params.radius;
        a.start = m1.start;
        a.target = m1.end;
        a.target_radius = w.params.target_radius;
        a.time_limit = w.params.time_limit;
        return a;
    };
    const SimulationResult joint = Pscm(w, o).run(inter, {agent(1), agent(5)});
    for (const auto& [alone, joined] : {std::pair{&alone1, &joint.planned[0]}, std::pair{&alone5, &joint.planned[1]}}) {
        ASSERT_EQ(alone->waypoints.size(), joined->waypoints.size());
        for (std::size_t k = 0; k < alone->waypoints.size(); ++k) EXPECT_TRUE(alone->waypoints[k] == joined->waypoints[k]);
        EXPECT_EQ(alone->status, joined->status);
        EXPECT_EQ(alone->length, joined->length);
    }
    // the two test UAVs fly different paths (different streams) from the same start
    EXPECT_FALSE(alone1.waypoints[1] == alone5.waypoints[1]);
    EXPECT_EQ(alone1.status, Status::Reached);
}

TEST(UavExperiment, ThreadCountsGiveIdenticalOutputs) {
    const UavStudy s = small_study(1);
    const fs::path a = temp_dir("t1"), b = temp_dir("t2");
    const auto ra = run_uav_study(s, {.out = a, .threads = 1, .progress = false});
    const auto rb = run_uav_study(s, {.out = b, .threads = 2, .progress = false});
    EXPECT_EQ(ra.flights_total, 8);
    EXPECT_EQ(ra.flights_run, 8);
    EXPECT_EQ(rb.flights_run, 8);
    expect_same_outputs(a, b);
    // the outputs are there and hold every flight
    const std::string summary = slurp(a / "uav_summary.csv");
    EXPECT_EQ(std::count(summary.begin(), summary.end(), '\n'), 9);
    const std::string metrics = slurp(a / "mission_metrics.csv");
    EXPECT_NE(metrics.find("scenario1,SiMIDCS,all,4,"), std::string::npos);
    EXPECT_TRUE(fs::exists(a / "tables.md"));
    EXPECT_TRUE(fs::exists(a / "trajectories.csv"));
    EXPECT_TRUE(fs::exists(a / "mean_paths.csv"));
    EXPECT_TRUE(fs::exists(a / "manifest.json"));

    // Resume: keep 3 complete lines and a torn fourth; the rerun runs the other 5 and gives the same outputs.
    const fs::path c = temp_dir("resume");
    fs::create_directories(c);
    fs::copy_file(a / "uav_study.json", c / "uav_study.json");
    std::istringstream log(slurp(a / "flights.jsonl"));
    std::string line, kept;
    for (int k = 0; k < 4 && std::getline(log, line); ++k) kept += k < 3 ? line + "\n" : line.substr(0, line.size() / 2);
    {
        std::ofstream out(c / "flights.jsonl", std::ios::binary);
        out << kept;
    }
    const auto rc = run_uav_study(s, {.out = c, .threads = 2, .progress = false});
    EXPECT_EQ(rc.flights_skipped, 3);
    EXPECT_EQ(rc.flights_run, 5);
    expect_same_outputs(a, c);
    const std::string relog = slurp(c / "flights.jsonl");
    EXPECT_EQ(std::count(relog.begin(), relog.end(), '\n'), 8);
    // a second rerun runs nothing
    const auto rd = run_uav_study(s, {.out = c, .threads = 2, .progress = false});
    EXPECT_EQ(rd.flights_run, 0);
    EXPECT_EQ(rd.flights_skipped, 8);

    // another study into the same directory is refused without --force
    UavStudy other = s;
    other.document["run_index"] = 1;
    other.run_index = 1;
    EXPECT_THROW(run_uav_study(other, {.out = c, .threads = 1, .progress = false}), std::invalid_argument);
    for (const auto& d : {a, b, c}) fs::remove_all(d);
}

// Shards of a UAV study (--shard K/N) merged give the unsharded outputs.
TEST(UavExperiment, ShardsMergeToTheUnshardedOutputs) {
    const UavStudy s = small_study(1);
    const fs::path whole = temp_dir("whole"), merged = temp_dir("merged");
    run_uav_study(s, {.out = whole, .threads = 2, .progress = false});
    std::vector<fs::path> parts;
    int flown = 0;
    for (int k = 0; k < 3; ++k) {
        parts.push_back(temp_dir(fmt::format("part{}", k)));
        const auto r = run_uav_study(s, {.out = parts.back(), .threads = 1, .progress = false, .shard = k, .shards = 3});
        EXPECT_EQ(r.flights_run, k < 2 ? 3 : 2);  // flights 0..7: k, k + 3, k + 6
        EXPECT_EQ(r.flights_missing, 8 - r.flights_run);
        EXPECT_FALSE(fs::exists(parts.back() / "mission_metrics.csv"));  // incomplete: no outputs
        flown += r.flights_run;
    }
    EXPECT_EQ(flown, 8);
    // missing shard: refused, listing what is missing
    try {
        merge_uav_studies({parts[0], parts[1]}, {.out = merged, .progress = false});
        ADD_FAILURE() << "merge of two of three shards accepted";
    } catch (const std::invalid_argument& e) {
        EXPECT_NE(std::string(e.what()).find("2 of 8 flights are missing"), std::string::npos) << e.what();
    }
    const auto m = merge_uav_studies({parts[2], parts[0], parts[1], parts[0]}, {.out = merged, .progress = false});
    EXPECT_EQ(m.flights_run, 0);
    EXPECT_EQ(m.flights_skipped, 8);
    expect_same_outputs(whole, merged);
    // a flight recorded with another result is a conflict
    {
        std::string log = slurp(parts[0] / "flights.jsonl");
        const auto at = log.find("\"length\":");
        ASSERT_NE(at, std::string::npos);
        log.insert(at + 9, "1");
        std::ofstream(parts[1] / "flights.jsonl", std::ios::app) << log;
    }
    const fs::path again = temp_dir("again");
    EXPECT_THROW(merge_uav_studies(parts, {.out = again, .progress = false}), std::invalid_argument);
    // another study's directory is refused
    UavStudy other = small_study(2);
    const fs::path o = temp_dir("other");
    run_uav_study(other, {.out = o, .threads = 1, .progress = false, .shard = 0, .shards = 8});
    EXPECT_THROW(merge_uav_studies({parts[2], o}, {.out = again, .progress = false}), std::invalid_argument);
    EXPECT_THROW(run_uav_study(s, {.out = again, .shard = 3, .shards = 3}), std::invalid_argument);
    for (const auto& d : parts) fs::remove_all(d);
    for (const auto& d : {whole, merged, again, o}) fs::remove_all(d);
}

// The study's "cost" constants reach the planner and the manifest.
TEST(UavExperiment, CostOverridesReachThePlannerAndTheManifest) {
    nlohmann::json j = {{"kind", "uav-scenario"}, {"name", "alpha"}, {"scenario", "scenario1"},
                        {"algorithms", {"RandomSearch"}}, {"uavs_per_mission", 1}, {"missions", {3}}};
    const fs::path a = temp_dir("cost-a"), b = temp_dir("cost-b");
    run_uav_study(uav_study_from_json(j, "test"), {.out = a, .threads = 1, .progress = false});
    j["cost"] = {{"h_safe", 40}};
    run_uav_study(uav_study_from_json(j, "test"), {.out = b, .threads = 1, .progress = false});
    const auto ma = nlohmann::json::parse(slurp(a / "manifest.json")), mb = nlohmann::json::parse(slurp(b / "manifest.json"));
    EXPECT_EQ(ma["evaluator"]["h_safe"], 20);
    EXPECT_EQ(mb["evaluator"]["h_safe"], 40);
    EXPECT_NE(slurp(a / "trajectories.csv"), slurp(b / "trajectories.csv"));  // another cost, another flight
    fs::remove_all(a);
    fs::remove_all(b);
}

TEST(UavExperiment, ReadsTheStudyBackFromItsDirectory) {
    for (const char* f : {"uav_scenario2.json", "uav_pursuit.json"}) {
        const UavStudy s = load_uav_study(fs::path(mh::test::source_dir()) / "experiments" / "studies" / f);
        const fs::path d = temp_dir("read-back");
        fs::create_directories(d);
        std::ofstream(d / "uav_study.json") << s.document.dump(2);
        EXPECT_EQ(read_uav_study_dir(d).document, s.document) << f;
        fs::remove_all(d);
    }
    EXPECT_THROW(read_uav_study_dir(temp_dir("nothing")), std::invalid_argument);
}

// `mhbench run` / `mhbench uav run` draw the figures after the outputs, from
// every algorithm's flights even when trajectories.csv keeps only some.
TEST(UavExperiment, FiguresAreDrawnFromEveryAlgorithmsFlights) {
    UavStudy s = small_study(1);
    s.trajectories = {"SiMIDCS"};
    const fs::path d = temp_dir("figures");
    run_uav_study(s, {.out = d, .threads = 2, .progress = false, .figures = true});
    const std::string traj = slurp(d / "trajectories.csv");
    EXPECT_EQ(traj.find(",RandomSearch,"), std::string::npos);  // the study keeps SiMIDCS only ...
    for (const char* f : {"top_SiMIDCS.gp", "top_RandomSearch.gp", "altitude_cutaway.dat", "mean_paths.gp", "top_first4.gp"})
        EXPECT_TRUE(fs::exists(d / "figures" / f)) << f;  // ... the figures show both
    EXPECT_NE(slurp(d / "figures" / "altitude_cutaway.gp").find("RandomSearch"), std::string::npos);
    EXPECT_FALSE(fs::exists(d / ".figure-input"));
    fs::remove_all(d);
}

TEST(UavExperiment, FlightRecordRoundTrip) {
    const World w = build_world(ScenarioId::Field);
    PscmOptions o;
    o.optimizer = "RandomSearch";
    o.base_seed = 7;
    o.cost = w.params.cost;
    FlightRecord r{"RandomSearch", 7, 0.5, run_test_uav(w, interference_agents(w), o, 3)};
    const FlightRecord back = flight_from_json(nlohmann::json::parse(flight_to_json(r).dump()));
    ASSERT_EQ(back.flight.waypoints.size(), r.flight.waypoints.size());
    for (std::size_t k = 0; k < r.flight.waypoints.size(); ++k) EXPECT_TRUE(back.flight.waypoints[k] == r.flight.waypoints[k]);
    EXPECT_EQ(back.flight.log.back().terms.total, r.flight.log.back().terms.total);
    EXPECT_EQ(back.flight.min_obstacle_clearance, r.flight.min_obstacle_clearance);
    EXPECT_EQ(back.flight.status, r.flight.status);
    EXPECT_THROW(flight_from_json(nlohmann::json::object()), std::invalid_argument);
}

TEST(UavExperiment, StudyErrorsNameTheField) {
    auto msg = [](const nlohmann::json& j) {
        try {
            uav_study_from_json(j, "f.json");
        } catch (const std::invalid_argument& e) {
            return std::string(e.what());
        }
        return std::string("no error");
    };
    nlohmann::json j = {{"kind", "uav-scenario"}, {"scenario", "scenario1"}, {"algorithms", {"SiMIDCS"}}};
    EXPECT_EQ(msg(j), "no error");
    auto k = j;
    k["uavs"] = 3;
    EXPECT_NE(msg(k).find("f.json: field 'uavs'"), std::string::npos) << msg(k);
    k = j;
    k["scenario"] = "scenario3";
    EXPECT_NE(msg(k).find("field 'scenario'"), std::string::npos);
    k = j;
    k["algorithms"] = {"NoSuch"};
    EXPECT_NE(msg(k).find("'NoSuch' is not a registered optimizer"), std::string::npos);
    k = j;
    k["uavs_per_mission"] = 31;
    EXPECT_NE(msg(k).find("field 'uavs_per_mission'"), std::string::npos);
    k = j;
    k["kind"] = "uav-other";
    EXPECT_NE(msg(k).find("field 'kind'"), std::string::npos);
    k = j;
    k["profile"] = "fast";
    EXPECT_NE(msg(k).find("field 'profile'"), std::string::npos);
    k = j;
    k["cost"] = {{"alfa", 0.5}};
    EXPECT_NE(msg(k).find("field 'cost': 'alfa' is not an evaluator constant"), std::string::npos) << msg(k);
    k["cost"] = {{"alpha", -1}};
    EXPECT_NE(msg(k).find("alpha = -1: must be finite and > 0"), std::string::npos) << msg(k);
    k["cost"] = {{"balls", 2.5}};
    EXPECT_NE(msg(k).find("balls = 2.5 must be a whole number"), std::string::npos) << msg(k);
    k["cost"] = {{"alpha", 0.25}, {"h_safe", 30}};
    {
        const UavStudy c = uav_study_from_json(k, "f.json");
        EXPECT_EQ(c.document["cost"]["alpha"], 0.25);
        const CostParams p = study_cost(c, scenario_params(ScenarioId::Field).cost);
        EXPECT_EQ(p.alpha, 0.25);
        EXPECT_EQ(p.h_safe, 30);
        EXPECT_EQ(p.punish, 5000);
        EXPECT_FALSE(uav_study_from_json(j, "f.json").document.contains("cost"));  // no override, no field
    }
    k = j;
    k["dilation_window"] = "round";
    EXPECT_NE(msg(k).find("field 'dilation_window'"), std::string::npos) << msg(k);
    k = j;
    k["dilation_window"] = "disc";
    EXPECT_EQ(uav_study_from_json(k, "f.json").dilation_window, DilationWindow::Disc);
    EXPECT_EQ(uav_study_from_json(k, "f.json").document["dilation_window"], "disc");
    EXPECT_EQ(uav_study_from_json(j, "f.json").dilation_window, DilationWindow::Square);
    EXPECT_TRUE(is_uav_study(j));
    EXPECT_FALSE(is_uav_study({{"name", "cec"}}));
    // from a file: the message names the line of the field
    const fs::path f = temp_dir("bad-study") += ".json";
    std::ofstream(f) << "{\n  \"kind\": \"uav-scenario\",\n  \"scenario\": \"scenario1\",\n"
                        "  \"algorithms\": [\"SiMIDCS\",\n    {\"name\": \"EO\", \"lable\": \"x\"}]\n}\n";
    try {
        load_uav_study(f);
        ADD_FAILURE() << "accepted";
    } catch (const std::invalid_argument& e) {
        EXPECT_EQ(std::string(e.what()), f.string() + ":5: field 'algorithms[1].lable': unknown field");
    }
    fs::remove(f);
}

TEST(UavExperiment, CommittedStudyFilesParse) {
    for (const char* f : {"uav_scenario1.json", "uav_scenario2.json", "uav_pursuit.json", "uav_smoke.json",
                          "uav_scenario1_rc.json", "uav_scenario2_rc.json", "uav_scenario2_disc.json",
                          "uav_scenario1_alpha.json"}) {
        const UavStudy s = load_uav_study(fs::path(mh::test::source_dir()) / "experiments" / "studies" / f);
        EXPECT_FALSE(s.algorithms.empty()) << f;
    }
    // what `mhbench run FILE` dispatches on
    EXPECT_TRUE(is_uav_study_file(fs::path(mh::test::source_dir()) / "experiments" / "studies" / "uav_pursuit.json"));
    EXPECT_FALSE(is_uav_study_file(fs::path(mh::test::source_dir()) / "experiments" / "studies" / "no_such_file.json"));
    const fs::path other = temp_dir("other") += ".json";
    {
        std::ofstream out(other);
        out << R"({"name": "cec", "algorithms": ["SiMIDCS"]})";
    }
    EXPECT_FALSE(is_uav_study_file(other));
    fs::remove(other);
    const UavStudy s1 = load_uav_study(fs::path(mh::test::source_dir()) / "experiments" / "studies" / "uav_scenario1.json");
    EXPECT_EQ(s1.algorithms.size(), 8u);
    EXPECT_EQ(s1.uavs_per_mission, 30);
}

TEST(UavPursuit, PassCriteria) {
    // Spec 7: all 5 captured before T_lim, no collision, min pairwise distance >= 30.
    const World w = build_world(ScenarioId::Pursuit);
    const PursuitSetup ps = pursuit_setup(w);
    ASSERT_EQ(ps.pursuers.size(), 5u);
    EXPECT_NEAR(ps.pursuers[1].start.x, 37.7570, 1e-4);
    EXPECT_NEAR(ps.pursuers[1].start.y, 327.5739, 1e-4);
    EXPECT_NEAR(norm(ps.evader.path[1] - ps.evader.path[0]), 4.9996, 1e-4);
    PscmOptions o;
    o.optimizer = "SiMIDCS";
    o.base_seed = uav_base_seed("SiMIDCS", "pursuit", 0);
    o.cost = w.params.cost;
    const SimulationResult r = Pscm(w, o).run({ps.evader}, ps.pursuers);
    double dmin = 1e300;
    for (double d : r.min_pair_distance) dmin = std::min(dmin, d);
    for (const auto& f : r.planned) {
        EXPECT_EQ(f.status, Status::Reached) << f.label;
        EXPECT_LE(f.final_distance, 30.0);
        EXPECT_LT(f.steps, 150);
    }
    EXPECT_GE(dmin, 30.0);
    // the evader is no obstacle for the pursuers: P.1 (planned first) sees nothing
    for (const auto& step : r.contexts)
        for (auto [id, n] : step) {
            if (id == 1) {
                EXPECT_EQ(n, 0);
            }
        }
}

}  // namespace
}  // namespace mh::uav

namespace {
TEST(UavCsv, FieldsWithCommasOrQuotesAreQuoted) {
    EXPECT_EQ(mh::uav::csv_field("obstacle:4"), "obstacle:4");
    EXPECT_EQ(mh::uav::csv_field(""), "");
    EXPECT_EQ(mh::uav::csv_field("cell:12,40"), "\"cell:12,40\"");
    EXPECT_EQ(mh::uav::csv_field("say \"hi\""), "\"say \"\"hi\"\"\"");
    EXPECT_EQ(mh::uav::csv_field("a\nb"), "\"a\nb\"");
}
}  // namespace
