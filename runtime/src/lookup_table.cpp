#include "lookup_table.hpp"

#include "../include/propload/runtime.h"

#include <cmath>
#include <limits>

namespace propload::rt {

std::size_t LookupTable::point_count() const {
    std::size_t n = 1;
    for (std::size_t a = 0; a < dimensions; ++a)
        n *= axes[a].size();
    return n;
}

namespace {

// The cell of the query on each axis: offset of its lowest corner, the stride to the upper
// corner (0 on a single-breakpoint axis) and the weights of the two sides.
struct Cell {
    std::size_t base = 0;
    std::size_t step[axis_count] = {};
    double lower[axis_count] = {}, upper[axis_count] = {};
};

// The blend of the 2^D corners, for fixed dimension and component counts (unrolled by the
// compiler). Corners of zero weight are skipped, so that at a node the stored value comes back
// bit for bit and a flagged neighbour that does not contribute does not flag the lookup.
template <std::size_t D, std::size_t C>
unsigned blend(const LookupTable& t, const Cell& cell, double* out) {
    double sum[C] = {};
    unsigned flagged = 0;
    for (unsigned corner = 0; corner < (1u << D); ++corner) {
        double w = 1.0;
        std::size_t point = cell.base;
        for (std::size_t a = 0; a < D; ++a) {
            const bool up = ((corner >> (D - 1 - a)) & 1u) != 0;
            w *= up ? cell.upper[a] : cell.lower[a];
            point += up ? cell.step[a] : 0;
        }
        if (w == 0.0) continue;
        flagged |= t.status[point] != converged ? 1u : 0u;
        const double* v = t.values.data() + point * C;
        for (std::size_t c = 0; c < C; ++c)
            sum[c] += w * v[c];
    }
    for (std::size_t c = 0; c < C; ++c)
        out[c] = sum[c];
    return flagged ? PROPLOAD_RT_FLAGGED_POINT : 0u;
}

// The 3-D table of 6 components (format version 2, steady): the hot path of every lookup,
// written out so that the compiler keeps everything in registers.
unsigned trilinear6(const LookupTable& t, const double* x, double* out, bool extrapolate,
                    unsigned* hints) {
    CellPosition p[3];
    unsigned flags = 0;
    for (std::size_t a = 0; a < 3; ++a) {
        p[a] = t.axes[a].locate(x[a], extrapolate, hints ? hints + a : nullptr);
        flags |= p[a].flags << (3 * a);
    }
    if (flags & (PROPLOAD_RT_NAN(0) | PROPLOAD_RT_NAN(1) | PROPLOAD_RT_NAN(2))) {
        for (std::size_t c = 0; c < 6; ++c)
            out[c] = std::numeric_limits<double>::quiet_NaN();
        return flags;
    }
    const std::size_t n1 = t.axes[1].size(), n2 = t.axes[2].size();
    const std::size_t s0 = t.axes[0].size() > 1 ? n1 * n2 : 0, s1 = n1 > 1 ? n2 : 0,
                      s2 = n2 > 1 ? 1 : 0;
    const std::size_t base = (p[0].index * n1 + p[1].index) * n2 + p[2].index;
    // A single-breakpoint axis has fraction 0: its upper corner has weight 0.
    const double u0 = p[0].fraction, u1 = p[1].fraction, u2 = p[2].fraction;
    const double l0 = 1.0 - u0, l1 = 1.0 - u1, l2 = 1.0 - u2;
    const double w[8] = {l0 * l1 * l2, l0 * l1 * u2, l0 * u1 * l2, l0 * u1 * u2,
                         u0 * l1 * l2, u0 * l1 * u2, u0 * u1 * l2, u0 * u1 * u2};
    const std::size_t corner[8] = {base,           base + s2,           base + s1,
                                   base + s1 + s2, base + s0,           base + s0 + s2,
                                   base + s0 + s1, base + s0 + s1 + s2};
    double sum[6] = {};
    bool flagged = false;
    for (std::size_t k = 0; k < 8; ++k) {
        // Zero weight: skipped, so that at a node the stored value comes back bit for bit and a
        // flagged neighbour that does not contribute does not flag the lookup.
        if (w[k] == 0.0) continue;
        flagged = flagged || t.status[corner[k]] != converged;
        const double* v = t.values.data() + corner[k] * 6;
        for (std::size_t c = 0; c < 6; ++c)
            sum[c] += w[k] * v[c];
    }
    for (std::size_t c = 0; c < 6; ++c)
        out[c] = sum[c];
    return flagged ? flags | PROPLOAD_RT_FLAGGED_POINT : flags;
}

} // namespace

unsigned LookupTable::evaluate(const double* x, double* out, bool extrapolate,
                               unsigned* hints) const {
    if (dimensions == 3 && components == 6) return trilinear6(*this, x, out, extrapolate, hints);
    Cell cell;
    std::size_t stride = 1;
    unsigned flags = 0;
    bool nan = false;
    for (std::size_t a = dimensions; a-- > 0;) {
        const CellPosition p = axes[a].locate(x[a], extrapolate, hints ? hints + a : nullptr);
        flags |= p.flags << (3 * a);
        nan = nan || (p.flags & 4u);
        cell.base += p.index * stride;
        const bool single = axes[a].size() == 1;
        cell.step[a] = single ? 0 : stride;
        cell.upper[a] = single ? 0.0 : p.fraction;
        cell.lower[a] = 1.0 - cell.upper[a];
        stride *= axes[a].size();
    }
    if (nan) {
        for (std::size_t c = 0; c < components; ++c)
            out[c] = std::numeric_limits<double>::quiet_NaN();
        return flags;
    }
    if (dimensions == 3)
        return flags | (components == 6 ? blend<3, 6>(*this, cell, out)
                                        : blend<3, 12>(*this, cell, out));
    return flags |
           (components == 6 ? blend<4, 6>(*this, cell, out) : blend<4, 12>(*this, cell, out));
}

} // namespace propload::rt
