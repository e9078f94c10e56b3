// The world model of ../shared/specs/uav.md section 1: the DGM lookup (1.2),
// the dilation and both generators against the spec's conformance values
// (1.5, 1.6, 9.1), and the scenario data.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numeric>

#include "optimizers/rng.hpp"
#include "planning/dgm.hpp"
#include "planning/scenario.hpp"
#include "planning/terrain_field.hpp"
#include "planning/terrain_urban.hpp"

namespace {

using namespace mh::uav;

void expect_rel(double got, double want, double rel = 1e-9) {
    EXPECT_NEAR(got, want, rel * std::max(1.0, std::abs(want))) << "want " << want;
}

TEST(UavDgm, CellLookupEdges) {
    EXPECT_EQ(cell_index(0.3, 513), 1);
    EXPECT_EQ(cell_index(5.0, 513), 5);
    EXPECT_EQ(cell_index(5.000001, 513), 6);
    EXPECT_EQ(cell_index(-3, 513), 1);
    EXPECT_EQ(cell_index(0, 513), 1);
    EXPECT_EQ(cell_index(600, 513), 513);
    EXPECT_EQ(cell_index(513, 513), 513);
    EXPECT_EQ(cell_index(512.5, 513), 513);
    EXPECT_EQ(cell_index(-1e300, 513), 1);
    EXPECT_EQ(cell_index(1e300, 513), 513);
}

TEST(UavDgm, HeightUsesTheCellAndTheBorder) {
    Dgm d(3, 4);
    for (int i = 1; i <= 3; ++i)
        for (int j = 1; j <= 4; ++j) d.at(i, j) = 10 * i + j;
    EXPECT_EQ(d.height(0.5, 0.5), 11);
    EXPECT_EQ(d.height(1.0, 2.0), 12);   // on the edge: cell 1, cell 2
    EXPECT_EQ(d.height(1.0001, 2.0001), 23);
    EXPECT_EQ(d.height(-50, 2.5), 13);  // extended by the border values
    EXPECT_EQ(d.height(99, 99), 34);
    EXPECT_EQ(d.at0(2, 3), 34);
    EXPECT_EQ(d.values()[1 * 4 + 2], 23);  // x-major
    EXPECT_THROW(Dgm(0, 3), std::invalid_argument);
}

TEST(UavDgm, MaxPerCellFromFinerData) {
    const HeightSample s[] = {{0.2, 0.2, 3}, {0.9, 1.0, 7}, {1.5, 0.5, 2}, {1.5, 0.6, -1}, {9, 9, 5}};
    const Dgm d = max_per_cell(2, 2, s, 0.0);
    EXPECT_EQ(d.at(1, 1), 7);
    EXPECT_EQ(d.at(2, 1), 2);
    EXPECT_EQ(d.at(1, 2), 0);  // no sample: base
    EXPECT_EQ(d.at(2, 2), 5);  // clamped to the border cell
}

TEST(UavDgm, ChecksumIsFnv1aOverLittleEndianFloat64) {
    Dgm d(2, 3);
    const double v[6] = {1.0, 2.0, 3.0, 4.5, -0.0, 100.25};
    std::copy(v, v + 6, d.values().begin());
    EXPECT_EQ(dgm_checksum(d), 0xCC645E025F9FC0A3ULL);  // independent Python value
    d.at(2, 3) = 100.5;
    EXPECT_NE(dgm_checksum(d), 0xCC645E025F9FC0A3ULL);
}

TEST(UavDilation, SingleCellAndClippedCorner) {
    Dgm d(100, 100);
    d.at(50, 50) = 30;
    const Dgm p = dilate_square(d, 5);
    for (int i = 1; i <= 100; ++i)
        for (int j = 1; j <= 100; ++j)
            EXPECT_EQ(p.at(i, j), (i >= 45 && i <= 55 && j >= 45 && j <= 55) ? 30.0 : 0.0) << i << "," << j;
    Dgm c(100, 100);
    c.at(2, 2) = 30;
    const Dgm q = dilate_square(c, 5);
    for (int i = 1; i <= 100; ++i)
        for (int j = 1; j <= 100; ++j) EXPECT_EQ(q.at(i, j), (i <= 7 && j <= 7) ? 30.0 : 0.0);
    EXPECT_EQ(dilate_square(d, 0), d);
    EXPECT_THROW(dilate_square(d, -1), std::invalid_argument);
}

TEST(UavDilation, TwoPassesEqualTheSquareMaxAndDiscIsInside) {
    Dgm d(23, 17);
    mh::Rng rng(5);
    for (auto& v : d.values()) v = rng.uniform() < 0.1 ? rng.uniform(0, 100) : 0;
    const int w = 3;
    const Dgm sq = dilate_square(d, w), disc = dilate_disc(d, w);
    for (int i = 1; i <= d.nx(); ++i)
        for (int j = 1; j <= d.ny(); ++j) {
            double m = 0;
            for (int a = std::max(1, i - w); a <= std::min(d.nx(), i + w); ++a)
                for (int b = std::max(1, j - w); b <= std::min(d.ny(), j + w); ++b) m = std::max(m, d.at(a, b));
            EXPECT_EQ(sq.at(i, j), m);
            EXPECT_LE(disc.at(i, j), sq.at(i, j));
            EXPECT_GE(disc.at(i, j), d.at(i, j));
        }
}

TEST(UavFieldTerrain, DiamondSquareL2Seed42) {
    const double want[5][5] = {
        {2.000000000000000, 2.041699380364181, 1.480864038268389, 1.422443115906788, 2.000000000000000},
        {1.995333658054884, 2.288787903755748, 1.994531494728007, 1.671759814055649, 1.860408132809064},
        {1.718245513024826, 2.327763102319351, 2.483129757543646, 1.637600060363548, 1.849424685561824},
        {1.563073270605673, 2.160251591754382, 1.898706279645548, 1.732345547092148, 1.454017732904493},
        {2.000000000000000, 1.988064766184554, 1.237103589595041, 2.113808283223981, 2.000000000000000}};
    const auto z = diamond_square(2, 42, 2.0, 2.0, 0.5);
    ASSERT_EQ(z.size(), 25u);
    for (int i = 0; i < 5; ++i)
        for (int j = 0; j < 5; ++j) EXPECT_NEAR(z[static_cast<std::size_t>(i * 5 + j)], want[i][j], 1e-9) << i << "," << j;
}

TEST(UavFieldTerrain, DiamondSquareL1Seed0) {
    const auto z = diamond_square(1, 0, 2.0, 2.0, 0.5);
    const double want[9] = {2, 2.118596532906115, 2, 1.308408081994290, 2.766621616427285, 3.197304495116752,
                            2, 1.468233921943520, 2};
    for (int k = 0; k < 9; ++k) EXPECT_NEAR(z[static_cast<std::size_t>(k)], want[k], 1e-9) << k;
}

TEST(UavFieldTerrain, FullPipelineSeed2Conformance) {
    const FieldTerrain f = generate_field();
    const Dgm& h = f.dgm;
    ASSERT_EQ(h.nx(), 513);
    ASSERT_EQ(h.ny(), 513);
    expect_rel(f.relief_max, 0.6548929625781215);
    double sum = 0;
    long zeros = 0;
    double mx = -1;
    int mi = 0, mj = 0;
    for (int i = 1; i <= 513; ++i)
        for (int j = 1; j <= 513; ++j) {
            const double v = h.at(i, j);
            sum += v;
            zeros += v == 0.0;
            if (v > mx) mx = v, mi = i, mj = j;
            EXPECT_GE(v, 0);
            EXPECT_LE(v, 256);
        }
    expect_rel(sum, 8485001.657376757);
    EXPECT_EQ(zeros, 81590);
    EXPECT_EQ(mx, 140.0);  // exactly H_peak
    EXPECT_EQ(mi, 235);
    EXPECT_EQ(mj, 154);
    expect_rel(h.at(103, 52), 16.72429815409541);
    expect_rel(h.at(150, 200), 100.17652940284717);
    expect_rel(h.at(257, 257), 25.636603513571455);
    expect_rel(h.at(400, 300), 29.12973672453241);
    // The seed note of 1.5: every mission end point on low ground ("at most
    // 32.5 m", a value given to 0.1 m; the highest is 32.5005),
    // and every straight line crossing hills above 80 m.
    for (const auto& m : missions(ScenarioId::Field)) {
        EXPECT_LT(h.height(m.start.x, m.start.y), 32.55) << m.index;
        EXPECT_LT(h.height(m.end.x, m.end.y), 32.55) << m.index;
        double top = 0;
        for (int k = 0; k <= 1000; ++k) {
            const Vec3 p = m.start + (k / 1000.0) * (m.end - m.start);
            top = std::max(top, h.height(p.x, p.y));
        }
        EXPECT_GT(top, 80) << m.index;
    }
}

TEST(UavFieldTerrain, InvariantsSmallGrid) {
    FieldParams p;
    p.levels = 6;
    p.smoothing = false;
    p.seed = 11;
    const Dgm a = generate_field(p).dgm;
    const int n = a.nx();
    for (int k = 1; k <= n; ++k) {  // unsmoothed: the edges are flat
        EXPECT_EQ(a.at(1, k), 0);
        EXPECT_EQ(a.at(n, k), 0);
        EXPECT_EQ(a.at(k, 1), 0);
        EXPECT_EQ(a.at(k, n), 0);
    }
    EXPECT_EQ(*std::max_element(a.values().begin(), a.values().end()), p.peak);
    EXPECT_EQ(generate_field(p).dgm, a);  // same seed, same grid
    p.seed = 12;
    EXPECT_NE(generate_field(p).dgm, a);
    p.height_mode = HeightMode::Linear;
    const Dgm lin = generate_field(p).dgm;
    for (double v : lin.values()) {
        EXPECT_GE(v, 0);
        EXPECT_LE(v, 256);
    }
    EXPECT_THROW(diamond_square(0, 1, 2, 2, 0.5), std::invalid_argument);
}

TEST(UavUrbanTerrain, Seed8Conformance) {
    const UrbanTerrain u = generate_urban();
    ASSERT_EQ(u.buildings.size(), 394u);
    const Building& b0 = u.buildings.front();
    EXPECT_EQ(b0.w, 36);
    EXPECT_EQ(b0.dd, 31);
    EXPECT_EQ(b0.ox, 12);
    EXPECT_EQ(b0.oy, 28);
    expect_rel(b0.height, 74.27685363015927);
    auto stats = [](const Dgm& d) {
        long nz = 0;
        double s = 0, m = 0;
        for (double v : d.values()) nz += v != 0, s += v, m = std::max(m, v);
        return std::tuple{nz, s, m};
    };
    const auto [nz, sum, mx] = stats(u.physical);
    EXPECT_EQ(nz, 237613);
    expect_rel(sum, 9294326.858417);
    expect_rel(mx, 99.27278302242134);
    const Dgm plan = dilate_square(u.physical, dilation_half_width(5.0));
    const auto [pnz, psum, pmx] = stats(plan);
    EXPECT_EQ(pnz, 367217);
    expect_rel(psum, 15036943.253313);
    EXPECT_EQ(pmx, mx);
    for (const auto& m : missions(ScenarioId::Urban)) {
        EXPECT_EQ(plan.height(m.start.x, m.start.y), 0) << m.index;
        EXPECT_EQ(plan.height(m.end.x, m.end.y), 0) << m.index;
    }
}

TEST(UavUrbanTerrain, WorldsPlanOnTheChosenDilationWindow) {
    const World sq = build_world(ScenarioId::Urban);
    const World disc = build_world(ScenarioId::Urban, DilationWindow::Disc);
    EXPECT_EQ(sq.params.dilation_window, DilationWindow::Square);
    EXPECT_EQ(disc.params.dilation_window, DilationWindow::Disc);
    EXPECT_EQ(*sq.physical, *disc.physical);
    EXPECT_EQ(*sq.planning, dilate_square(*sq.physical, 5));
    EXPECT_EQ(*disc.planning, dilate_disc(*disc.physical, 5));
    EXPECT_NE(*disc.planning, *sq.planning);  // the disc leaves the window's corners out
    for (const auto& m : missions(ScenarioId::Urban)) {
        EXPECT_EQ(disc.planning->height(m.start.x, m.start.y), 0) << m.index;
        EXPECT_EQ(disc.planning->height(m.end.x, m.end.y), 0) << m.index;
    }
    EXPECT_EQ(parse_dilation_window("disc"), DilationWindow::Disc);
    EXPECT_THROW(parse_dilation_window("round"), std::invalid_argument);
}

TEST(UavScenario, TablePAndMissions) {
    const auto s1 = scenario_params(ScenarioId::Field);
    EXPECT_EQ(s1.region.lo, (Vec3{1, 1, 0}));
    EXPECT_EQ(s1.region.hi, (Vec3{513, 513, 256}));
    EXPECT_EQ(s1.radius, 3);
    EXPECT_EQ(s1.dilation, 0);
    const auto s2 = scenario_params(ScenarioId::Urban);
    EXPECT_EQ(s2.region.hi, (Vec3{1000, 1000, 120}));
    EXPECT_EQ(s2.radius, 5);
    EXPECT_EQ(s2.dilation, 5);
    EXPECT_EQ(s2.time_limit, 200);
    const double d1[4] = {458.841, 458.841, 423.031, 513.000};
    const double d2[4] = {965.660, 921.954, 1012.423, 1029.563};
    const auto m1 = missions(ScenarioId::Field), m2 = missions(ScenarioId::Urban);
    for (int i = 0; i < 4; ++i) {
        EXPECT_NEAR(norm(m1[static_cast<std::size_t>(i)].end - m1[static_cast<std::size_t>(i)].start), d1[i], 5e-4);
        EXPECT_NEAR(norm(m2[static_cast<std::size_t>(i)].end - m2[static_cast<std::size_t>(i)].start), d2[i], 5e-4);
    }
    const auto c = CostParams{};
    EXPECT_EQ(c.punish, 5000);
    EXPECT_EQ(c.h_safe, 20);
    EXPECT_EQ(c.l_safe, 3);
    EXPECT_EQ(c.pal, 0.5);
    EXPECT_EQ(c.probes, 10);
    EXPECT_EQ(c.balls, 21);
    EXPECT_DOUBLE_EQ(std::accumulate(c.paw.begin(), c.paw.begin() + 10, 0.0), 0.11);
}

}  // namespace
