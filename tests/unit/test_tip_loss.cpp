// Prandtl's tip-loss factor (tip_loss.hpp): its limits, its slope against a finite difference,
// and its value and slope over the whole range of f against the closed form evaluated another
// way, through libm's asin and expm1: arccos(g) = 2 arcsin(sqrt((1 - g) / 2)), 1 - e^-f =
// -expm1(-f), and e^-f / sqrt(1 - e^-2f) with 1 - e^-2f = -expm1(-2f), which keep their digits
// at small f where arccos(exp(-f)) does not.
#include "model/tip_loss.hpp"

#include <boost/test/unit_test.hpp>

#include <cmath>
#include <initializer_list>
#include <numbers>

using namespace propload;

namespace {

constexpr double pi = std::numbers::pi;

double factor_by_half_angle(double f) {
    return 4.0 / pi * std::asin(std::sqrt(-std::expm1(-f) / 2.0));
}
double slope_by_expm1(double f, double phi) {
    return -2.0 / pi * std::exp(-f) / std::sqrt(-std::expm1(-2.0 * f)) * f * std::cos(phi) /
           std::sin(phi);
}

} // namespace

BOOST_AUTO_TEST_CASE(tip_loss_limits_and_slope) {
    // F = 0 at the tip, F -> 1 far inboard, and dF/dphi against a finite difference.
    BOOST_TEST(prandtl_tip_loss(0.0, 0.3).factor == 0.0);
    BOOST_TEST(prandtl_tip_loss(50.0, 0.3).factor == 1.0, boost::test_tools::tolerance(1e-12));
    for (const double phi : {0.05, 0.3, 1.2, -0.4, 2.5}) {
        const double K = 0.4, h = 1e-7;
        const double fd =
            (prandtl_tip_loss(K, phi + h).factor - prandtl_tip_loss(K, phi - h).factor) / (2.0 * h);
        BOOST_TEST(prandtl_tip_loss(K, phi).slope == fd, boost::test_tools::tolerance(1e-6));
        // Glauert's closed form: F = (2/pi) arccos(exp(-K/|sin phi|)).
        BOOST_TEST(prandtl_tip_loss(K, phi).factor ==
                       2.0 / pi * std::acos(std::exp(-K / std::abs(std::sin(phi)))),
                   boost::test_tools::tolerance(1e-14));
    }
}

BOOST_AUTO_TEST_CASE(tip_loss_to_round_off_over_the_whole_range) {
    // f from 1e-12 to 699 (from 700 on F is 1 and flat), across the boundary of the two rules at
    // f = 1, at phi of every quadrant; f = K / |sin phi| with K chosen to give it.
    double worst_factor = 0.0, worst_slope = 0.0, previous_factor = 0.0;
    constexpr int count = 20000;
    for (int k = 0; k <= count; ++k) {
        const double f = std::pow(10.0, -12.0 + (12.0 + std::log10(699.0)) * k / count);
        for (const double phi : {0.3, 1.2, 2.5, -0.7, -2.9}) {
            const double K = f * std::abs(std::sin(phi));
            const double f_used = K / std::abs(std::sin(phi)); // the f the function forms
            const auto tip = prandtl_tip_loss(K, phi);
            const double factor = factor_by_half_angle(f_used);
            const double slope = slope_by_expm1(f_used, phi);
            worst_factor = std::max(worst_factor, std::abs(tip.factor - factor) / factor);
            worst_slope = std::max(worst_slope, std::abs(tip.slope - slope) / std::abs(slope));
        }
        const double factor = prandtl_tip_loss(f, pi / 2).factor;
        BOOST_TEST(factor >= previous_factor); // F increases with f
        previous_factor = factor;
    }
    BOOST_TEST_MESSAGE("largest relative differences: factor " << worst_factor << ", slope "
                                                               << worst_slope);
    BOOST_TEST(worst_factor <= 2e-15);
    BOOST_TEST(prandtl_tip_loss(700.0, pi / 2).factor == 1.0);
    BOOST_TEST(prandtl_tip_loss(700.0, pi / 2).slope == 0.0);
    BOOST_TEST(worst_slope <= 4e-15);
    // Across the boundary, within a few ulps either side.
    const double below = prandtl_tip_loss(std::nextafter(1.0, 0.0), pi / 2).factor;
    const double above = prandtl_tip_loss(std::nextafter(1.0, 2.0), pi / 2).factor;
    BOOST_TEST(below <= above);
    BOOST_TEST(above - below <= 4e-16);
}
