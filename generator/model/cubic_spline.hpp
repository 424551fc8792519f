#pragma once
// Natural cubic spline through (x_i, y_i), strictly increasing x (thesis sec. 3.3: geometry and
// airfoil data are interpolated by splines). Outside [x_0, x_n] the end value is held (clamped),
// so the interpolant stays bounded; the derivative is zero there. NaN gives NaN.
#include <algorithm>
#include <array>
#include <span>
#include <vector>

namespace propload {

class CubicSpline {
  public:
    CubicSpline() = default;
    // Precondition (checked by the file readers): x strictly increasing, x.size() == y.size() >= 1.
    CubicSpline(std::span<const double> x, std::span<const double> y);

    double operator()(double x) const { return value_and_slope(x).value; }

    struct Sample {
        double value;
        double slope;
    };
    Sample value_and_slope(double x) const;

    // The cell i with x_i <= x < x_{i+1}, for x strictly inside [x_0, x_n]: an exact index map
    // (buckets of equal width, each holding at most one interior knot, the bucket's count of the
    // knots before it and one comparison with its own knot), no search and no branch. Splines
    // sharing their abscissae can share a cell.
    inline std::size_t cell(double x) const;
    inline Sample value_and_slope_in_cell(std::size_t i, double x) const;

    // The least and the greatest value on cell i, [x_i, x_{i+1}]: at its ends and at the cubic's
    // turning points inside it.
    struct Bounds {
        double low, high;
    };
    Bounds bounds_in_cell(std::size_t i) const;
    // The least and the greatest dy/dx on cell i: at its ends and at the vertex of the quadratic.
    Bounds slope_bounds_in_cell(std::size_t i) const;
    // The greatest |d2y/dx2| on cell i (linear in x there: at one of its ends).
    double largest_curvature_in_cell(std::size_t i) const;
    std::size_t cell_count() const { return cell_polynomials_.size(); }
    double knot(std::size_t i) const { return x_[i]; }

    double front_x() const { return x_.front(); }
    double back_x() const { return x_.back(); }
    bool empty() const { return x_.empty(); }

  private:
    std::vector<double> x_, y_;
    // Per cell i, y = c0 + c1 d + c2 d^2 + c3 d^3 with d = x - x_i.
    std::vector<std::array<double, 4>> cell_polynomials_;
    struct Bucket {
        double knot;              // the interior knot in the bucket, or +infinity
        std::size_t cells_before; // interior knots in the buckets before it
    };
    inline std::size_t bucket_of(double x) const;
    std::size_t bisect(double x) const;
    bool build_index_map(std::size_t count);
    std::vector<Bucket> buckets_; // empty: cell() bisects (two knots would share a bucket)
    double buckets_per_unit_ = 0.0;
    double last_bucket_ = 0.0;
};

// Inline: the hot path of every polar evaluation.
std::size_t CubicSpline::bucket_of(double x) const {
    // x inside the span (c >= 0): the truncation is the floor, without a call to floor.
    const double c = (x - x_.front()) * buckets_per_unit_;
    return static_cast<std::size_t>(std::min(c, last_bucket_));
}

std::size_t CubicSpline::cell(double x) const {
    if (buckets_.empty()) return bisect(x);
    const Bucket& bucket = buckets_[bucket_of(x)];
    return bucket.cells_before + static_cast<std::size_t>(x >= bucket.knot);
}

CubicSpline::Sample CubicSpline::value_and_slope_in_cell(std::size_t i, double x) const {
    const auto& [c0, c1, c2, c3] = cell_polynomials_[i];
    const double d = x - x_[i];
    return {c0 + d * (c1 + d * (c2 + d * c3)), c1 + d * (2.0 * c2 + 3.0 * d * c3)};
}

} // namespace propload
