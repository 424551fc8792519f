#pragma once
// Multilinear interpolation in a LookupTable for fixed dimension and component counts: one cell
// search per axis, then (1 - u) a + u b along each axis in turn, unrolled at compile time: exact
// at the nodes (a at u = 0, b at u = 1: a node's value comes back bit for bit).
// Always inline, so that the C API's lookups compile into one function with the kernel (in each
// of its instruction-set clones, isa_clones.hpp, whatever the compiler's inlining budget) and a
// batch loop keeps the table's constants in registers. No allocation, no exceptions.
#include "../include/propload/runtime.h"
#include "lookup_table.hpp"

#include <limits>

namespace propload::rt {

// Whether a corner of non-zero weight was flagged (or not computed): the slow path, taken only
// where the cell is not known to be clean (LookupTable::prepare).
template <std::size_t D>
inline bool corner_flagged(const LookupTable& t, std::size_t base, const std::size_t* step,
                           const double* upper) {
    for (unsigned corner = 0; corner < (1u << D); ++corner) {
        double w = 1.0;
        std::size_t point = base;
        for (std::size_t a = 0; a < D; ++a) {
            const bool up = ((corner >> a) & 1u) != 0;
            w *= up ? upper[a] : 1.0 - upper[a];
            point += up ? step[a] : 0;
        }
        if (w != 0.0 && t.status[point] != converged) return true;
    }
    return false;
}

// The values at the cell's corners on axes A.. D-1 (those before A fixed by v), blended.
template <std::size_t A, std::size_t D, std::size_t C>
[[gnu::always_inline]] inline void blend_from(const double* v, const std::size_t* offset,
                                              const double* u, double* out) {
    if constexpr (A + 1 == D) { // the last axis straight from the table, no copy
        const double* upper = v + offset[A];
        for (std::size_t c = 0; c < C; ++c)
            out[c] = (1.0 - u[A]) * v[c] + u[A] * upper[c];
    } else {
        double lower[C], upper[C];
        blend_from<A + 1, D, C>(v, offset, u, lower);
        blend_from<A + 1, D, C>(v + offset[A], offset, u, upper);
        for (std::size_t c = 0; c < C; ++c)
            out[c] = (1.0 - u[A]) * lower[c] + u[A] * upper[c];
    }
}

// The index of the cell's lowest corner.
template <std::size_t D>
[[gnu::always_inline]] inline std::size_t lowest_corner(const LookupTable& t,
                                                        const CellPosition* p) {
    std::size_t base = 0;
    for (std::size_t a = 0; a < D; ++a)
        base += p[a].index * t.point_step[a];
    return base;
}

// Whether every corner of the cell whose lowest corner is `base` converged, as prepare() found.
inline bool known_clean(const LookupTable& t, std::size_t base) {
    return !t.clean_cells.empty() && t.clean_cells[base];
}

// The corners of the cell whose lowest corner is `base` blended, without their status.
template <std::size_t D, std::size_t C>
[[gnu::always_inline]] inline void blend_corners(const LookupTable& t, std::size_t base,
                                                 const CellPosition* p, double* out) {
    std::size_t offset[D];
    double u[D];
    for (std::size_t a = 0; a < D; ++a) {
        offset[a] = t.point_step[a] * C;
        u[a] = p[a].fraction;
    }
    blend_from<0, D, C>(t.values.data() + base * C, offset, u, out);
}

// Whether a corner of non-zero weight of the cell whose lowest corner is `base` is flagged: the
// flag bit or 0.
template <std::size_t D>
[[gnu::always_inline]] inline unsigned cell_flags(const LookupTable& t, std::size_t base,
                                                  const CellPosition* p) {
    if (known_clean(t, base)) return 0;
    double u[D];
    for (std::size_t a = 0; a < D; ++a)
        u[a] = p[a].fraction;
    return corner_flagged<D>(t, base, t.point_step.data(), u) ? PROPLOAD_RT_FLAGGED_POINT : 0u;
}

// The corners blended into all C components of the table, of which S are stored (the others are
// zero at every point, LookupTable::prepare), without their status.
template <std::size_t D, std::size_t S, std::size_t C>
[[gnu::always_inline]] inline void blend_stored_corners(const LookupTable& t, std::size_t base,
                                                        const CellPosition* p, double* out) {
    if constexpr (S == C) {
        blend_corners<D, C>(t, base, p, out);
    } else {
        double stored[S];
        blend_corners<D, S>(t, base, p, stored);
        for (std::size_t c = 0; c < C; ++c)
            out[c] = 0.0;
        for (std::size_t k = 0; k < S; ++k)
            out[t.stored_component[k]] = stored[k];
    }
}

// blend_stored_corners for the count t stores (one predictable branch): the counts prepare()
// compacts to.
template <std::size_t D, std::size_t C>
[[gnu::always_inline]] inline void blend_component_corners(const LookupTable& t, std::size_t base,
                                                           const CellPosition* p, double* out) {
    if (t.stored_components == 4) return blend_stored_corners<D, 4, C>(t, base, p, out);
    if constexpr (C == 12) {
        if (t.stored_components == 8) return blend_stored_corners<D, 8, C>(t, base, p, out);
    }
    blend_stored_corners<D, C, C>(t, base, p, out);
}

// All C components of the cell blended, and whether a corner of non-zero weight is flagged.
template <std::size_t D, std::size_t C>
[[gnu::always_inline]] inline unsigned blend_components(const LookupTable& t, const CellPosition* p,
                                                        double* out) {
    const std::size_t base = lowest_corner<D>(t, p);
    blend_component_corners<D, C>(t, base, p, out);
    return cell_flags<D>(t, base, p);
}

// A query with a coordinate outside its axis, or NaN: out of line, so that the common case
// stays small. Returns the flags.
template <std::size_t D>
[[gnu::noinline]] unsigned locate_outside(const LookupTable& t, const double* x, bool extrapolate,
                                          unsigned* hints, CellPosition* p) {
    unsigned flags = 0;
    for (std::size_t a = 0; a < D; ++a) {
        p[a] = t.axes[a].locate(x[a], extrapolate, hints ? hints + a : nullptr);
        flags |= p[a].flags << (3 * a);
    }
    return flags;
}

// Whether every axis holds its coordinate (the common case: no range, NaN or extrapolation
// tests), and then the cell of x on t's axes, into p.
template <std::size_t D>
[[gnu::always_inline]] inline bool all_inside(const LookupTable& t, const double* x) {
    bool inside = true;
    for (std::size_t a = 0; a < D; ++a)
        inside &= t.axes[a].holds(x[a]);
    return inside;
}

template <std::size_t D>
[[gnu::always_inline]] inline void locate_inside(const LookupTable& t, const double* x,
                                                 unsigned* hints, CellPosition* p) {
    for (std::size_t a = 0; a < D; ++a)
        p[a] = t.axes[a].locate_inside(x[a], hints ? hints + a : nullptr);
}

// Whether every coordinate lies in its hinted cell, with the cell's positions into p.
template <std::size_t D>
[[gnu::always_inline]] inline bool locate_in_hinted_cells(const LookupTable& t, const double* x,
                                                          const unsigned* hints, CellPosition* p) {
    bool held = true;
    for (std::size_t a = 0; a < D; ++a)
        held &= t.axes[a].locate_in_hinted_cell(x[a], hints[a], p[a]);
    return held;
}

// The cell of x on t's axes, into p; returns the flags (those of a NaN: nan_flags).
template <std::size_t D>
[[gnu::always_inline]] inline unsigned locate_cell(const LookupTable& t, const double* x,
                                                   bool extrapolate, unsigned* hints,
                                                   CellPosition* p) {
    if (!all_inside<D>(t, x)) return locate_outside<D>(t, x, extrapolate, hints, p);
    locate_inside<D>(t, x, hints, p);
    return 0;
}

inline constexpr unsigned nan_flags =
    PROPLOAD_RT_NAN(0) | PROPLOAD_RT_NAN(1) | PROPLOAD_RT_NAN(2) | PROPLOAD_RT_NAN(3);

// locate_and_blend for a query with a coordinate outside its axis, or NaN (NaN out): out of
// line, so that the common case stays small.
template <std::size_t D, std::size_t C, class Blend>
[[gnu::noinline]] unsigned locate_outside_and_blend(const LookupTable& t, const double* x,
                                                    double* out, bool extrapolate, unsigned* hints,
                                                    Blend blend) {
    CellPosition p[D];
    const unsigned flags = locate_outside<D>(t, x, extrapolate, hints, p);
    if (flags & nan_flags) {
        for (std::size_t c = 0; c < C; ++c)
            out[c] = std::numeric_limits<double>::quiet_NaN();
        return flags;
    }
    return flags | blend(p, out);
}

// The cell of x located, then blend(p, out) into its C outputs.
template <std::size_t D, std::size_t C, class Blend>
[[gnu::always_inline]] inline unsigned locate_and_blend(const LookupTable& t, const double* x,
                                                        double* out, bool extrapolate,
                                                        unsigned* hints, Blend blend) {
    CellPosition p[D];
    // A time-stepping loop's common case: every coordinate still in the previous lookup's cell
    // (one branch, no range tests, the hints unchanged).
    if (hints && locate_in_hinted_cells<D>(t, x, hints, p)) return blend(p, out);
    if (!all_inside<D>(t, x))
        return locate_outside_and_blend<D, C>(t, x, out, extrapolate, hints, blend);
    locate_inside<D>(t, x, hints, p);
    return blend(p, out);
}

// All C components of t at x.
template <std::size_t D, std::size_t C>
[[gnu::always_inline]] inline unsigned interpolate(const LookupTable& t, const double* x,
                                                   double* out, bool extrapolate, unsigned* hints) {
    return locate_and_blend<D, C>(
        t, x, out, extrapolate, hints,
        [&t](const CellPosition* p, double* o) { return blend_components<D, C>(t, p, o); });
}

// The S stored components of t at x, in their stored order (precondition: t stores S).
template <std::size_t D, std::size_t S>
[[gnu::always_inline]] inline unsigned interpolate_stored(const LookupTable& t, const double* x,
                                                          double* stored, bool extrapolate,
                                                          unsigned* hints) {
    return locate_and_blend<D, S>(t, x, stored, extrapolate, hints,
                                  [&t](const CellPosition* p, double* o) {
                                      const std::size_t base = lowest_corner<D>(t, p);
                                      blend_corners<D, S>(t, base, p, o);
                                      return cell_flags<D>(t, base, p);
                                  });
}

} // namespace propload::rt
