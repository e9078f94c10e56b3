#include "experiments/uav/uav_steps.hpp"

#include <fstream>
#include <set>
#include <stdexcept>
#include <vector>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "experiments/uav/uav_experiment.hpp"
#include "experiments/uav/uav_report.hpp"

namespace mh::uav {

StepReplay replay_steps(const std::filesystem::path& dir, double short_below) {
    const UavStudy study = read_uav_study_dir(dir);
    if (study.kind != "uav-scenario")
        throw std::invalid_argument(fmt::format("{}: the step replay needs a scenario study (this is {})", dir.string(), study.kind));
    World w = build_world(study.scenario, study.dilation_window);
    w.params.cost = study_cost(study, w.params.cost);
    const CostParams& cp = w.params.cost;
    const auto inter = interference_agents(w);
    const auto ms = missions(w.params.id);
    const auto file = dir / "flights.jsonl";
    std::ifstream in(file);
    if (!in) throw std::invalid_argument(fmt::format("{}: cannot open the run log", file.string()));
    StepReplay out;
    std::string line;
    int n = 0;
    while (std::getline(in, line)) {
        ++n;
        if (line.empty()) continue;
        FlightRecord rec;
        try {
            rec = flight_from_json(nlohmann::json::parse(line));
        } catch (const std::exception& e) {
            throw std::invalid_argument(fmt::format("{}:{}: {}", file.string(), n, e.what()));
        }
        const FlightResult& f = rec.flight;
        const Mission& m = ms.at(static_cast<std::size_t>(f.mission - 1));
        for (int t = 0; t < f.steps; ++t) {
            const auto k = static_cast<std::size_t>(t);
            PlanContext c;
            c.position = f.waypoints[k];
            c.start = m.start;
            c.target = m.end;
            if (!f.aims.empty()) {  // guided: C1 against the local target, D_ref of the mission
                c.initial_target = m.end;
                c.target = f.aims[k];
            }
            c.radius = w.params.radius;
            for (const auto& s : inter) c.temporary.push_back({s.path[k], s.path[k + 1], s.radius, s.id});
            const LocalPathCost cost(f.label, *w.planning, w.cylinders, w.params.region, c, cp);
            const StepLog& lg = f.log[k];
            const std::vector<double> x = {lg.decision.l, lg.decision.theta, lg.decision.phi};
            const CostTerms a = cost.terms(x);
            ++out.steps;
            ++out.steps_of[rec.algorithm];
            if (a.total != lg.terms.total) ++out.mismatches;
            if (!(lg.decision.l < short_below)) continue;
            ++out.short_steps;
            ++out.short_of[rec.algorithm];
            const CostTerms b = cost.terms(std::vector<double>{cp.motion.l_max, lg.decision.theta, lg.decision.phi});
            std::string cls;
            for (const auto& [v, name] : {std::pair{b.c2, "C2"}, {b.c3, "C3"}, {b.c4, "C4"}, {b.c5, "C5"}, {b.c6, "C6"}})
                if (v > 0) {
                    if (!cls.empty()) cls += '+';
                    cls += name;
                }
            if (cls.empty()) cls = b.total < a.total ? "none: full step cheaper" : "none: C1 prefers shorter";
            ++out.classes[rec.algorithm][cls];
            ++out.classes["all"][cls];
        }
    }
    return out;
}

std::string step_replay_markdown(const StepReplay& r, double short_below) {
    std::set<std::string> names;
    for (const auto& [alg, m] : r.classes)
        for (const auto& [c, v] : m) names.insert(c);
    std::string md = fmt::format("{} steps replayed, {} with a cost different from the log; {} ({:.1f} %) shorter than {} m. "
                                 "Classes of the short steps (share of them): the penalty terms the same direction at "
                                 "l_max would have had, or none.\n\n| algorithm | steps | short |",
                                 r.steps, r.mismatches, r.short_steps, r.steps ? 100.0 * r.short_steps / r.steps : 0.0,
                                 short_below);
    for (const auto& c : names) md += " " + c + " |";
    md += "\n|---|---|---|";
    for (std::size_t k = 0; k < names.size(); ++k) md += "---|";
    md += "\n";
    std::vector<std::string> algs = {"all"};
    for (const auto& [a, v] : r.steps_of) algs.push_back(a);
    for (const auto& a : algs) {
        const long long steps = a == "all" ? r.steps : r.steps_of.at(a);
        const long long sh = a == "all" ? r.short_steps : (r.short_of.count(a) ? r.short_of.at(a) : 0);
        md += fmt::format("| {} | {} | {:.3f} |", a, steps, steps ? static_cast<double>(sh) / static_cast<double>(steps) : 0.0);
        const auto it = r.classes.find(a);
        for (const auto& c : names) {
            const long long v = it != r.classes.end() && it->second.count(c) ? it->second.at(c) : 0;
            md += fmt::format(" {:.3f} |", sh ? static_cast<double>(v) / static_cast<double>(sh) : 0.0);
        }
        md += "\n";
    }
    return md;
}

}  // namespace mh::uav
