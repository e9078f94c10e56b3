// The metrics of spec sections 6.4 and 6.6: Pn, L, the deviation S and the
// mean path of a mission, and the straight-line lower bounds.
#include "experiments/uav/uav_experiment.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace mh::uav {

PathMetrics path_metrics(const std::vector<std::vector<Vec3>>& paths) {
    PathMetrics m;
    if (paths.empty()) return m;
    std::size_t kmax = 0;
    for (const auto& p : paths) {
        if (p.empty()) throw std::invalid_argument("path_metrics: a path without its start point");
        kmax = std::max(kmax, p.size() - 1);
        m.pn += static_cast<long long>(p.size() - 1);
        for (std::size_t k = 1; k < p.size(); ++k) m.length += norm(p[k] - p[k - 1]);
    }
    const double n = static_cast<double>(paths.size());
    for (std::size_t k = 0; k <= kmax; ++k) {
        Vec3 s{};
        for (const auto& p : paths) s = s + p[std::min(k, p.size() - 1)];
        m.mean_path.push_back((1.0 / n) * s);
    }
    for (const auto& p : paths)
        for (std::size_t k = 1; k < p.size(); ++k) m.deviation += norm(p[k] - m.mean_path[k]);
    return m;
}

LowerBound straight_line_bound(Vec3 start, Vec3 end, double target_radius, double l_max) {
    const double d = norm(end - start);
    LowerBound b;
    b.n_min = static_cast<long long>(std::floor((d - target_radius) / l_max)) + 1;
    b.l_min = d - target_radius;
    b.n_r0 = static_cast<long long>(std::ceil(d / l_max));
    b.l_r0 = d;
    return b;
}

}  // namespace mh::uav
