#include "polar.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace propload {

namespace {
constexpr double pi = std::numbers::pi;
} // namespace

double Polar::wrap_to_circle(double alpha) {
    // Most angles are inside already: then the floor is 0, without its call.
    if (alpha >= -pi && alpha < unwrapped_high) return alpha;
    return alpha - 2.0 * pi * std::floor((alpha + pi) / (2.0 * pi));
}

Polar::Polar(PolarTable table)
    : table_(std::move(table)), lift_(table_.alpha_rad, table_.lift),
      drag_(table_.alpha_rad, table_.drag),
      covers_full_circle_(table_.alpha_rad.back() - table_.alpha_rad.front() >= 2.0 * pi - 1e-9) {
    // Each cell's bounds and sign, then runs of cells of one sign.
    const std::size_t cells = lift_.cell_count();
    std::vector<double> sign(cells);
    for (std::size_t i = 0; i < cells; ++i) {
        const auto lift = lift_.bounds_in_cell(i);
        const auto drag = drag_.bounds_in_cell(i);
        const auto lift_slope = lift_.slope_bounds_in_cell(i);
        const auto drag_slope = drag_.slope_bounds_in_cell(i);
        cell_ranges_.push_back({{lift.low, lift.high},
                                {drag.low, drag.high},
                                {lift_slope.low, lift_slope.high},
                                {drag_slope.low, drag_slope.high}});
        const auto largest = [](CubicSpline::Bounds b) { return std::max(-b.low, b.high); };
        curvature_coefficients_.push_back(
            lift_.largest_curvature_in_cell(i) + 2.0 * largest(lift_slope) + largest(lift) +
            drag_.largest_curvature_in_cell(i) + 2.0 * largest(drag_slope) + largest(drag));
        sign[i] = drag.low < 0.0                  ? 0.0
                  : lift.low > lift_sign_margin   ? 1.0
                  : lift.high < -lift_sign_margin ? -1.0
                                                  : 0.0;
    }
    for (std::size_t first = 0, last; first < cells; first = last) {
        for (last = first + 1; last < cells && sign[last] == sign[first];)
            ++last;
        lift_sign_runs_.insert(lift_sign_runs_.end(), last - first,
                               {sign[first], lift_.knot(first), lift_.knot(last)});
    }
}

LiftSignRun Polar::lift_sign_run(double alpha_b_rad) const {
    if (!inside_unwrapped(alpha_b_rad)) return {};
    // Clipped to the circle: at() wraps angles beyond it, so a table's rows past +-180 deg are
    // never the values there.
    const auto run = lift_sign_runs_[lift_.cell(alpha_b_rad)];
    return {run.sign, std::max(run.low_rad, -pi), std::min(run.high_rad, unwrapped_high)};
}

std::optional<PolarRanges> Polar::ranges_over(double low_rad, double high_rad) const {
    if (!inside_unwrapped(low_rad) || !inside_unwrapped(high_rad)) return {};
    const std::size_t first = lift_.cell(low_rad), last = lift_.cell(high_rad);
    auto ranges = cell_ranges_[first];
    for (std::size_t i = first + 1; i <= last; ++i) {
        const auto& cell = cell_ranges_[i];
        ranges = {hull(ranges.lift, cell.lift), hull(ranges.drag, cell.drag),
                  hull(ranges.lift_slope, cell.lift_slope),
                  hull(ranges.drag_slope, cell.drag_slope)};
    }
    return ranges;
}

std::optional<double> Polar::curvature_coefficient_over(double low_rad, double high_rad) const {
    if (!inside_unwrapped(low_rad) || !inside_unwrapped(high_rad)) return {};
    const std::size_t first = lift_.cell(low_rad), last = lift_.cell(high_rad);
    return *std::max_element(curvature_coefficients_.begin() + first,
                             curvature_coefficients_.begin() + last + 1);
}

SectionCoefficients Polar::at(double alpha_b_rad) const {
    double alpha = wrap_to_circle(alpha_b_rad);
    if (!covers_full_circle_) {
        if (alpha > lift_.back_x())
            alpha -= pi;
        else if (alpha < lift_.front_x())
            alpha += pi;
    }
    if (!(alpha > lift_.front_x()) || !(alpha < lift_.back_x())) {
        const auto lift = lift_.value_and_slope(alpha);
        const auto drag = drag_.value_and_slope(alpha);
        return {lift.value, drag.value, lift.slope, drag.slope};
    }
    const std::size_t i = lift_.cell(alpha); // lift and drag share the angles of the table
    const auto lift = lift_.value_and_slope_in_cell(i, alpha);
    const auto drag = drag_.value_and_slope_in_cell(i, alpha);
    return {lift.value, drag.value, lift.slope, drag.slope};
}

} // namespace propload
