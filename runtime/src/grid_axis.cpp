#include "grid_axis.hpp"

#include "table_limits.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace propload::rt {

std::string axis_problem(const std::vector<double>& b) {
    if (b.empty()) return "no breakpoints";
    if (b.size() > max_axis_points)
        return std::to_string(b.size()) + " breakpoints (at most " +
               std::to_string(max_axis_points) + ")";
    for (std::size_t i = 0; i < b.size(); ++i) {
        if (!std::isfinite(b[i])) return "breakpoint " + std::to_string(i) + " is not finite";
        if (i == 0) continue;
        const double width = b[i] - b[i - 1];
        if (!(width > 0.0)) return "breakpoints do not increase strictly";
        const double magnitude = std::max(std::abs(b[i]), std::abs(b[i - 1]));
        if (!std::isnormal(width) || !std::isfinite(1.0 / width) || width < 1e-12 * magnitude)
            return "cell " + std::to_string(i - 1) + " is too narrow to resolve";
    }
    if (!std::isfinite(b.back() - b.front())) return "the span is not finite";
    return "";
}

GridAxis::GridAxis(std::vector<double> breakpoints) : breakpoints_(std::move(breakpoints)) {
    const std::size_t n = breakpoints_.size();
    for (std::size_t i = 0; i + 1 < n; ++i)
        cells_.push_back(
            {breakpoints_[i], breakpoints_[i + 1], 1.0 / (breakpoints_[i + 1] - breakpoints_[i])});
    if (n < 2) {
        // No cell: one that holds no x, for a hinted lookup's first try (locate_in_hinted_cell).
        cells_.push_back({std::numeric_limits<double>::infinity(),
                          -std::numeric_limits<double>::infinity(), 0.0});
        return;
    }
    last_cell_ = static_cast<unsigned>(cells_.size() - 1);
    inside_low_ = breakpoints_.front();
    inside_high_ = breakpoints_.back();
    const double span = breakpoints_.back() - breakpoints_.front();
    double narrowest = span;
    for (std::size_t i = 0; i + 1 < n; ++i)
        narrowest = std::min(narrowest, breakpoints_[i + 1] - breakpoints_[i]);
    // Buckets narrower than the narrowest cell by a bucket in count, a margin of at least 2^-18
    // of a bucket that the round-off of bucket_of (about 1e-16 of count buckets) cannot cross:
    // no two breakpoints share a bucket (build_index_map checks it, and leaves the axis to
    // bisection if they did). Beyond max_index_buckets, bisection.
    const double count = std::ceil(span / narrowest) + 1.0;
    if (count <= static_cast<double>(max_index_buckets))
        build_index_map(static_cast<std::size_t>(count));
}

void GridAxis::build_index_map(std::size_t count) {
    inverse_bucket_width_ =
        static_cast<double>(count) / (breakpoints_.back() - breakpoints_.front());
    last_bucket_ = static_cast<double>(count - 1);
    buckets_.assign(count, {std::numeric_limits<double>::infinity(), 0u});
    for (std::size_t j = 1; j + 1 < breakpoints_.size(); ++j) {
        Bucket& bucket = buckets_[bucket_of(breakpoints_[j])];
        if (bucket.breakpoint != std::numeric_limits<double>::infinity()) {
            buckets_.clear();
            return;
        }
        bucket.breakpoint = breakpoints_[j];
    }
    unsigned before = 0;
    for (Bucket& bucket : buckets_) {
        bucket.cells_before = before;
        if (bucket.breakpoint != std::numeric_limits<double>::infinity()) ++before;
    }
}

CellPosition GridAxis::locate_outside(double x, bool extrapolate, unsigned* hint) const {
    if (x != x) return {0, x, 4u}; // NaN
    if (breakpoints_.size() == 1)
        return {0, 0.0, x < breakpoints_[0] ? 1u : x > breakpoints_[0] ? 2u : 0u};
    if (x == breakpoints_.back()) { // the last breakpoint: its value bit for bit
        if (hint) *hint = last_cell_;
        return {last_cell_, 1.0, 0u};
    }
    const bool below = x < breakpoints_.front();
    const unsigned i = below ? 0u : last_cell_;
    if (hint) *hint = i;
    const double t = extrapolate ? (x - cells_[i].low) * cells_[i].inverse_width
                     : below     ? 0.0
                                 : 1.0;
    return {i, t, below ? 1u : 2u};
}

bool GridAxis::uniform() const {
    const std::size_t n = breakpoints_.size();
    if (n < 2) return false;
    const double step = (breakpoints_.back() - breakpoints_.front()) / static_cast<double>(n - 1);
    for (std::size_t i = 0; i < n; ++i) {
        const double expected = breakpoints_.front() + step * static_cast<double>(i);
        if (std::abs(breakpoints_[i] - expected) > 1e-12 * (std::abs(expected) + step))
            return false;
    }
    return true;
}

unsigned GridAxis::comparisons_to_locate(double x) const {
    if (index_mapped()) return 1;
    unsigned count = 0;
    bisect(x, &count);
    return count;
}

unsigned GridAxis::bisect(double x, unsigned* comparisons) const {
    // The last breakpoint <= x, clamped to the cells. Invariant: b[lo] <= x or lo = 0; b[hi] > x
    // or hi = n - 1.
    const unsigned last_cell = static_cast<unsigned>(breakpoints_.size() - 2);
    unsigned count = 0, lo = 0, hi = last_cell + 1;
    while (hi - lo > 1) {
        const unsigned mid = lo + (hi - lo) / 2;
        ++count;
        if (x >= breakpoints_[mid])
            lo = mid;
        else
            hi = mid;
    }
    if (comparisons) *comparisons = count;
    return lo > last_cell ? last_cell : lo;
}

} // namespace propload::rt
