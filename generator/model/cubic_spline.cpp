#include "cubic_spline.hpp"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <limits>

namespace propload {

namespace {

constexpr double max_buckets = 1048576.0; // 16 MB of index map at most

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
    // Buckets narrower than the narrowest cell by one bucket in their count: the round-off of
    // bucket_of (about 1e-16 of the count) cannot put two knots in one bucket; if it did, cell()
    // bisects. bucket_of is the same arithmetic here and at a lookup, and monotonic in x, so every
    // knot of an earlier bucket lies below x and every knot of a later one above it.
    double narrowest = x_.back() - x_.front();
    for (std::size_t i = 0; i + 1 < n; ++i)
        narrowest = std::min(narrowest, x_[i + 1] - x_[i]);
    const double count = std::ceil((x_.back() - x_.front()) / narrowest) + 1.0;
    if (count > max_buckets || !build_index_map(static_cast<std::size_t>(count))) buckets_.clear();
}

bool CubicSpline::build_index_map(std::size_t count) {
    buckets_per_unit_ = static_cast<double>(count) / (x_.back() - x_.front());
    last_bucket_ = static_cast<double>(count - 1);
    buckets_.assign(count, {std::numeric_limits<double>::infinity(), 0});
    for (std::size_t j = 1; j + 1 < x_.size(); ++j) {
        Bucket& bucket = buckets_[bucket_of(x_[j])];
        if (bucket.knot != std::numeric_limits<double>::infinity()) return false;
        bucket.knot = x_[j];
    }
    std::size_t before = 0;
    for (Bucket& bucket : buckets_) {
        bucket.cells_before = before;
        if (bucket.knot != std::numeric_limits<double>::infinity()) ++before;
    }
    return true;
}

CubicSpline::Bounds CubicSpline::bounds_in_cell(std::size_t i) const {
    const auto& polynomial = cell_polynomials_[i];
    const double c0 = polynomial[0], c1 = polynomial[1], c2 = polynomial[2], c3 = polynomial[3];
    const double h = x_[i + 1] - x_[i];
    const auto value = [&](double d) { return c0 + d * (c1 + d * (c2 + d * c3)); };
    Bounds bounds{std::min(c0, value(h)), std::max(c0, value(h))};
    const auto include = [&](double d) {
        if (!(d > 0.0 && d < h)) return;
        bounds.low = std::min(bounds.low, value(d));
        bounds.high = std::max(bounds.high, value(d));
    };
    // turning points: c1 + 2 c2 d + 3 c3 d^2 = 0
    if (c3 == 0.0) {
        if (c2 != 0.0) include(-c1 / (2.0 * c2));
    } else if (const double discriminant = c2 * c2 - 3.0 * c3 * c1; discriminant >= 0.0) {
        include((-c2 + std::sqrt(discriminant)) / (3.0 * c3));
        include((-c2 - std::sqrt(discriminant)) / (3.0 * c3));
    }
    return bounds;
}

CubicSpline::Bounds CubicSpline::slope_bounds_in_cell(std::size_t i) const {
    const auto& polynomial = cell_polynomials_[i];
    const double c1 = polynomial[1], c2 = polynomial[2], c3 = polynomial[3];
    const double h = x_[i + 1] - x_[i];
    // y' = c1 + 2 c2 d + 3 c3 d^2
    const auto slope = [&](double d) { return c1 + d * (2.0 * c2 + 3.0 * d * c3); };
    Bounds bounds{std::min(c1, slope(h)), std::max(c1, slope(h))};
    if (c3 != 0.0) {
        if (const double vertex = -c2 / (3.0 * c3); vertex > 0.0 && vertex < h)
            bounds = {std::min(bounds.low, slope(vertex)), std::max(bounds.high, slope(vertex))};
    }
    return bounds;
}

double CubicSpline::largest_curvature_in_cell(std::size_t i) const {
    const auto& [c0, c1, c2, c3] = cell_polynomials_[i];
    return std::max(std::abs(2.0 * c2), std::abs(2.0 * c2 + 6.0 * c3 * (x_[i + 1] - x_[i])));
}

std::size_t CubicSpline::bisect(double x) const {
    const auto above = std::upper_bound(x_.begin() + 1, x_.end() - 1, x);
    return static_cast<std::size_t>(above - x_.begin()) - 1;
}

CubicSpline::Sample CubicSpline::value_and_slope(double x) const {
    assert(!x_.empty());
    // NaN compares false with every knot: without this the cell search would run off the end.
    if (std::isnan(x)) return {x, x};
    if (x_.size() == 1 || x <= x_.front()) return {y_.front(), 0.0};
    if (x >= x_.back()) return {y_.back(), 0.0};
    return value_and_slope_in_cell(cell(x), x);
}

} // namespace propload
