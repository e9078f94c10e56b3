// Styles, value axes and quantiles of the study figures (see figure_style.hpp).
#include "experiments/analysis/figure_style.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "experiments/analysis/figures.hpp"

namespace mh::analysis {

SeriesStyle series_style(int index) {
    const int i = std::max(index, 0);
    return {kSeriesColours[i % kSeriesColourCount], 1 + i / kSeriesColourCount, 1 + i % 14};
}

ValueAxis choose_value_axis(const std::vector<double>& finals) {
    double lo = std::numeric_limits<double>::infinity(), hi = -lo;
    for (double v : finals)
        if (std::isfinite(v)) lo = std::min(lo, v), hi = std::max(hi, v);
    ValueAxis a;
    a.floor = kPlotErrorFloor;
    if (!(lo > kPlotErrorFloor) || !(hi < 3 * lo)) return a;  // none finite, some at zero, or a wide range
    a.shifted = true;
    a.shift = lo;
    // Distances below 1e-8 of the value are rounding, not differences between
    // the algorithms; and the best run (at distance 0) is drawn a decade below
    // the next distance, not stretching the axis down to 1e-8.
    double next = std::numeric_limits<double>::infinity();
    for (double v : finals)
        if (std::isfinite(v) && v > lo) next = std::min(next, v - lo);
    a.floor = std::max(kPlotErrorFloor * lo, std::isfinite(next) ? next / 10 : 0.0);
    return a;
}

double quantile(std::vector<double> x, double p) {
    x.erase(std::remove_if(x.begin(), x.end(), [](double v) { return std::isnan(v); }), x.end());
    if (x.empty()) return std::numeric_limits<double>::quiet_NaN();
    std::sort(x.begin(), x.end());
    const double h = (static_cast<double>(x.size()) - 1) * std::clamp(p, 0.0, 1.0);
    const auto k = static_cast<std::size_t>(std::floor(h));
    if (k + 1 >= x.size() || x[k] == x[k + 1]) return x[k];
    return x[k] + (h - static_cast<double>(k)) * (x[k + 1] - x[k]);
}

}  // namespace mh::analysis
