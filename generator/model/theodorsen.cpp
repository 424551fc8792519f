#include "theodorsen.hpp"

#include "cubic_spline.hpp"

#include <cmath>
#include <vector>

namespace propload {

namespace {

// The tabulated range of ln k and its step. Natural cubic splines of the real and imaginary parts
// over ln k (in which C is smooth: its k ln k behaviour near 0 is not) stay within 1e-9 of the
// Hankel functions' value (test_unsteady), and cost a logarithm and a cubic instead of four
// Bessel functions (40 % of an unsteady evaluation before).
constexpr double table_low = 1e-8, table_high = 1e4, log_step = 0.03;

struct TheodorsenTable {
    CubicSpline real, imag;
    TheodorsenTable() {
        std::vector<double> t, re, im;
        const double first = std::log(table_low), last = std::log(table_high);
        const int count = static_cast<int>(std::ceil((last - first) / log_step));
        for (int n = 0; n <= count; ++n) {
            const double x = first + (last - first) * n / count;
            const auto c = theodorsen_from_hankel(std::exp(x));
            t.push_back(x);
            re.push_back(c.real());
            im.push_back(c.imag());
        }
        real = CubicSpline(t, re);
        imag = CubicSpline(t, im);
    }
};

} // namespace

std::complex<double> theodorsen_from_hankel(double k) {
    // Below this k, C differs from 1 by less than 1e-9 (C ~ 1 - pi k / 2 ...; Y0 diverges at 0).
    if (k < 1e-10) return {1.0, 0.0};
    // Above this k, the Bessel functions lose accuracy and C = 1/2 - i/(8k) + O(1/k^2).
    if (k > 1e4) return {0.5, -0.125 / k};
    const std::complex<double> i(0.0, 1.0);
    const std::complex<double> h0(std::cyl_bessel_j(0.0, k), -std::cyl_neumann(0.0, k));
    const std::complex<double> h1(std::cyl_bessel_j(1.0, k), -std::cyl_neumann(1.0, k));
    return h1 / (h1 + i * h0);
}

std::complex<double> theodorsen(double k) {
    return theodorsen(k, std::log(k));
}

std::complex<double> theodorsen(double k, double t) {
    if (!(k >= table_low && k <= table_high)) return theodorsen_from_hankel(k);
    static const TheodorsenTable table; // built once, on first use (thread-safe)
    if (!(t > table.real.front_x() && t < table.real.back_x()))
        return {table.real(t), table.imag(t)};
    const std::size_t cell = table.real.cell(t); // the real and imaginary parts share their knots
    return {table.real.value_and_slope_in_cell(cell, t).value,
            table.imag.value_and_slope_in_cell(cell, t).value};
}

} // namespace propload
