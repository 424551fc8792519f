#pragma once
// One axis of a lookup table: strictly increasing breakpoints, and the cell that holds a query.
// An axis is located through an index map: buckets of equal width, each holding at most one
// interior breakpoint. The bucket of x is computed with the same arithmetic when the map is
// built and at a lookup, and that arithmetic is monotonic in x, so every breakpoint of an
// earlier bucket is below x and every one of a later bucket above it: the bucket's count of
// the breakpoints before it and one comparison with its own breakpoint give the cell exactly,
// O(1) and without a branch, round-off included (ieee_arithmetic.hpp). Only an axis whose map would
// exceed max_index_buckets falls back to a binary search (at most ceil(log2 n) comparisons). With a
// hint, the previous cell is tried first. No allocation after construction.
#include "ieee_arithmetic.hpp"

#include <algorithm>
#include <cstddef>
#include <string>
#include <vector>

namespace propload::rt {

struct CellPosition {
    unsigned index;  // lower breakpoint of the cell (0 for a single-breakpoint axis)
    double fraction; // position in the cell: 0 at index, 1 at index + 1 (outside [0, 1] when
                     // extrapolating)
    unsigned flags;  // 1 below, 2 above, 4 NaN
};

// Why breakpoints cannot make an axis (empty, too many, not finite, not strictly increasing, or
// cells too narrow to resolve in double precision: a width below 1e-12 of the breakpoints'
// magnitude, or subnormal); empty when they can.
std::string axis_problem(const std::vector<double>& breakpoints);

class GridAxis {
  public:
    GridAxis() = default;
    explicit GridAxis(std::vector<double> breakpoints); // precondition: axis_problem is empty

    inline CellPosition locate(double x, bool extrapolate, unsigned* hint) const;
    // Whether x lies in [first breakpoint, last breakpoint) (false for NaN, and on an axis of a
    // single breakpoint): then locate_inside gives locate's answer without its tests for NaN,
    // range and extrapolation (the hot path of a lookup).
    bool holds(double x) const { return x >= inside_low_ && x < inside_high_; }
    inline CellPosition locate_inside(double x, unsigned* hint) const;
    // Whether x lies in the hinted cell (clamped to the axis; false for NaN, and on an axis of a
    // single breakpoint, whose one stored cell holds nothing), and into p the position
    // locate_inside would give for it there: a hinted lookup's first try, which needs no range
    // test (every cell lies inside the axis) and leaves the hint as it is.
    inline bool locate_in_hinted_cell(double x, unsigned hint, CellPosition& p) const;

    // The breakpoint comparisons the search for x makes (without a hint): 1 on an index-mapped
    // axis, and at most ceil(log2(n)) on any other; the test of the bound uses it.
    unsigned comparisons_to_locate(double x) const;

    const std::vector<double>& breakpoints() const { return breakpoints_; }
    std::size_t size() const { return breakpoints_.size(); }
    bool uniform() const; // equally spaced breakpoints (to 1e-12 of the step)
    bool index_mapped() const { return !buckets_.empty(); }

    static constexpr std::size_t max_index_buckets = std::size_t{1} << 18;

  private:
    struct Bucket {
        double breakpoint;     // the interior breakpoint in the bucket, or +infinity
        unsigned cells_before; // interior breakpoints in the buckets before it
    };
    struct Cell {
        double low, high;     // its breakpoints
        double inverse_width; // 1 / (high - low): no division in a lookup
    };
    inline unsigned bucket_of(double x) const;
    inline unsigned search(double x) const; // the cell of x in [first, last breakpoint)
    unsigned bisect(double x, unsigned* comparisons) const;
    CellPosition locate_outside(double x, bool extrapolate, unsigned* hint) const;
    void build_index_map(std::size_t count);

    std::vector<double> breakpoints_;
    std::vector<Cell> cells_;
    double inverse_bucket_width_ = 0.0;
    double last_bucket_ = 0.0; // the index of the last bucket
    std::vector<Bucket> buckets_;
    double inside_low_ = 1.0, inside_high_ = 0.0; // [first, last) breakpoint; empty for one
    unsigned last_cell_ = 0;
};

// Inline: the hot path of every lookup.
CellPosition GridAxis::locate(double x, bool extrapolate, unsigned* hint) const {
    if (holds(x)) return locate_inside(x, hint);
    return locate_outside(x, extrapolate, hint);
}

unsigned GridAxis::bucket_of(double x) const {
    // x from the first breakpoint to the last (no NaN, c >= 0): the truncation is the floor,
    // without a call to floor (no rounding instruction in baseline x86-64) and without a branch.
    const double c = (x - inside_low_) * inverse_bucket_width_;
    return static_cast<unsigned>(std::min(c, last_bucket_));
}

unsigned GridAxis::search(double x) const {
    if (buckets_.empty()) return bisect(x, nullptr);
    const Bucket& bucket = buckets_[bucket_of(x)];
    return bucket.cells_before + static_cast<unsigned>(x >= bucket.breakpoint);
}

bool GridAxis::locate_in_hinted_cell(double x, unsigned hint, CellPosition& p) const {
    const unsigned i = std::min(hint, last_cell_);
    const Cell& cell = cells_[i];
    p = {i, (x - cell.low) * cell.inverse_width, 0u};
    return (x >= cell.low) & (x < cell.high);
}

CellPosition GridAxis::locate_inside(double x, unsigned* hint) const {
    unsigned i;
    if (hint) {
        // A time-stepping loop: the cell of the previous lookup (clamped: the hint is the
        // caller's memory), whose bounds load before x is known; tested in one branch, which
        // random queries predict as failing.
        i = std::min(*hint, last_cell_);
        const Cell& hinted = cells_[i];
        if (!((x >= hinted.low) & (x < hinted.high))) i = search(x);
        *hint = i;
    } else {
        i = search(x);
    }
    // Below the last breakpoint: t < 1 but for round-off, and exactly 0 at a breakpoint, so
    // that a node's value comes back bit for bit.
    const Cell& cell = cells_[i];
    return {i, (x - cell.low) * cell.inverse_width, 0u};
}

} // namespace propload::rt
