// The natural cubic spline: exact for linear data, interpolates its nodes, C1 and C2 across
// nodes, its slope agrees with a finite difference, it holds its end values outside, and its
// cell search finds the cell that holds x.
#include "model/cubic_spline.hpp"

#include <boost/test/unit_test.hpp>

#include <algorithm>
#include <cmath>
#include <random>
#include <utility>
#include <vector>

using propload::CubicSpline;

BOOST_AUTO_TEST_CASE(reproduces_linear_data_exactly) {
    const std::vector<double> x{0.0, 0.3, 0.35, 1.0, 2.5};
    std::vector<double> y;
    for (const double v : x)
        y.push_back(2.0 - 3.0 * v);
    const CubicSpline s(x, y);
    for (double v = 0.005; v < 2.5; v += 0.01) {
        BOOST_TEST(s(v) == 2.0 - 3.0 * v, boost::test_tools::tolerance(1e-12));
        BOOST_TEST(s.value_and_slope(v).slope == -3.0, boost::test_tools::tolerance(1e-10));
    }
}

BOOST_AUTO_TEST_CASE(interpolates_nodes_and_is_smooth) {
    std::vector<double> x, y;
    for (int i = 0; i <= 20; ++i) {
        x.push_back(0.1 * i + 0.02 * (i % 3));
        y.push_back(std::sin(3.0 * x.back()));
    }
    const CubicSpline s(x, y);
    for (std::size_t i = 0; i < x.size(); ++i)
        BOOST_TEST(s(x[i]) == y[i], boost::test_tools::tolerance(1e-12));
    for (std::size_t i = 1; i + 1 < x.size(); ++i) {
        const double e = 1e-7;
        const auto left = s.value_and_slope(x[i] - e), right = s.value_and_slope(x[i] + e);
        BOOST_TEST(std::abs(left.slope - right.slope) < 1e-5); // continuous slope at the node
    }
    for (double v = 0.05; v < 2.0; v += 0.0371) {
        const double h = 1e-6;
        const double fd = (s(v + h) - s(v - h)) / (2.0 * h);
        BOOST_TEST(s.value_and_slope(v).slope == fd, boost::test_tools::tolerance(1e-6));
        BOOST_TEST(std::abs(s(v) - std::sin(3.0 * v)) < 2e-3); // it is a good interpolant
    }
}

BOOST_AUTO_TEST_CASE(holds_end_values_outside) {
    const std::vector<double> x{0.0, 1.0, 2.0}, y{1.0, 3.0, 2.0};
    const CubicSpline s(x, y);
    BOOST_TEST(s(-5.0) == 1.0);
    BOOST_TEST(s(7.0) == 2.0);
    BOOST_TEST(s.value_and_slope(7.0).slope == 0.0);
}

BOOST_AUTO_TEST_CASE(nan_gives_nan_without_reading_past_the_knots) {
    // A NaN angle (eval --J 1e154) compared false with every knot and read past the end.
    const std::vector<double> x{-3.0, 0.0, 0.2, 3.0};
    const std::vector<double> y{1.0, 0.0, 0.5, -1.0};
    const CubicSpline s(x, y);
    const auto sample = s.value_and_slope(std::nan(""));
    BOOST_TEST(std::isnan(sample.value));
    BOOST_TEST(std::isnan(sample.slope));
}

// The cell of x is the i with x_i <= x < x_{i+1}, found by a linear scan here, at random points,
// at every knot and at its neighbouring doubles: for knots whose index map holds them (uneven
// spacing, as an extended polar has), and for knots too unevenly spaced for one (a cell 1e-9 of
// the span: the spline bisects).
BOOST_AUTO_TEST_CASE(cell_is_the_one_holding_x) {
    const std::vector<std::vector<double>> knot_sets = {
        {-3.14159, -2.0, -0.5, -0.2, -0.15, -0.1, 0.0, 0.01, 0.02, 0.3, 1.0, 3.14159},
        {0.0, 1e-9, 0.5, 0.75, 1.0}};
    std::mt19937 random(7);
    for (const auto& x : knot_sets) {
        const std::vector<double> y(x.size(), 1.0);
        const propload::CubicSpline spline(x, y);
        const auto expected = [&](double v) {
            std::size_t i = 0;
            while (i + 2 < x.size() && x[i + 1] <= v)
                ++i;
            return i;
        };
        std::vector<double> queries;
        std::uniform_real_distribution<double> inside(x.front(), x.back());
        for (int k = 0; k < 2000; ++k)
            queries.push_back(inside(random));
        for (const double knot : x) {
            queries.push_back(knot);
            queries.push_back(std::nextafter(knot, -1e9));
            queries.push_back(std::nextafter(knot, 1e9));
        }
        for (const double v : queries) {
            if (!(v > x.front() && v < x.back())) continue;
            BOOST_TEST(spline.cell(v) == expected(v), "x = " << v);
        }
    }
}

