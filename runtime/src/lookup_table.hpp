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

struct LookupTable {
    std::size_t dimensions = axis_count; // 3 or 4: the axes used, first ones first
    std::array<GridAxis, axis_count> axes;
    std::size_t components = 0;       // 6 (steady) or 12 (unsteady: re, im of each of 6)
    std::vector<double> values;       // [n0][n1][n2]([n3])[components]
    std::vector<std::uint8_t> status; // [n0][n1][n2]([n3])
    // 1 where every corner of the cell whose lowest corner is the point converged; filled by
    // prepare() once values and status are final (the loaders call it). Empty: each lookup
    // checks the status of its corners instead.
    std::vector<std::uint8_t> clean_cells;

    void prepare();
    std::size_t point_count() const;
    // x holds `dimensions` coordinates; out receives `components` values. Returns flag bits (3
    // per axis, then flagged-point). hints: one per axis, or null.
    unsigned evaluate(const double* x, double* out, bool extrapolate, unsigned* hints) const;
};

} // namespace propload::rt
