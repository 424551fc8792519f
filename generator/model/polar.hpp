#pragma once
// One airfoil section's lift and drag coefficients against the blade angle of attack alpha_b,
// interpolated by natural cubic splines (thesis sec. 3.3). Angles in radians.
#include "cubic_spline.hpp"
#include "interval.hpp"

#include <algorithm>
#include <cstddef>
#include <numbers>
#include <optional>
#include <string>
#include <vector>

namespace propload {

struct PolarTable {
    std::vector<double> alpha_rad; // strictly increasing
    std::vector<double> lift;      // cL
    std::vector<double> drag;      // cD
    std::string source;            // where the table came from (file name), for messages
};

struct SectionCoefficients {
    double lift;       // cL
    double drag;       // cD
    double lift_slope; // dcL / dalpha_b, per radian
    double drag_slope; // dcD / dalpha_b, per radian
};

// cL and cD without their slopes.
struct LiftDrag {
    double lift, drag;
};

// A run of a polar's cells over which cL keeps one sign, by more than lift_sign_margin, and
// cD >= 0: the section solver's scan finds no root on one side of phi0 while the angle of attack
// stays in it (solve_section).
struct LiftSignRun {
    double sign = 0.0; // +1 or -1; 0: no run at that angle
    double low_rad = 0.0, high_rad = 0.0;
};
inline constexpr double lift_sign_margin = 1e-6;

// One cell of a polar's table, [low_rad, high_rad], and the least and greatest cL and cD on it
// (CubicSpline::bounds_in_cell).
struct PolarCellBounds {
    double low_rad, high_rad;
    double lift_low, lift_high, drag_low, drag_high;
};

// The ranges of cL, cD and their slopes in alpha_b over a set of angles of attack.
struct PolarRanges {
    Interval lift, drag, lift_slope, drag_slope;
};

class Polar {
  public:
    explicit Polar(PolarTable table);

    // Coefficients at any alpha_b. The angle is first wrapped into [-pi, pi); a table that covers
    // less than the full circle is continued with period pi beyond its ends (the symmetry of a
    // flat plate, whose cL = sin 2a and cD ~ sin^2 a repeat every 180 deg), and held at its end
    // values where even that leaves its range.
    SectionCoefficients at(double alpha_b_rad) const;
    // cL and cD alone, as at() gives them: inline, for the section solver's scan, which needs
    // them at every step.
    inline LiftDrag lift_drag_at(double alpha_b_rad) const;

    // The run holding alpha_b, for an angle inside the table (no wrap, no continuation beyond
    // its ends); elsewhere no run.
    LiftSignRun lift_sign_run(double alpha_b_rad) const;
    // Visits the cells from the one holding alpha_b (inside the table, as lift_sign_run) towards
    // increasing angles (direction > 0) or decreasing ones, until visit(const PolarCellBounds&)
    // returns false or the table ends.
    template <class Visit>
    void visit_cells_from(double alpha_b_rad, double direction, Visit&& visit) const;
    // Over the cells of the table that [low_rad, high_rad] spans, for angles inside the table
    // that at() does not wrap (elsewhere none): the ranges of cL, cD and their slopes, and the
    // greatest of |cL''| + 2 |cL'| + |cL| + |cD''| + 2 |cD'| + |cD| (each term the greatest in a
    // cell; ' is d/dalpha_b), which bounds |d2/dx2 (cL cos x - cD sin x)| for alpha_b moving
    // with x (the section solver's curvature bound).
    std::optional<PolarRanges> ranges_over(double low_rad, double high_rad) const;
    std::optional<double> curvature_coefficient_over(double low_rad, double high_rad) const;

    const PolarTable& table() const { return table_; }

  private:
    // Angles in [-pi, this) are inside the circle already: no wrap (the bound keeps clear of
    // alpha + pi rounding to 2 pi).
    static constexpr double unwrapped_high = std::numbers::pi - 1e-9;
    static double wrap_to_circle(double alpha);

    PolarTable table_;
    CubicSpline lift_, drag_;
    bool covers_full_circle_;
    bool inside_unwrapped(double alpha) const {
        return alpha >= -std::numbers::pi && alpha < unwrapped_high && alpha > lift_.front_x() &&
               alpha < lift_.back_x();
    }

    // Per cell of the table (its ends are the spline's knots).
    std::vector<PolarRanges> cell_ranges_;
    std::vector<LiftSignRun> lift_sign_runs_;
    std::vector<double> curvature_coefficients_;
};

LiftDrag Polar::lift_drag_at(double alpha_b_rad) const {
    // at()'s common case: an angle that needs no wrap, inside the table's range.
    const double alpha = alpha_b_rad;
    if (inside_unwrapped(alpha)) {
        const std::size_t i = lift_.cell(alpha);
        return {lift_.value_and_slope_in_cell(i, alpha).value,
                drag_.value_and_slope_in_cell(i, alpha).value};
    }
    const auto c = at(alpha);
    return {c.lift, c.drag};
}

template <class Visit>
void Polar::visit_cells_from(double alpha_b_rad, double direction, Visit&& visit) const {
    if (!inside_unwrapped(alpha_b_rad)) return;
    const std::ptrdiff_t step = direction > 0.0 ? 1 : -1;
    const auto cells = static_cast<std::ptrdiff_t>(cell_ranges_.size());
    for (auto i = static_cast<std::ptrdiff_t>(lift_.cell(alpha_b_rad)); i >= 0 && i < cells;
         i += step) {
        // A cell reaching past the circle is visited clipped to it, and is the last: at() wraps
        // angles beyond the circle, so a table's rows past +-180 deg are never the values there.
        const auto cell = static_cast<std::size_t>(i);
        const double low = lift_.knot(cell), high = lift_.knot(cell + 1);
        const auto& r = cell_ranges_[cell];
        const bool last = low < -std::numbers::pi || high > unwrapped_high;
        if (!visit(PolarCellBounds{std::max(low, -std::numbers::pi), std::min(high, unwrapped_high),
                                   r.lift.low, r.lift.high, r.drag.low, r.drag.high}) ||
            last)
            return;
    }
}

} // namespace propload
