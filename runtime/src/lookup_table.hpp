#pragma once
// A 3-D or 4-D table of interleaved components (all components of a grid point stored
// together), with per-point solver status, and its multilinear interpolation: one cell search
// per axis serves every component, 8 or 16 corners are blended. No allocation, no I/O, no
// exceptions.
#include "grid_axis.hpp"

#include <array>
#include <cstdint>
#include <vector>

namespace propload::rt {

inline constexpr std::size_t axis_count = 4; // at most

enum PointStatus : std::uint8_t { not_computed = 0, converged = 1, flagged = 2 };

inline constexpr std::size_t max_components = 12;

struct LookupTable {
    std::size_t dimensions = axis_count; // 3 or 4: the axes used, first ones first
    std::array<GridAxis, axis_count> axes;
    std::size_t components = 0; // 6 (steady) or 12 (unsteady: re, im of each of 6)
    // [n0][n1][n2]([n3])[stored_components]: the components that are not +0.0 at every point,
    // stored_component[k] the component of the k-th (ascending). As loaded every component is
    // stored; prepare() drops those zero throughout (a table of format 2 without phase lag holds
    // the components that the mirror symmetry of its reference frame makes zero as exact zeros:
    // CFy and CMy of the steady table and of d/dalpha, the other four of d/dbeta), so that a
    // lookup neither reads nor blends them.
    std::vector<double> values;
    std::size_t stored_components = 0; // 0: all (until prepare)
    std::array<std::uint8_t, max_components> stored_component{};
    // Six components of which CFx CFz CMx CMz are stored (CFy = CMy = +0.0 throughout): a steady
    // table in the mirror-symmetric reference frame of format 2, whose lookup turns the four
    // straight into the wind's frame (wind_frame.hpp). Set by prepare().
    bool stores_mirror_plane_components = false;
    std::vector<std::uint8_t> status; // [n0][n1][n2]([n3])
    // 1 where every corner of the cell whose lowest corner is the point converged; filled by
    // prepare() once values and status are final (the loaders call it). Empty: each lookup
    // checks the status of its corners instead.
    std::vector<std::uint8_t> clean_cells;
    // The step in points along each axis, 0 on an axis of a single breakpoint (whose fraction is
    // always 0): a point's index is sum(index_a point_step[a]). Set by prepare().
    std::array<std::size_t, axis_count> point_step{};

    void prepare();
    std::size_t point_count() const;
    // The value of a component at a point (also one not stored: 0).
    double value(std::size_t point, std::size_t component) const;
    // x holds `dimensions` coordinates; out receives `components` values. Returns flag bits (3
    // per axis, then flagged-point). hints: one per axis, or null.
    unsigned evaluate(const double* x, double* out, bool extrapolate, unsigned* hints) const;
};

} // namespace propload::rt
