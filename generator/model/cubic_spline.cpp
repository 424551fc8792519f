#include "cubic_spline.hpp"

#include <algorithm>
#include <cassert>
#include <cmath>

namespace propload {

CubicSpline::CubicSpline(std::span<const double> x, std::span<const double> y)
    : x_(x.begin(), x.end()), y_(y.begin(), y.end()), second_derivative_(x.size(), 0.0) {
    assert(x.size() == y.size() && !x.empty());
    const std::size_t n = x_.size();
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

CubicSpline::Sample CubicSpline::value_and_slope(double x) const {
    assert(!x_.empty());
    // NaN compares false with every knot: without this the search below would run off the end.
    if (std::isnan(x)) return {x, x};
    if (x_.size() == 1 || x <= x_.front()) return {y_.front(), 0.0};
    if (x >= x_.back()) return {y_.back(), 0.0};
    const auto upper = std::upper_bound(x_.begin(), x_.end(), x);
    const std::size_t i = static_cast<std::size_t>(upper - x_.begin()) - 1;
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
