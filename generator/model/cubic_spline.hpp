#pragma once
// Natural cubic spline through (x_i, y_i), strictly increasing x (thesis sec. 3.3: geometry and
// airfoil data are interpolated by splines). Outside [x_0, x_n] the end value is held (clamped),
// so the interpolant stays bounded; the derivative is zero there. NaN gives NaN.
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

    // The cell i with x_i <= x < x_{i+1}, for x strictly inside [x_0, x_n]: a uniform index map
    // (bins no wider than the narrowest cell) and at most a few steps, no search. Splines sharing
    // their abscissae can share a cell.
    std::size_t cell(double x) const;
    Sample value_and_slope_in_cell(std::size_t i, double x) const;

    double front_x() const { return x_.front(); }
    double back_x() const { return x_.back(); }
    bool empty() const { return x_.empty(); }

  private:
    std::vector<double> x_, y_;
    // Per cell i, y = c0 + c1 d + c2 d^2 + c3 d^3 with d = x - x_i.
    std::vector<std::array<double, 4>> cell_polynomials_;
    std::vector<std::size_t> first_cell_of_bin_;
    double bins_per_unit_ = 0.0;
};

} // namespace propload
