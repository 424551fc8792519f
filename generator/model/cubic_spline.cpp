#include "cubic_spline.hpp"

#include <algorithm>
#include <cassert>
#include <cmath>

namespace propload {

namespace {

// Second derivatives of the natural cubic spline: a tridiagonal system with zero end values
// (Thomas algorithm). Zero throughout for fewer than 3 points (linear or constant).
std::vector<double> natural_second_derivatives(const std::vector<double>& x,
                                               const std::vector<double>& y) {
    const std::size_t n = x.size();
    std::vector<double> m(n, 0.0);
    if (n < 3) return m;
    std::vector<double> diag(n, 1.0), upper(n, 0.0), rhs(n, 0.0);
    for (std::size_t i = 1; i + 1 < n; ++i) {
        const double h0 = x[i] - x[i - 1];
        const double h1 = x[i + 1] - x[i];
        const double lower = h0 / 6.0;
        diag[i] = (h0 + h1) / 3.0;
        upper[i] = h1 / 6.0;
        rhs[i] = (y[i + 1] - y[i]) / h1 - (y[i] - y[i - 1]) / h0;
        const double ratio = lower / diag[i - 1];
        diag[i] -= ratio * upper[i - 1];
        rhs[i] -= ratio * rhs[i - 1];
    }
    for (std::size_t i = n - 2; i >= 1; --i)
        m[i] = (rhs[i] - upper[i] * m[i + 1]) / diag[i];
    return m;
}

} // namespace

CubicSpline::CubicSpline(std::span<const double> x, std::span<const double> y)
    : x_(x.begin(), x.end()), y_(y.begin(), y.end()) {
    assert(x.size() == y.size() && !x.empty());
    const std::size_t n = x_.size();
    if (n < 2) return;
    // On cell i, with d = x - x_i and h = x_{i+1} - x_i, the spline through y_i, y_{i+1} with
    // second derivatives m_i, m_{i+1} is y_i + b d + m_i/2 d^2 + (m_{i+1} - m_i)/(6 h) d^3,
    // b = (y_{i+1} - y_i)/h - h (2 m_i + m_{i+1})/6.
    const auto m = natural_second_derivatives(x_, y_);
    for (std::size_t i = 0; i + 1 < n; ++i) {
        const double h = x_[i + 1] - x_[i];
        cell_polynomials_.push_back({y_[i],
                                     (y_[i + 1] - y_[i]) / h - h * (2.0 * m[i] + m[i + 1]) / 6.0,
                                     0.5 * m[i], (m[i + 1] - m[i]) / (6.0 * h)});
    }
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
    // NaN compares false with every knot: without this the cell search would run off the end.
    if (std::isnan(x)) return {x, x};
    if (x_.size() == 1 || x <= x_.front()) return {y_.front(), 0.0};
    if (x >= x_.back()) return {y_.back(), 0.0};
    return value_and_slope_in_cell(cell(x), x);
}

CubicSpline::Sample CubicSpline::value_and_slope_in_cell(std::size_t i, double x) const {
    const auto& [c0, c1, c2, c3] = cell_polynomials_[i];
    const double d = x - x_[i];
    return {c0 + d * (c1 + d * (c2 + d * c3)), c1 + d * (2.0 * c2 + 3.0 * d * c3)};
}

} // namespace propload
