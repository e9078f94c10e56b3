// What the study figures share (figures.cpp, and the HTML report through the
// SVGs it inlines): one line style per algorithm of the study, the value axis
// of a (problem, dimension) and the quantiles the convergence band is drawn from.
#pragma once

#include <string>
#include <vector>

namespace mh::analysis {

// Twelve colours that stay apart on white, in print and for the common colour
// vision deficiencies as far as twelve can (no two neighbours alike); the
// thirteenth algorithm on takes them again with another dash pattern.
inline constexpr const char* kSeriesColours[] = {"#0b4f9c", "#d62828", "#1e8c3a", "#f28e00", "#7b2cbf", "#8b5a2b",
                                                 "#e0529c", "#00a3b4", "#000000", "#9a9a00", "#6fa8dc", "#7f7f7f"};
inline constexpr int kSeriesColourCount = static_cast<int>(sizeof(kSeriesColours) / sizeof(kSeriesColours[0]));

// The style of the algorithm at `index` in the study's order (so the same in
// every figure of the study): colour index % 12, dash pattern 1 + index / 12
// (gnuplot dt: 1 solid, 2 dashed, 3 dotted, ...), point type 1 + index % 14
// (the markers of gnuplot's png, svg and pngcairo terminals).
struct SeriesStyle {
    std::string colour;  // "#rrggbb"
    int dash = 1;
    int point = 1;
};
SeriesStyle series_style(int index);

// The y axis of one (problem, dimension), chosen from the final values of all
// its runs: always a log axis, of the error itself, or, when the finals all lie
// within a factor of 3 of each other (e.g. F9 of CEC 2022 at about 229, where
// a log axis of the error draws every box as the same line), of the distance
// to the lowest final value of any run. The floor: values (distances) below it
// are drawn at it; 1e-8 for errors (the CEC convention), for distances the
// larger of 1e-8 times the shift (rounding) and a tenth of the smallest
// positive distance (so the best run does not stretch the axis).
struct ValueAxis {
    bool shifted = false;  // plot value - shift
    double shift = 0;      // the lowest final value of any run
    double floor = 0;
};
ValueAxis choose_value_axis(const std::vector<double>& finals);

// The p-quantile (0 <= p <= 1) of the values of `x` that are not NaN, interpolated
// linearly between order statistics (Hyndman-Fan type 7, R's and NumPy's
// default: the median of an even count is the mean of the middle two); NaN
// when every value is NaN.
double quantile(std::vector<double> x, double p);

}  // namespace mh::analysis
