#pragma once
// One axis of a lookup table: strictly increasing breakpoints, and the cell that holds a query.
// A uniform axis is located by arithmetic. A non-uniform one by an index map: buckets of equal
// width, no wider than the narrowest cell, each holding the cell of its left end, so that the
// bucket of x and at most two comparisons give the cell (O(1), as on a uniform axis). Only an
// axis whose map would exceed max_index_buckets falls back to a hint check and a binary search
// (at most ceil(log2 n) + 3 comparisons). No allocation after construction.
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

    // The breakpoint comparisons the search for x makes (without a hint): 2 at most on a uniform
    // or index-mapped axis, and at most ceil(log2(n)) + 2 on any other; the test of the bound
    // uses it.
    unsigned comparisons_to_locate(double x) const {
        unsigned count = 0;
        search(x, nullptr, &count);
        return count;
    }

    const std::vector<double>& breakpoints() const { return breakpoints_; }
    std::size_t size() const { return breakpoints_.size(); }
    bool uniform() const { return uniform_; }
    bool index_mapped() const { return !bucket_cell_.empty(); }

    static constexpr std::size_t max_index_buckets = std::size_t{1} << 20;

  private:
    inline unsigned search(double x, unsigned* hint, unsigned* comparisons = nullptr) const;
    unsigned bisect(double x, unsigned* hint, unsigned* comparisons) const;
    std::vector<double> breakpoints_;
    std::vector<double> inverse_width_; // 1 / (b[i+1] - b[i]) per cell: no division in a lookup
    bool uniform_ = false;
    double step_ = 0.0, inverse_step_ = 0.0; // of the breakpoints (uniform) or of the buckets
    std::vector<unsigned> bucket_cell_;      // cell holding each bucket's left end
};

// Inline: the hot path of every lookup.
CellPosition GridAxis::locate(double x, bool extrapolate, unsigned* hint) const {
    if (x != x) return {0, x, 4u}; // NaN
    if (breakpoints_.size() == 1)
        return {0, 0.0, x < breakpoints_[0] ? 1u : x > breakpoints_[0] ? 2u : 0u};
    const unsigned flags = x < breakpoints_.front() ? 1u : x > breakpoints_.back() ? 2u : 0u;
    const unsigned i = search(x, hint);
    if (hint) *hint = i;
    // At the upper breakpoint exactly 1, so that a node's value comes back bit for bit.
    double t = x == breakpoints_[i + 1] ? 1.0 : (x - breakpoints_[i]) * inverse_width_[i];
    if (!extrapolate) t = t < 0.0 ? 0.0 : t > 1.0 ? 1.0 : t;
    return {i, t, flags};
}

unsigned GridAxis::search(double x, unsigned* hint, unsigned* comparisons) const {
    if (!uniform_ && bucket_cell_.empty()) return bisect(x, hint, comparisons);
    const unsigned last_cell = static_cast<unsigned>(breakpoints_.size() - 2);
    const double c = (x - breakpoints_.front()) * inverse_step_;
    const unsigned last = uniform_ ? last_cell : static_cast<unsigned>(bucket_cell_.size() - 1);
    // Written so that no NaN or out-of-range value reaches the cast, which truncates: the floor
    // of a positive c, without a call to floor (no rounding instruction in baseline x86-64).
    const unsigned k = c >= static_cast<double>(last) ? last
                       : c > 0.0                      ? static_cast<unsigned>(c)
                                                      : 0u;
    unsigned cell = uniform_ ? k : bucket_cell_[k];
    // A bucket holds at most one breakpoint, and round-off may put x one bucket off: step to the
    // cell that really holds x.
    unsigned count = 1;
    if (cell < last_cell && x >= breakpoints_[cell + 1]) {
        ++cell;
    } else {
        ++count;
        if (cell > 0 && x < breakpoints_[cell]) --cell;
    }
    if (comparisons) *comparisons = count;
    return cell;
}

} // namespace propload::rt
