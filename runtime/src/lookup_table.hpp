#pragma once
// A 4-D table of interleaved components (all components of a grid point stored together), with
// per-point solver status, and its multilinear interpolation: one cell search per axis serves
// every component, 16 corners are blended. No allocation, no I/O, no exceptions.
#include "grid_axis.hpp"

#include <array>
#include <cstdint>
#include <vector>

namespace propload::rt {

inline constexpr std::size_t axis_count = 4;

enum PointStatus : std::uint8_t { not_computed = 0, converged = 1, flagged = 2 };

struct LookupTable {
    std::array<GridAxis, axis_count> axes;
    std::size_t components = 0;       // 6 (steady) or 12 (unsteady: re, im of each of 6)
    std::vector<double> values;       // [n0][n1][n2][n3][components]
    std::vector<std::uint8_t> status; // [n0][n1][n2][n3]

    std::size_t point_count() const;
    // out receives `components` values. Returns flag bits (3 per axis, then flagged-point).
    unsigned evaluate(const double x[axis_count], double* out, bool extrapolate,
                      unsigned* hints) const;
};

} // namespace propload::rt
