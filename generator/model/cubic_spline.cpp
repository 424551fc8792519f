#include "cubic_spline.hpp"

#include <algorithm>
#include <cassert>
#include <cmath>

namespace propload {

CubicSpline::CubicSpline(std::span<const double> x, std::span<const double> y)
    : x_(x.begin(), x.end()), y_(y.begin(), y.end()), second_derivative_(x.size(), 0.0) {
    assert(x.size() == y.size() && !x.empty());
    const std::size_t n = x_.size();
    if (n >= 2) {
        // Bins of the index map: as wide as the narrowest cell, at most 64 per cell on average.
        double narrowest = x_.back() - x_.front();
        for (std::size_t i = 0; i + 1 < n; ++i)
            narrowest = std::min(narrowest, x_[i + 1] - x_[i]);
        const double span = x_.back() - x_.front();
        const double bins = std::min(std::ceil(span / narrowest), 64.0 * static_cast<double>(n));
        bins_per_unit_ = bins / span;
        first_cell_of_bin_.resize(static_cast<std::size_t>(bins) + 1);
        std::size_t i = 0;
        for (std::size_t b = 0; b < first_cell_of_bin_.size(); ++b) {
            const double start = x_.front() + static_cast<double>(b) / bins_per_unit_;
            while (i + 2 < n && x_[i + 1] <= start)
                ++i;
            first_cell_of_bin_[b] = i;
        }
    }
    if (n < 3) return; // linear (n == 2) or constant (n == 1): second derivatives stay zero
    // Tridiagonal system for the second derivatives with natural end conditions (Thomas algorithm).
    std::vector<double> diag(n, 1.0), upper(n, 0.0), rhs(n, 0.0);
    for (std::size_t i = 1; i + 1 < n; ++i) {
        const double h0 = x_[i] - x_[i - 1];
        const double h1 = x_[i + 1] - x_[i];
        const double lower = h0 / 6.0;
        diag[i] = (h0 + h1) / 3.0;
        upper[i] = h1 / 6.0;
        rhs[i] = (y_[i + 1] - y_[i]) / h1 - (y_[i] - y_[i - 1]) / h0;
        const double m = lower / diag[i - 1];
        diag[i] -= m * upper[i - 1];
        rhs[i] -= m * rhs[i - 1];
    }
    for (std::size_t i = n - 2; i >= 1; --i) {
        second_derivative_[i] = (rhs[i] - upper[i] * second_derivative_[i + 1]) / diag[i];
    }
}

std::size_t CubicSpline::cell(double x) const {
    const auto bin = static_cast<std::size_t>((x - x_.front()) * bins_per_unit_);
    std::size_t i = first_cell_of_bin_[std::min(bin, first_cell_of_bin_.size() - 1)];
    while (i + 2 < x_.size() && x_[i + 1] <= x)
        ++i;
    while (i > 0 && x < x_[i]) // a bin start rounded past x
        --i;
    return i;
}

CubicSpline::Sample CubicSpline::value_and_slope(double x) const {
    assert(!x_.empty());
    if (x_.size() == 1 || !(x > x_.front())) return {y_.front(), 0.0};
    if (x >= x_.back()) return {y_.back(), 0.0};
    return value_and_slope_in_cell(cell(x), x);
}

CubicSpline::Sample CubicSpline::value_and_slope_in_cell(std::size_t i, double x) const {
    const double h = x_[i + 1] - x_[i];
    const double a = (x_[i + 1] - x) / h;
    const double b = 1.0 - a;
    const double m0 = second_derivative_[i];
    const double m1 = second_derivative_[i + 1];
    const double value =
        a * y_[i] + b * y_[i + 1] + ((a * a * a - a) * m0 + (b * b * b - b) * m1) * h * h / 6.0;
    const double slope =
        (y_[i + 1] - y_[i]) / h + ((1.0 - 3.0 * a * a) * m0 + (3.0 * b * b - 1.0) * m1) * h / 6.0;
    return {value, slope};
}

} // namespace propload
