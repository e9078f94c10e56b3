// The data of one CEC2022 function at one dimension, read and precomputed
// once (cec2022.cpp) and used by the kernels (functions.hpp).
#pragma once

#include <array>
#include <vector>

#include "optimizers/problem.hpp"

namespace mh::cec2022::detail {

inline constexpr int kMaxDim = 20;
inline constexpr int kMaxComponents = 6;

// Everything a function needs, read and precomputed once.
struct Instance {
    int function = 0;  // 1..12
    int dim = 0;
    int components = 1;          // composition: number of component functions
    std::vector<double> shift;   // components x dim
    std::vector<double> matrix;  // components x dim x dim, row-major; hybrids: rows permuted by the shuffle
    std::vector<int> shuffle;    // hybrids: the official 1-based permutation
    int segments = 0;            // hybrids: segment starts and lengths
    std::array<int, 6> seg_start{}, seg_len{};
    std::array<double, 6> katsuura_exp{};  // 10 / n^1.2 for the segment (or dim) it serves
    std::array<double, 6> katsuura_scale{};  // 10 / n / n
    std::vector<double> ellips_coef;  // 10^(6 i / (dim - 1)), as pow() gives it
    std::array<double, kMaxDim> griewank_div{};  // sqrt(1 + i)
    // F1 on an orthogonal matrix: |M v|^2 = |v|^2 and c.(M v) = (M^T c).v.
    bool zakharov_fast = false;
    std::array<double, kMaxDim> zakharov_w{};
    // Composition: -1 / (2 dim delta^2) per component.
    std::array<double, kMaxComponents> cf_expcoef{};
    // The data files read, with the hashes of their bytes (Problem::inputs()).
    std::vector<InputFile> inputs;
};

}  // namespace mh::cec2022::detail
