// The digital grid model (DGM) of ../shared/specs/uav.md section 1.2: an
// n_x x n_y array of maximum cell heights, cell size 1 m, origin 0. Cell
// (i, j) (1-based) covers x in (i-1, i], y in (j-1, j]; the height under a
// real point is H(clamp(ceil(x), 1, n_x), clamp(ceil(y), 1, n_y)), so the
// terrain is extended by its border values outside the grid.
#pragma once

#include <cassert>
#include <cmath>
#include <cstdint>
#include <span>
#include <vector>

namespace mh::uav {

// The 1-based cell index of coordinate c on an axis of n cells: clamp(ceil(c), 1, n).
// c must be finite (a programming error otherwise).
inline int cell_index(double c, int n) noexcept {
    assert(std::isfinite(c));
    double k = std::ceil(c);
    k = k < 1.0 ? 1.0 : k;
    const double hi = static_cast<double>(n);
    k = k > hi ? hi : k;
    return static_cast<int>(k);
}

class Dgm {
public:
    Dgm() = default;
    // Throws std::invalid_argument unless nx, ny >= 1.
    Dgm(int nx, int ny, double fill = 0.0);

    int nx() const noexcept { return nx_; }
    int ny() const noexcept { return ny_; }
    bool empty() const noexcept { return h_.empty(); }

    // H(i, j), 1-based as in the spec.
    double at(int i, int j) const noexcept { return h_[index(i, j)]; }
    double& at(int i, int j) noexcept { return h_[index(i, j)]; }
    // 0-based access, i0 = i - 1.
    double at0(int i0, int j0) const noexcept { return h_[index(i0 + 1, j0 + 1)]; }
    double& at0(int i0, int j0) noexcept { return h_[index(i0 + 1, j0 + 1)]; }

    int cell_x(double x) const noexcept { return cell_index(x, nx_); }
    int cell_y(double y) const noexcept { return cell_index(y, ny_); }
    // h(x, y): the height under a real point.
    double height(double x, double y) const noexcept { return at(cell_x(x), cell_y(y)); }

    // Values x-major: H(i, j) at (i-1) n_y + (j-1).
    std::span<const double> values() const noexcept { return h_; }
    std::span<double> values() noexcept { return h_; }

    friend bool operator==(const Dgm&, const Dgm&) = default;

private:
    std::size_t index(int i, int j) const noexcept {
        assert(i >= 1 && i <= nx_ && j >= 1 && j <= ny_);
        return static_cast<std::size_t>(i - 1) * static_cast<std::size_t>(ny_) + static_cast<std::size_t>(j - 1);
    }
    int nx_ = 0;
    int ny_ = 0;
    std::vector<double> h_;
};

// A sample of a finer height field.
struct HeightSample {
    double x, y, h;
};
// A DGM from finer source data: each cell holds the maximum of the samples
// inside it (Fig. 1), `base` where it holds none. Samples outside the grid
// are clamped to the border cell like any lookup.
Dgm max_per_cell(int nx, int ny, std::span<const HeightSample> samples, double base = 0.0);

// The maximal-mask dilation of section 1.6: H_plan(i, j) = max H(i', j') over
// |i' - i| <= wd, |j' - j| <= wd inside the grid (two 1-D running-max passes,
// x then y). wd = 0 returns a copy. Throws std::invalid_argument for wd < 0.
Dgm dilate_square(const Dgm& h, int wd);
// The optional disc-shaped window {(di, dj) : di^2 + dj^2 <= (wd + 0.5)^2}.
Dgm dilate_disc(const Dgm& h, int wd);

// FNV-1a 64 over the float64 little-endian bytes of the values (x-major),
// the checksum of the run manifest (section 8).
std::uint64_t dgm_checksum(const Dgm& h) noexcept;

}  // namespace mh::uav
