#pragma once
// Natural cubic spline through (x_i, y_i), strictly increasing x (thesis sec. 3.3: geometry and
// airfoil data are interpolated by splines). Outside [x_0, x_n] the end value is held (clamped),
// so the interpolant stays bounded; the derivative is zero there. NaN gives NaN.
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

    double front_x() const { return x_.front(); }
    double back_x() const { return x_.back(); }
    bool empty() const { return x_.empty(); }

  private:
    std::vector<double> x_, y_, second_derivative_;
};

} // namespace propload
