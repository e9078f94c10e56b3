// Global guidance for the PSCM planner (docs/uav-planner.md, "Guidance"): a
// reference route from a UAV's start to its target through the planning DGM,
// found once per (mission, start) by A* on the grid, and the local target a
// local plan aims at (the farthest route point within line of sight and
// look-ahead). The paper's abstract names a global and a local path search;
// the spec (../shared/specs/uav.md) specifies only the local one, so this
// part is ours.
//
// The grid. Cell (i, j) of the planning DGM (1-based; centre (i - 0.5, j - 0.5))
// is a node; its required altitude is
//     z_req(i, j) = max(z_m, H'(i, j) + H_safe + z_margin),
// where z_m is the mission altitude and H' the planning DGM dilated by
// `clearance` cells (square window, as spec 1.6). A node is blocked if
//   - climbing is off and z_req > z_m (the terrain reaches within H_safe of the
//     mission altitude), or z_req > ceiling (UBh - R, C4's margin);
//   - its centre is within r + R + R_safe + clearance + sqrt(2)/2 of a
//     cylinder axis (then no point of the cell is in C3's warning band);
//   - its centre is within R + 1/2 of the region's x/y bounds (C4's margin).
// A* on the 8-connected grid, no corner cutting (a diagonal move needs both
// orthogonal neighbours free), edge cost = horizontal length (1 or sqrt 2)
// + climb_cost * |z_req(b) - z_req(a)|, octile heuristic (admissible: it
// ignores the climbs). Ties in f are broken by the node index, so the route
// is deterministic.
//
// The route: S, the centres of the cells after the start cell and before the
// target cell, E. Its altitudes: z_req of each cell, then the upper envelope
// of cones of slope `climb_slope` (z(k) = max_j z_req(j) - slope |s_k - s_j|
// over the arc length s), so that the route climbs before a building rather
// than at its wall; S and E keep their own altitudes.
//
// Line of sight (the local target). The straight segment from P to a route
// point is clear if every cell its horizontal projection passes through
// (exact grid traversal, the cells the evaluator's lookup H(ceil x, ceil y)
// can return for a point of it) has planning height + H_safe below the
// segment's lowest altitude inside that cell, its horizontal distance to
// every cylinder axis exceeds r + R + R_safe, and both ends keep C4's margin
// R from the region's x/y bounds: the zero set of C2, C3 and C4 along the
// centre line, without the route's clearance.
#pragma once

#include <cstddef>
#include <memory>
#include <span>
#include <stdexcept>
#include <string>
#include <vector>

#include "planning/dgm.hpp"
#include "planning/obstacles.hpp"
#include "planning/scenario.hpp"
#include "planning/uav_model.hpp"

namespace mh::uav {

struct RouteParams {
    double altitude = 40;       // z_m, the mission altitude (the route's lowest level)
    double h_safe = 20;         // H_safe of C2
    double radius = 5;          // the UAV radius R (cylinder band and region margin)
    double r_safe = -1;         // C3's R_safe; < 0 means R
    int clearance = 0;          // extra dilation of the planning DGM for the route, cells
    double z_margin = 2;        // metres the route keeps above H' + H_safe
    double ceiling = 1e300;     // highest route altitude (UBh - R)
    bool climb = false;         // may the route fly over terrain above the mission level
    double climb_cost = 1;      // cost of one metre of altitude change, per metre of horizontal flight
    double climb_slope = 1;     // |dz/ds| of the route's altitude envelope
    double look_ahead = 50;     // local target: at most this far from P (horizontally)

    // Throws std::invalid_argument naming the parameter.
    void validate() const;
};

// The search failed: the target (or the start) is not reachable.
class RouteError : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

// The grid of one world, built once and shared read-only by every route.
class RouteMap {
public:
    // `region_lo`, `region_hi`: the region's x/y bounds (C4).
    RouteMap(const Dgm& planning, std::span<const Cylinder> cylinders, Vec3 region_lo, Vec3 region_hi,
             const RouteParams& params);

    int nx() const noexcept { return nx_; }
    int ny() const noexcept { return ny_; }
    const RouteParams& params() const noexcept { return params_; }
    // 1-based cells, as the DGM.
    bool blocked(int i, int j) const noexcept { return blocked_[index(i, j)] != 0; }
    double required_altitude(int i, int j) const noexcept { return zreq_[index(i, j)]; }
    // True if the straight segment [p, q] is clear (see the file comment).
    bool line_of_sight(Vec3 p, Vec3 q) const noexcept;
    std::size_t free_cells() const noexcept;

private:
    std::size_t index(int i, int j) const noexcept {
        return static_cast<std::size_t>(i - 1) * static_cast<std::size_t>(ny_) + static_cast<std::size_t>(j - 1);
    }
    friend class Route;
    RouteParams params_;
    int nx_ = 0, ny_ = 0;
    std::vector<double> floor_;            // planning height + H_safe (the line-of-sight test)
    std::vector<double> zreq_;             // required altitude of the route
    std::vector<unsigned char> blocked_;   // nodes the route may not use
    struct Band {
        double cx, cy, r2;  // (r + R + R_safe)^2
    };
    std::vector<Band> bands_;
    double xlo_ = 0, xhi_ = 0, ylo_ = 0, yhi_ = 0;  // region x/y bounds with C4's margin R
};

struct RouteStats {
    std::size_t expanded = 0;  // nodes taken off the open list
    std::size_t cells = 0;     // cells of the route
};

// A reference route and what it takes to follow it.
class Route {
public:
    // A* from the cell of `start` to the cell of `target`. Throws RouteError if
    // the start cell is blocked or the target is unreachable (message with both
    // points, the altitude and the cells explored).
    Route(std::shared_ptr<const RouteMap> map, Vec3 start, Vec3 target);

    const std::vector<Vec3>& points() const noexcept { return points_; }
    // 3-D length of the polyline.
    double length() const noexcept { return arc_.back(); }
    double horizontal_length() const noexcept { return horizontal_; }
    const RouteStats& stats() const noexcept { return stats_; }
    const RouteMap& map() const noexcept { return *map_; }

    // The local target for a UAV at p: among the route points from `progress`
    // on whose arc length from route[progress] is at most look_ahead + |p -
    // route[progress]|, the one of largest index within look_ahead of p
    // (horizontally) and in line of sight; route[progress] if none is.
    // `progress` (the index of the route point nearest to p among those, never
    // decreasing) is updated. The last point is the target itself.
    Vec3 local_target(Vec3 p, std::size_t& progress) const;

private:
    std::shared_ptr<const RouteMap> map_;
    std::vector<Vec3> points_;
    std::vector<double> arc_;  // arc_[k]: 3-D length from points_[0] to points_[k]
    double horizontal_ = 0;
    RouteStats stats_;
};

// The parameters a world implies, with `base`'s own choices (climb,
// climb_cost, climb_slope, z_margin, look_ahead, and clearance if >= 0): the
// mission altitude, H_safe and R_safe of `cost`, the UAV radius, the ceiling
// UBh - R, and for base.clearance < 0 clearance = max(0, ceil(R) - w_d) cells
// (the planning DGM of Scenario 2 is already dilated by w_d = ceil(R) for the
// UAV's radius; Scenario 1's is not dilated, w_d = 0, so the route adds R).
RouteParams route_params(const World& w, const CostParams& cost, RouteParams base);
// The route map of a world (its planning DGM, cylinders and region).
std::shared_ptr<const RouteMap> route_map(const World& w, const RouteParams& p);

}  // namespace mh::uav