namespace {

// 40 knots at random gaps in [0.1, 1] with random values in [-1, 1]: turning points inside cells.
std::pair<std::vector<double>, std::vector<double>> random_knots(unsigned seed) {
    std::mt19937 random(seed);
    std::uniform_real_distribution<double> value(-1.0, 1.0), gap(0.1, 1.0);
    std::vector<double> x{0.0}, y{value(random)};
    for (int k = 1; k < 40; ++k) {
        x.push_back(x.back() + gap(random));
        y.push_back(value(random));
    }
    return {x, y};
}

} // namespace

// A cell's bounds hold every value of the spline on the cell, sampled densely, and are reached
// there (to the sampling's resolution): through data with turning points inside cells.
BOOST_AUTO_TEST_CASE(cell_bounds_hold_the_cell_and_are_reached) {
    const auto [x, y] = random_knots(5);
    const propload::CubicSpline spline(x, y);
    BOOST_TEST(spline.cell_count() == x.size() - 1);
    int turning_inside = 0;
    for (std::size_t i = 0; i + 1 < x.size(); ++i) {
        const auto bounds = spline.bounds_in_cell(i);
        double low = 1e300, high = -1e300;
        for (int j = 0; j <= 4000; ++j) {
            const double v = spline(x[i] + (x[i + 1] - x[i]) * j / 4000.0);
            low = std::min(low, v);
            high = std::max(high, v);
        }
        BOOST_TEST_CONTEXT("cell " << i) {
            BOOST_TEST(bounds.low <= low + 1e-12);
            BOOST_TEST(bounds.high >= high - 1e-12);
            BOOST_TEST(bounds.low >= low - 1e-6);
            BOOST_TEST(bounds.high <= high + 1e-6);
        }
        turning_inside +=
            low < std::min(y[i], y[i + 1]) - 1e-6 || high > std::max(y[i], y[i + 1]) + 1e-6;
    }
    BOOST_TEST(turning_inside > 5); // the turning points were tested, not only the ends
}

// A cell's slope bounds hold every slope of the spline on the cell, sampled densely, and are
// reached there; its greatest |y''| holds the second differences of the sampled slopes, and is
// reached at one of the cell's ends (y'' is linear in a cell).
BOOST_AUTO_TEST_CASE(slope_and_curvature_bounds_hold_the_cell_and_are_reached) {
    const auto [x, y] = random_knots(8);
    const propload::CubicSpline spline(x, y);
    int vertex_inside = 0;
    for (std::size_t i = 0; i + 1 < x.size(); ++i) {
        const auto bounds = spline.slope_bounds_in_cell(i);
        const double h = x[i + 1] - x[i];
        constexpr int samples = 4000;
        double low = 1e300, high = -1e300, curvature = 0.0;
        double previous = spline.value_and_slope(x[i] + 1e-12).slope;
        for (int j = 0; j <= samples; ++j) {
            const double v = x[i] + h * std::clamp(j / double(samples), 1e-12, 1.0 - 1e-12);
            const double slope = spline.value_and_slope(v).slope;
            low = std::min(low, slope);
            high = std::max(high, slope);
            if (j > 0) curvature = std::max(curvature, std::abs(slope - previous) / (h / samples));
            previous = slope;
        }
        BOOST_TEST_CONTEXT("cell " << i) {
            BOOST_TEST(bounds.low <= low + 1e-12);
            BOOST_TEST(bounds.high >= high - 1e-12);
            BOOST_TEST(bounds.low >= low - 1e-6);
            BOOST_TEST(bounds.high <= high + 1e-6);
            const double largest = spline.largest_curvature_in_cell(i);
            BOOST_TEST(largest >= curvature * (1.0 - 1e-6));
            BOOST_TEST(largest <= curvature * (1.0 + 1e-2) + 1e-9);
        }
        const double at_ends_low = std::min(spline.value_and_slope(x[i] + 1e-12).slope,
                                            spline.value_and_slope(x[i + 1] - 1e-12).slope);
        vertex_inside += low < at_ends_low - 1e-6 ||
                         high > std::max(spline.value_and_slope(x[i] + 1e-12).slope,
                                         spline.value_and_slope(x[i + 1] - 1e-12).slope) +
                                    1e-6;
    }
    BOOST_TEST(vertex_inside > 5); // the vertices were tested, not only the ends
}
