#include "grid_axis.hpp"

#include "table_limits.hpp"

#include <algorithm>
#include <cmath>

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
        inverse_width_.push_back(1.0 / (breakpoints_[i + 1] - breakpoints_[i]));
    if (n < 2) return;
    step_ = (breakpoints_.back() - breakpoints_.front()) / static_cast<double>(n - 1);
    inverse_step_ = 1.0 / step_;
    uniform_ = true;
    for (std::size_t i = 0; i < n; ++i) {
        const double expected = breakpoints_.front() + step_ * static_cast<double>(i);
        if (std::abs(breakpoints_[i] - expected) > 1e-12 * (std::abs(expected) + step_))
            uniform_ = false;
    }
    if (uniform_) return;
    const double span = breakpoints_.back() - breakpoints_.front();
    double narrowest = span;
    for (std::size_t i = 0; i + 1 < n; ++i)
        narrowest = std::min(narrowest, breakpoints_[i + 1] - breakpoints_[i]);
    const double buckets = std::ceil(span / narrowest);
    if (!(buckets <= static_cast<double>(max_index_buckets))) return; // bisection instead
    const auto count = static_cast<std::size_t>(buckets);
    step_ = span / static_cast<double>(count);
    inverse_step_ = 1.0 / step_;
    bucket_cell_.resize(count);
    unsigned cell = 0;
    for (std::size_t k = 0; k < count; ++k) {
        const double left = breakpoints_.front() + step_ * static_cast<double>(k);
        while (cell + 2 < n && breakpoints_[cell + 1] <= left)
            ++cell;
        bucket_cell_[k] = cell;
    }
}

unsigned GridAxis::bisect(double x, unsigned* hint, unsigned* comparisons) const {
    const unsigned last_cell = static_cast<unsigned>(breakpoints_.size() - 2);
    unsigned count = 0;
    unsigned cell = 0;
    if (hint && *hint <= last_cell && x >= breakpoints_[*hint] && x < breakpoints_[*hint + 1]) {
        cell = *hint; // the common case of a time-stepping loop
        count = 2;
    } else {
        // Bisection for the last breakpoint <= x, clamped to the cells.
        unsigned lo = 0,
                 hi = last_cell + 1; // invariant: b[lo] <= x or lo = 0; b[hi] > x or hi = n-1
        while (hi - lo > 1) {
            const unsigned mid = lo + (hi - lo) / 2;
            ++count;
            if (x >= breakpoints_[mid])
                lo = mid;
            else
                hi = mid;
        }
        cell = lo > last_cell ? last_cell : lo;
    }
    if (comparisons) *comparisons = count;
    return cell;
}

} // namespace propload::rt
