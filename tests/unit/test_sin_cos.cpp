// The runtime's sin_cos against libm (an independent implementation): within 2 units in the last
// place of libm's values at random angles in and beyond the physical range, at the multiples of
// pi/4 and their neighbours (where the reduction and the quadrant change), and at the special
// values; sin^2 + cos^2 = 1 to round-off.
#include "sin_cos.hpp"

#include <boost/test/unit_test.hpp>

#include <cmath>
#include <limits>
#include <random>
#include <vector>

using propload::rt::sin_cos;

namespace {

// |a - b| in units of the last place of b (of the smallest normal number for tiny b).
double ulps(double a, double b) {
    const double unit =
        std::max(std::abs(std::nextafter(b, INFINITY) - b), std::numeric_limits<double>::min());
    return std::abs(a - b) / unit;
}

} // namespace

BOOST_AUTO_TEST_CASE(agrees_with_libm_within_two_units_in_the_last_place) {
    std::mt19937_64 rng(5);
    std::vector<double> angles;
    for (const double range : {0.01, 1.0, 3.5, 40.0, 1e5}) {
        std::uniform_real_distribution<double> any(-range, range);
        for (int k = 0; k < 200000; ++k)
            angles.push_back(any(rng));
    }
    for (int k = -400; k <= 400; ++k) {
        const double x = k * (std::atan(1.0)); // k pi/4, rounded
        for (const double y : {x, std::nextafter(x, -INFINITY), std::nextafter(x, INFINITY)})
            angles.push_back(y);
    }
    double worst = 0.0;
    for (const double x : angles) {
        const auto sc = sin_cos(x);
        const double e = std::max(ulps(sc.sin, std::sin(x)), ulps(sc.cos, std::cos(x)));
        if (e > 2.0) BOOST_TEST_MESSAGE("x = " << x << ": " << e << " ulp");
        worst = std::max(worst, e);
        BOOST_TEST(std::abs(sc.sin * sc.sin + sc.cos * sc.cos - 1.0) <= 1e-15);
    }
    BOOST_TEST(worst <= 2.0);
}

BOOST_AUTO_TEST_CASE(special_values) {
    const auto zero = sin_cos(0.0), negative_zero = sin_cos(-0.0);
    BOOST_TEST(zero.sin == 0.0);
    BOOST_TEST(!std::signbit(zero.sin));
    BOOST_TEST(zero.cos == 1.0);
    BOOST_TEST(std::signbit(negative_zero.sin));
    BOOST_TEST(negative_zero.cos == 1.0);
    const double tiny = 1e-300;
    BOOST_TEST(sin_cos(tiny).sin == tiny);
    const double inf = std::numeric_limits<double>::infinity();
    for (const double x : {std::numeric_limits<double>::quiet_NaN(), inf, -inf}) {
        BOOST_TEST(std::isnan(sin_cos(x).sin));
        BOOST_TEST(std::isnan(sin_cos(x).cos));
    }
    const double large = 1e7; // beyond the reduction's range: libm's values
    BOOST_TEST(sin_cos(large).sin == std::sin(large));
    BOOST_TEST(sin_cos(large).cos == std::cos(large));
}
