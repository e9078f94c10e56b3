// The "uav" problem suite: fixed local-plan snapshots of the UAV path cost
// (planning/snapshot.hpp), so optimizers can be compared on it like on
// CEC2022. D = 3 (l, theta, phi). "uav:NAME" uses the `paper` profile,
// "uav:NAME-rc" the `released_code` profile. The scenario worlds are built
// once, on first use, thread-safely.
#include <memory>
#include <mutex>
#include <optional>
#include <stdexcept>
#include <string>

#include <fmt/format.h>

#include "experiments/suites/problems.hpp"
#include "planning/snapshot.hpp"

namespace mh {
namespace {

const uav::World& cached_world(uav::ScenarioId id) {
    static std::once_flag once[2];
    static std::optional<uav::World> worlds[2];
    const int k = id == uav::ScenarioId::Field ? 0 : 1;
    std::call_once(once[k], [&] { worlds[k] = uav::build_world(id); });
    return *worlds[k];
}

constexpr const char* kRcSuffix = "-rc";

std::vector<std::string> function_names() {
    std::vector<std::string> v;
    for (const auto& s : uav::snapshots()) v.emplace_back(s.name);
    for (const auto& s : uav::snapshots()) v.push_back(std::string(s.name) + kRcSuffix);
    return v;
}

std::unique_ptr<Problem> make(const std::string& function, int dim, const ProblemOptions& options) {
    if (dim != 3)
        throw std::invalid_argument(
            fmt::format("problem 'uav:{}': dimension {} not offered (the UAV step decision has D = 3)", function, dim));
    if (options.bounds)
        throw std::invalid_argument(fmt::format(
            "problem 'uav:{}': the decision box (l, theta, phi) = [2, 10] x [0, pi] x [-pi, pi] is fixed; "
            "a bounds override is not supported",
            function));
    std::string base = function;
    uav::Profile profile = uav::Profile::Paper;
    if (base.size() > 3 && base.ends_with(kRcSuffix)) {
        base.resize(base.size() - 3);
        profile = uav::Profile::ReleasedCode;
    }
    for (const auto& s : uav::snapshots())
        if (base == s.name) return uav::make_snapshot_cost(cached_world(s.scenario), s, "uav:" + function, profile);
    throw std::invalid_argument(fmt::format("problem 'uav:{}': no such snapshot", function));
}

bool defined(const std::string& function, int dim) {
    if (dim != 3) return false;
    for (const auto& f : function_names())
        if (f == function) return true;
    return false;
}

SuiteInfo info() {
    SuiteInfo i;
    i.name = "uav";
    i.description = "UAV local-path cost snapshots (Scenarios 1 and 2, 15 interference segments; -rc: released_code profile)";
    i.functions = function_names();
    i.dimensions = {3};
    i.make = make;
    i.defined = defined;
    return i;
}

}  // namespace
}  // namespace mh

MH_REGISTER_SUITE(uav, mh::info())
